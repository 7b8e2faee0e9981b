# LPS Studio label schema for nuScenes-lidarseg / Panoptic nuScenes (semantic-kitti-api format).
# Raw ids are the 32 nuScenes general classes (the lidarseg `index` of category.json); the
# learning map merges them into the 16 classes of the lidarseg and panoptic challenges, 0 ignored.
# Colours follow the nuScenes devkit's lidarseg palette, written here as BGR like SemanticKITTI.
name: nuscenes
# learning ids of the thing classes: barrier ... truck
things: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
labels:
  0: "noise"
  1: "animal"
  2: "human.pedestrian.adult"
  3: "human.pedestrian.child"
  4: "human.pedestrian.construction_worker"
  5: "human.pedestrian.personal_mobility"
  6: "human.pedestrian.police_officer"
  7: "human.pedestrian.stroller"
  8: "human.pedestrian.wheelchair"
  9: "movable_object.barrier"
  10: "movable_object.debris"
  11: "movable_object.pushable_pullable"
  12: "movable_object.trafficcone"
  13: "static_object.bicycle_rack"
  14: "vehicle.bicycle"
  15: "vehicle.bus.bendy"
  16: "vehicle.bus.rigid"
  17: "vehicle.car"
  18: "vehicle.construction"
  19: "vehicle.emergency.ambulance"
  20: "vehicle.emergency.police"
  21: "vehicle.motorcycle"
  22: "vehicle.trailer"
  23: "vehicle.truck"
  24: "flat.driveable_surface"
  25: "flat.other"
  26: "flat.sidewalk"
  27: "flat.terrain"
  28: "static.manmade"
  29: "static.other"
  30: "static.vegetation"
  31: "vehicle.ego"
color_map: # bgr
  0: [0, 0, 0]
  1: [180, 130, 70]
  2: [230, 0, 0]
  3: [235, 206, 135]
  4: [237, 149, 100]
  5: [147, 112, 219]
  6: [128, 0, 0]
  7: [128, 128, 240]
  8: [226, 43, 138]
  9: [144, 128, 112]
  10: [30, 105, 210]
  11: [105, 105, 105]
  12: [79, 79, 47]
  13: [143, 143, 188]
  14: [60, 20, 220]
  15: [80, 127, 255]
  16: [0, 69, 255]
  17: [0, 158, 255]
  18: [70, 150, 233]
  19: [0, 83, 255]
  20: [0, 215, 255]
  21: [99, 61, 255]
  22: [0, 140, 255]
  23: [71, 99, 255]
  24: [191, 207, 0]
  25: [75, 0, 175]
  26: [75, 0, 75]
  27: [60, 180, 112]
  28: [135, 184, 222]
  29: [196, 228, 255]
  30: [0, 175, 0]
  31: [245, 240, 255]
# raw general class -> learning (challenge) class; 0 = ignored
learning_map:
  0: 0
  1: 0
  2: 7  # pedestrian
  3: 7  # pedestrian
  4: 7  # pedestrian
  5: 0
  6: 7  # pedestrian
  7: 0
  8: 0
  9: 1  # barrier
  10: 0
  11: 0
  12: 8  # traffic_cone
  13: 0
  14: 2  # bicycle
  15: 3  # bus
  16: 3  # bus
  17: 4  # car
  18: 5  # construction_vehicle
  19: 0
  20: 0
  21: 6  # motorcycle
  22: 9  # trailer
  23: 10  # truck
  24: 11  # driveable_surface
  25: 12  # other_flat
  26: 13  # sidewalk
  27: 14  # terrain
  28: 15  # manmade
  29: 0
  30: 16  # vegetation
  31: 0
# learning class -> the raw class shown for it
learning_map_inv:
  0: 0  # ignored
  1: 9  # barrier
  2: 14  # bicycle
  3: 16  # bus
  4: 17  # car
  5: 18  # construction_vehicle
  6: 21  # motorcycle
  7: 2  # pedestrian
  8: 12  # traffic_cone
  9: 22  # trailer
  10: 23  # truck
  11: 24  # driveable_surface
  12: 25  # other_flat
  13: 26  # sidewalk
  14: 27  # terrain
  15: 28  # manmade
  16: 30  # vegetation
learning_ignore:
  0: true
  1: false
  2: false
  3: false
  4: false
  5: false
  6: false
  7: false
  8: false
  9: false
  10: false
  11: false
  12: false
  13: false
  14: false
  15: false
  16: false
