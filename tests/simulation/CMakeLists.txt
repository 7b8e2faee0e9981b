lps_add_gtest(test_simulation
  SOURCES test_ray_caster.cpp test_lidar_sensor_model.cpp test_lidar_sweep.cpp
  test_sequence_simulator.cpp test_thing_shapes.cpp test_ground_relief.cpp test_sweep_target.cpp
  test_simulator_realism.cpp
  LIBS lps_model LABELS slow data)

# Plain arithmetic on the street-kind mix: fast, in the unit tier.
lps_add_gtest(test_street_kind_mix SOURCES test_street_kind_mix.cpp LIBS lps_model LABELS unit)
