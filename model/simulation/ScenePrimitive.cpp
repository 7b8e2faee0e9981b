#include "model/simulation/ScenePrimitive.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lps {
namespace {

// World -> primitive frame for a rotation about +z.
Eigen::Vector3d toLocal(const Eigen::Vector3d& v, double cos_yaw, double sin_yaw) {
  return {cos_yaw * v.x() + sin_yaw * v.y(), -sin_yaw * v.x() + cos_yaw * v.y(), v.z()};
}
Eigen::Vector3d toWorld(const Eigen::Vector3d& v, double cos_yaw, double sin_yaw) {
  return {cos_yaw * v.x() - sin_yaw * v.y(), sin_yaw * v.x() + cos_yaw * v.y(), v.z()};
}

bool intersectBox(const ScenePrimitive& p, const SceneRay& ray, double t_min, double t_max,
                  double& distance, Eigen::Vector3d& normal, double c, double s) {
  const Eigen::Vector3d o = toLocal(ray.origin - p.center, c, s);
  const Eigen::Vector3d d = toLocal(ray.direction, c, s);
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = std::numeric_limits<double>::infinity();
  int near_axis = -1;
  for (int a = 0; a < 3; ++a) {
    const double h = p.half_size[a];
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < -h || o[a] > h) return false;
      continue;
    }
    double t1 = (-h - o[a]) / d[a];
    double t2 = (h - o[a]) / d[a];
    if (t1 > t2) std::swap(t1, t2);
    if (t1 > t_near) {
      t_near = t1;
      near_axis = a;
    }
    t_far = std::min(t_far, t2);
    if (t_near > t_far) return false;
  }
  if (near_axis < 0 || t_near <= t_min || t_near >= t_max) return false;
  Eigen::Vector3d local_normal = Eigen::Vector3d::Zero();
  local_normal[near_axis] = d[near_axis] > 0 ? -1.0 : 1.0;
  distance = t_near;
  normal = toWorld(local_normal, c, s);
  return true;
}

bool intersectCylinder(const ScenePrimitive& p, const SceneRay& ray, double t_min, double t_max,
                       double& distance, Eigen::Vector3d& normal) {
  const double r = p.half_size.x();
  const double z0 = p.center.z() - p.half_size.z(), z1 = p.center.z() + p.half_size.z();
  const double ox = ray.origin.x() - p.center.x(), oy = ray.origin.y() - p.center.y();
  const double dx = ray.direction.x(), dy = ray.direction.y(), dz = ray.direction.z();
  double best = t_max;
  bool found = false;
  const double a = dx * dx + dy * dy;
  if (a > 1e-14) {
    const double b = ox * dx + oy * dy;
    const double cterm = ox * ox + oy * oy - r * r;
    const double disc = b * b - a * cterm;
    if (disc >= 0.0) {
      const double t = (-b - std::sqrt(disc)) / a;  // entering side
      const double z = ray.origin.z() + t * dz;
      if (t > t_min && t < best && z >= z0 && z <= z1 && cterm > 0.0) {
        best = t;
        found = true;
        normal = Eigen::Vector3d(ox + t * dx, oy + t * dy, 0.0) / r;
      }
    }
  }
  if (std::abs(dz) > 1e-14) {
    // Cap facing the ray: top when travelling down, bottom when travelling up.
    const double cap_z = dz < 0 ? z1 : z0;
    const bool outside_cap = dz < 0 ? ray.origin.z() > z1 : ray.origin.z() < z0;
    const double t = (cap_z - ray.origin.z()) / dz;
    if (outside_cap && t > t_min && t < best) {
      const double x = ox + t * dx, y = oy + t * dy;
      if (x * x + y * y <= r * r) {
        best = t;
        found = true;
        normal = Eigen::Vector3d(0, 0, dz < 0 ? 1.0 : -1.0);
      }
    }
  }
  if (found) distance = best;
  return found;
}

