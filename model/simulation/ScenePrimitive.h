#pragma once
// The solids a simulated scene is built from: boxes turned about the vertical axis, upright
// cylinders and ellipsoids turned about the vertical axis. Each carries its SemanticKITTI raw
// label (semantic | instance << 16), a material and the reflectivity drawn for it.

#include <Eigen/Core>
#include <cstdint>

#include "model/simulation/SurfaceMaterial.h"

namespace lps {

struct SceneRay {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;  // unit length
};

struct RayHit {
  double distance = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, facing any side
  uint32_t label = 0;
  Material material = Material::kAsphalt;
  float reflectivity = 0.f;
};

enum class PrimitiveShape : uint8_t { kBox, kCylinder, kEllipsoid };

struct ScenePrimitive {
  PrimitiveShape shape = PrimitiveShape::kBox;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  // Box: half extents along its own x, y, z. Ellipsoid: radii. Cylinder: radius, radius, half
  // height (its axis is vertical, so yaw does not matter).
  Eigen::Vector3d half_size = Eigen::Vector3d::Ones();
  double yaw = 0.0;  // radians, counter-clockwise about +z
  uint32_t label = 0;
  Material material = Material::kAsphalt;
  float reflectivity = 0.f;

  static ScenePrimitive box(const Eigen::Vector3d& center, const Eigen::Vector3d& half_size,
                            double yaw, uint32_t label, Material material, float reflectivity);
  static ScenePrimitive cylinder(const Eigen::Vector3d& center, double radius, double half_height,
                                 uint32_t label, Material material, float reflectivity);
  static ScenePrimitive ellipsoid(const Eigen::Vector3d& center, const Eigen::Vector3d& radii,
                                  double yaw, uint32_t label, Material material,
                                  float reflectivity);

  // Smallest distance in (min_distance, max_distance) at which the ray enters the solid.
  // Rays starting inside a solid do not hit it.
  bool intersect(const SceneRay& ray, double min_distance, double max_distance, double& distance,
                 Eigen::Vector3d& normal) const;
  // The same with cos(yaw) and sin(yaw) given: casters keep them, so that a ray's test of a
  // turned solid needs no trigonometry.
  bool intersect(const SceneRay& ray, double min_distance, double max_distance, double& distance,
                 Eigen::Vector3d& normal, double cos_yaw, double sin_yaw) const;

  // Axis-aligned bounds in the world frame.
  Eigen::Vector3d boundsMin() const;
  Eigen::Vector3d boundsMax() const;

  // The same solid moved by a rigid motion in the ground plane (rotation `yaw` about +z, then
  // translation `offset`).
  ScenePrimitive transformed(double yaw, const Eigen::Vector3d& offset) const;
};

}  // namespace lps
