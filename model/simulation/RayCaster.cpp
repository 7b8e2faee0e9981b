#include "model/simulation/RayCaster.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>

namespace lps {
namespace {

std::atomic<uint64_t> next_build_id{1};

// Per-thread marks so that a solid spanning many cells is tested once per ray. A sweep casts
// each ray into two casters (static scene, moving things), so each thread keeps a few sets,
// reusing the least recently used one.
struct TestedMarks {
  uint64_t build_id = 0;
  uint64_t last_use = 0;
  uint32_t stamp = 0;
  std::vector<uint32_t> marks;
};

TestedMarks& testedMarks(uint64_t build_id, std::size_t count) {
  thread_local std::array<TestedMarks, 4> sets;
  thread_local uint64_t uses = 0;
  TestedMarks* m = nullptr;
  for (auto& set : sets) {
    if (set.build_id == build_id && set.marks.size() == count) m = &set;
  }
  if (!m) {
    m = &*std::min_element(sets.begin(), sets.end(),
                           [](const auto& a, const auto& b) { return a.last_use < b.last_use; });
    m->build_id = build_id;
    m->stamp = 0;
    m->marks.assign(count, 0);
  }
  m->last_use = ++uses;
  if (++m->stamp == 0) {  // wrapped: start over
    std::fill(m->marks.begin(), m->marks.end(), 0);
    m->stamp = 1;
  }
  return *m;
}

}  // namespace

RayCaster::RayCaster(std::vector<ScenePrimitive> primitives, const GroundMap* ground,
                     const RayCasterOptions& options, const GroundRelief* relief)
    : primitives_(std::move(primitives)),
      ground_(ground),
      relief_(relief),
      cell_(options.cell_size) {
  build_id_ = next_build_id++;
  yaw_trig_.reserve(primitives_.size());
  for (const auto& p : primitives_) yaw_trig_.push_back({std::cos(p.yaw), std::sin(p.yaw)});
  double max_x = 0.0, max_y = 0.0;
  if (primitives_.empty()) {
    columns_ = rows_ = 0;
    cell_start_.assign(1, 0);
    return;
  }
  min_x_ = min_y_ = std::numeric_limits<double>::infinity();
  max_x = max_y = -std::numeric_limits<double>::infinity();
  for (const auto& p : primitives_) {
    const Eigen::Vector3d lo = p.boundsMin(), hi = p.boundsMax();
    min_x_ = std::min(min_x_, lo.x());
    min_y_ = std::min(min_y_, lo.y());
    max_x = std::max(max_x, hi.x());
    max_y = std::max(max_y, hi.y());
  }
  columns_ = std::max(1, static_cast<int>(std::ceil((max_x - min_x_) / cell_)));
  rows_ = std::max(1, static_cast<int>(std::ceil((max_y - min_y_) / cell_)));
  const std::size_t cells = static_cast<std::size_t>(columns_) * rows_;
  cell_top_.assign(cells, -std::numeric_limits<float>::infinity());
  std::vector<uint32_t> counts(cells + 1, 0);
  auto cellRange = [&](const ScenePrimitive& p, int& c0, int& c1, int& r0, int& r1) {
    const Eigen::Vector3d lo = p.boundsMin(), hi = p.boundsMax();
    c0 = std::clamp(static_cast<int>(std::floor((lo.x() - min_x_) / cell_)), 0, columns_ - 1);
    c1 = std::clamp(static_cast<int>(std::floor((hi.x() - min_x_) / cell_)), 0, columns_ - 1);
    r0 = std::clamp(static_cast<int>(std::floor((lo.y() - min_y_) / cell_)), 0, rows_ - 1);
    r1 = std::clamp(static_cast<int>(std::floor((hi.y() - min_y_) / cell_)), 0, rows_ - 1);
  };
  for (const auto& p : primitives_) {
    int c0, c1, r0, r1;
    cellRange(p, c0, c1, r0, r1);
    const float top = static_cast<float>(p.boundsMax().z());
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const std::size_t cell = static_cast<std::size_t>(r) * columns_ + c;
        ++counts[cell + 1];
        cell_top_[cell] = std::max(cell_top_[cell], top);
      }
    }
  }
  for (std::size_t i = 1; i <= cells; ++i) counts[i] += counts[i - 1];
  cell_start_ = counts;
  cell_items_.resize(counts[cells]);
  std::vector<uint32_t> fill(counts.begin(), counts.end() - 1);
  for (uint32_t i = 0; i < primitives_.size(); ++i) {
    int c0, c1, r0, r1;
    cellRange(primitives_[i], c0, c1, r0, r1);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c)
        cell_items_[fill[static_cast<std::size_t>(r) * columns_ + c]++] = i;
    }
  }
}

void RayCaster::fillHit(const ScenePrimitive& p, double distance, const Eigen::Vector3d& normal,
                        RayHit& hit) const {
  hit.distance = distance;
  hit.normal = normal;
  hit.label = p.label;
  hit.material = p.material;
  hit.reflectivity = p.reflectivity;
}

double RayCaster::groundHeight(double x, double y) const {
  return ground_ && relief_ ? relief_->height(x, y) : 0.0;
}