bool intersectEllipsoid(const ScenePrimitive& p, const SceneRay& ray, double t_min, double t_max,
                        double& distance, Eigen::Vector3d& normal, double c, double s) {
  const Eigen::Vector3d o = toLocal(ray.origin - p.center, c, s).cwiseQuotient(p.half_size);
  const Eigen::Vector3d d = toLocal(ray.direction, c, s).cwiseQuotient(p.half_size);
  const double a = d.squaredNorm();
  const double b = o.dot(d);
  const double cterm = o.squaredNorm() - 1.0;
  if (cterm <= 0.0) return false;  // starts inside
  const double disc = b * b - a * cterm;
  if (disc < 0.0) return false;
  const double t = (-b - std::sqrt(disc)) / a;
  if (t <= t_min || t >= t_max) return false;
  const Eigen::Vector3d unit_point = o + t * d;
  const Eigen::Vector3d local_normal = unit_point.cwiseQuotient(p.half_size);
  distance = t;
  normal = toWorld(local_normal, c, s).normalized();
  return true;
}

}  // namespace

ScenePrimitive ScenePrimitive::box(const Eigen::Vector3d& center, const Eigen::Vector3d& half_size,
                                   double yaw, uint32_t label, Material material,
                                   float reflectivity) {
  return {PrimitiveShape::kBox, center, half_size, yaw, label, material, reflectivity};
}

ScenePrimitive ScenePrimitive::cylinder(const Eigen::Vector3d& center, double radius,
                                        double half_height, uint32_t label, Material material,
                                        float reflectivity) {
  return {PrimitiveShape::kCylinder,
          center,
          Eigen::Vector3d(radius, radius, half_height),
          0.0,
          label,
          material,
          reflectivity};
}

ScenePrimitive ScenePrimitive::ellipsoid(const Eigen::Vector3d& center,
                                         const Eigen::Vector3d& radii, double yaw, uint32_t label,
                                         Material material, float reflectivity) {
  return {PrimitiveShape::kEllipsoid, center, radii, yaw, label, material, reflectivity};
}

bool ScenePrimitive::intersect(const SceneRay& ray, double min_distance, double max_distance,
                               double& distance, Eigen::Vector3d& normal) const {
  return intersect(ray, min_distance, max_distance, distance, normal, std::cos(yaw), std::sin(yaw));
}

bool ScenePrimitive::intersect(const SceneRay& ray, double min_distance, double max_distance,
                               double& distance, Eigen::Vector3d& normal, double cos_yaw,
                               double sin_yaw) const {
  switch (shape) {
    case PrimitiveShape::kBox:
      return intersectBox(*this, ray, min_distance, max_distance, distance, normal, cos_yaw,
                          sin_yaw);
    case PrimitiveShape::kCylinder:
      return intersectCylinder(*this, ray, min_distance, max_distance, distance, normal);
    case PrimitiveShape::kEllipsoid:
      return intersectEllipsoid(*this, ray, min_distance, max_distance, distance, normal, cos_yaw,
                                sin_yaw);
  }
  return false;
}

Eigen::Vector3d ScenePrimitive::boundsMin() const { return 2.0 * center - boundsMax(); }

Eigen::Vector3d ScenePrimitive::boundsMax() const {
  if (shape == PrimitiveShape::kCylinder) return center + half_size;
  // The footprint of a turned box or ellipsoid fits in the turned box's footprint.
  const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  const double ex = c * half_size.x() + s * half_size.y();
  const double ey = s * half_size.x() + c * half_size.y();
  return center + Eigen::Vector3d(ex, ey, half_size.z());
}

ScenePrimitive ScenePrimitive::transformed(double yaw_change, const Eigen::Vector3d& offset) const {
  ScenePrimitive out = *this;
  const double c = std::cos(yaw_change), s = std::sin(yaw_change);
  out.center = toWorld(center, c, s) + offset;
  out.yaw = yaw + yaw_change;
  return out;
}

}  // namespace lps