bool RayCaster::groundDistance(const SceneRay& ray, double min_distance, double max_distance,
                               double& distance) const {
  if (!ground_) return false;
  if (relief_) return relief_->intersect(ray, min_distance, max_distance, distance);
  if (ray.direction.z() >= -1e-12) return false;
  distance = -ray.origin.z() / ray.direction.z();
  return distance > min_distance && distance < max_distance;
}

bool RayCaster::groundHit(const SceneRay& ray, double min_distance, double max_distance,
                          RayHit& hit) const {
  double t = 0.0;
  if (!groundDistance(ray, min_distance, max_distance, t)) return false;
  fillGroundHit(ray, t, hit);
  return true;
}

void RayCaster::fillGroundHit(const SceneRay& ray, double distance, RayHit& hit) const {
  const Eigen::Vector3d at = ray.origin + distance * ray.direction;
  const GroundKind kind = ground_->at(at.x(), at.y());
  hit.distance = distance;
  hit.normal = relief_ ? relief_->normal(at.x(), at.y()) : Eigen::Vector3d::UnitZ();
  hit.label = groundSemantic(kind);
  hit.material = groundMaterial(kind);
  hit.reflectivity = surfaceMaterial(hit.material).reflectivity;
}

bool RayCaster::cast(const SceneRay& ray, double min_distance, double max_distance,
                     RayHit& hit) const {
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& d = ray.direction;
  double t_end = max_distance;
  double ground_t = 0.0;
  const bool ground_ahead = groundDistance(ray, min_distance, max_distance, ground_t);
  if (ground_ahead) t_end = ground_t;
  double best = t_end;
  bool found = false;
  if (columns_ > 0) {
    // Clip the ray's footprint to the grid.
    double t0 = min_distance, t1 = t_end;
    const double lo[2] = {min_x_, min_y_};
    const double hi[2] = {min_x_ + columns_ * cell_, min_y_ + rows_ * cell_};
    bool inside = true;
    for (int a = 0; a < 2 && inside; ++a) {
      if (std::abs(d[a]) < 1e-12) {
        inside = o[a] >= lo[a] && o[a] <= hi[a];
        continue;
      }
      double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      inside = t0 <= t1;
    }
    if (inside) {
      TestedMarks& marks = testedMarks(build_id_, primitives_.size());
      const double start_x = o.x() + t0 * d.x(), start_y = o.y() + t0 * d.y();
      int cx =
          std::clamp(static_cast<int>(std::floor((start_x - min_x_) / cell_)), 0, columns_ - 1);
      int cy = std::clamp(static_cast<int>(std::floor((start_y - min_y_) / cell_)), 0, rows_ - 1);
      const int step_x = d.x() > 0 ? 1 : -1, step_y = d.y() > 0 ? 1 : -1;
      const double inf = std::numeric_limits<double>::infinity();
      const double delta_x = std::abs(d.x()) > 1e-12 ? cell_ / std::abs(d.x()) : inf;
      const double delta_y = std::abs(d.y()) > 1e-12 ? cell_ / std::abs(d.y()) : inf;
      double next_x = inf, next_y = inf;
      if (delta_x < inf) {
        const double edge = min_x_ + (cx + (step_x > 0 ? 1 : 0)) * cell_;
        next_x = (edge - o.x()) / d.x();
      }
      if (delta_y < inf) {
        const double edge = min_y_ + (cy + (step_y > 0 ? 1 : 0)) * cell_;
        next_y = (edge - o.y()) / d.y();
      }
      double t_enter = t0;
      while (true) {
        const double t_exit = std::min({next_x, next_y, t1});
        const std::size_t cell = static_cast<std::size_t>(cy) * columns_ + cx;
        // Lowest z of the ray inside this cell; skip cells whose solids are all below it.
        const double ray_low = o.z() + d.z() * (d.z() > 0 ? t_enter : std::min(t_exit, best));
        if (ray_low <= cell_top_[cell]) {
          for (uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
            const uint32_t index = cell_items_[k];
            if (marks.marks[index] == marks.stamp) continue;
            marks.marks[index] = marks.stamp;
            double t;
            Eigen::Vector3d normal;
            const auto& [c, s] = yaw_trig_[index];
            if (primitives_[index].intersect(ray, min_distance, best, t, normal, c, s)) {
              fillHit(primitives_[index], t, normal, hit);
              best = t;
              found = true;
            }
          }
        }
        if (best <= t_exit || t_exit >= t1) break;
        t_enter = t_exit;
        if (next_x < next_y) {
          cx += step_x;
          next_x += delta_x;
          if (cx < 0 || cx >= columns_) break;
        } else {
          cy += step_y;
          next_y += delta_y;
          if (cy < 0 || cy >= rows_) break;
        }
      }
    }
  }
  if (found || !ground_ahead) return found;
  fillGroundHit(ray, ground_t, hit);
  return true;
}

bool RayCaster::castBruteForce(const SceneRay& ray, double min_distance, double max_distance,
                               RayHit& hit) const {
  double best = max_distance;
  bool found = groundHit(ray, min_distance, max_distance, hit);
  if (found) best = hit.distance;
  for (const auto& p : primitives_) {
    double t;
    Eigen::Vector3d normal;
    if (p.intersect(ray, min_distance, best, t, normal)) {
      fillHit(p, t, normal, hit);
      best = t;
      found = true;
    }
  }
  return found;
}

}  // namespace lps
