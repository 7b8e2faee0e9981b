#include "model/assist/GroundSegmentation.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "model/assist/BeamGroundGrowth.h"
#include "model/assist/BeamNeighbours.h"
#include "model/assist/VerticalFeet.h"

namespace lps {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr int kZones = 4;

// Where each zone's bins start in the flat bin list, which global ring each zone starts at, and
// the zones' range bounds.
struct ZoneLayout {
  std::array<float, kZones + 1> bounds{};
  std::array<int, kZones> first_bin{};
  std::array<int, kZones> first_ring{};
  int bin_count = 0;

  explicit ZoneLayout(const GroundSegmentationOptions& o) {
    // The paper's zone bounds: min, (7 min + max) / 8, (3 min + max) / 4, (min + max) / 2, max.
    const float a = o.min_range, b = o.max_range;
    bounds = {a, (7 * a + b) / 8, (3 * a + b) / 4, (a + b) / 2, b};
    int ring = 0;
    for (int z = 0; z < kZones; ++z) {
      first_bin[z] = bin_count;
      first_ring[z] = ring;
      bin_count += o.zone_rings[z] * o.zone_sectors[z];
      ring += o.zone_rings[z];
    }
  }

  // -1 outside [min_range, max_range).
  int binOf(float x, float y, const GroundSegmentationOptions& o, int* global_ring) const {
    const float r = std::sqrt(x * x + y * y);
    if (!(r >= bounds[0] && r < bounds[kZones])) return -1;
    int z = 0;
    while (z + 1 < kZones && r >= bounds[z + 1]) ++z;
    const int rings = o.zone_rings[z], sectors = o.zone_sectors[z];
    const int ring =
        std::min(rings - 1, static_cast<int>((r - bounds[z]) / (bounds[z + 1] - bounds[z]) *
                                             static_cast<float>(rings)));
    const float turn = (std::atan2(y, x) + kPi) / (2 * kPi);
    const int sector = std::min(sectors - 1, static_cast<int>(turn * static_cast<float>(sectors)));
    *global_ring = first_ring[z] + ring;
    return first_bin[z] + ring * sectors + sector;
  }

  // The bin one ring width closer to the sensor along the point's bearing; null inside the
  // first ring.
  const GroundPlane* innerBin(float x, float y, const GroundSegmentationOptions& o,
                              const std::vector<GroundPlane>& planes) const {
    const float r = std::sqrt(x * x + y * y);
    int z = 0;
    while (z + 1 < kZones && r >= bounds[z + 1]) ++z;
    const float step = (bounds[z + 1] - bounds[z]) / static_cast<float>(o.zone_rings[z]);
    if (r <= step) return nullptr;
    const float scale = (r - step) / r;
    int ring = 0;
    const int b = binOf(x * scale, y * scale, o, &ring);
    return b < 0 ? nullptr : &planes[b];
  }
};

struct RunningStats {
  double sum = 0, sum2 = 0;
  int n = 0;
  void add(double v) {
    sum += v;
    sum2 += v * v;
    ++n;
  }
  int count() const { return n; }
  float mean() const { return n ? static_cast<float>(sum / n) : 0.f; }
  float deviation() const {
    if (!n) return 0.f;
    const double m = sum / n;
    return static_cast<float>(std::sqrt(std::max(0.0, sum2 / n - m * m)));
  }
};

struct PlaneFit {
  Eigen::Vector3f normal{0.f, 0.f, 1.f};
  Eigen::Vector3f mean{0.f, 0.f, 0.f};
  float flatness = 0.f;
  bool valid = false;
};

PlaneFit fitPlane(const std::vector<LidarPoint>& pts, const std::vector<int32_t>& idx) {
  PlaneFit fit;
  if (idx.size() < 3) return fit;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int32_t i : idx) sum += Eigen::Vector3d(pts[i].x, pts[i].y, pts[i].z);
  const Eigen::Vector3d mean = sum / static_cast<double>(idx.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int32_t i : idx) {
    const Eigen::Vector3d d = Eigen::Vector3d(pts[i].x, pts[i].y, pts[i].z) - mean;
    cov += d * d.transpose();
  }
  cov /= static_cast<double>(idx.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(cov);
  Eigen::Vector3d n = solver.eigenvectors().col(0);  // eigenvalues ascending
  if (n.z() < 0) n = -n;
  fit.normal = n.cast<float>();
  fit.mean = mean.cast<float>();
  fit.flatness = static_cast<float>(std::max(0.0, solver.eigenvalues()(0)));
  fit.valid = n.allFinite();
  return fit;
}

// Mean height of the `count` lowest of `idx[first..]`, which it partly reorders.
float lowestMean(const std::vector<LidarPoint>& pts, std::vector<int32_t>& idx, std::size_t first,
                 int count) {
  if (first >= idx.size()) return 0.f;
  const std::size_t n = std::min(idx.size() - first, static_cast<std::size_t>(count));
  const auto by_height = [&](int32_t a, int32_t b) { return pts[a].z < pts[b].z; };
  std::nth_element(idx.begin() + first, idx.begin() + first + n - 1, idx.end(), by_height);
  double sum = 0;
  for (std::size_t k = first; k < first + n; ++k) sum += pts[idx[k]].z;
  return static_cast<float>(sum / static_cast<double>(n));
}

// Moves points below `noise_below` to the front and returns how many: in the first zone, points
// far below the ground are mirror reflections and must not pull the seeds down.
std::size_t setAsideNoise(const std::vector<LidarPoint>& pts, std::vector<int32_t>& idx,
                          float noise_below) {
  const auto it =
      std::partition(idx.begin(), idx.end(), [&](int32_t i) { return pts[i].z < noise_below; });
  return static_cast<std::size_t>(it - idx.begin());
}

// Signed distance of a point to the plane through `mean` with normal `n`.
float planeDistance(const PlaneFit& f, const LidarPoint& p) {
  return f.normal.x() * (p.x - f.mean.x()) + f.normal.y() * (p.y - f.mean.y()) +
         f.normal.z() * (p.z - f.mean.z());
}

// Region-wise vertical planes: where the lowest points of a bin stand on a wall (their plane is
// steep), the wall's points near the ground would tilt the ground plane; they are moved in
// front of `first` (out of the candidates) for as long as the lowest points keep being a wall.
std::size_t removeWalls(const std::vector<LidarPoint>& pts, std::vector<int32_t>& idx,
                        std::size_t first, const GroundSegmentationOptions& o) {
  std::vector<int32_t> seeds;
  for (int round = 0; round < o.wall_rounds && idx.size() - first >= 3; ++round) {
    const float top = lowestMean(pts, idx, first, o.seed_points) + o.wall_seed_margin;
    seeds.clear();
    for (std::size_t k = first; k < idx.size(); ++k) {
      if (pts[idx[k]].z < top) seeds.push_back(idx[k]);
    }
    const PlaneFit wall = fitPlane(pts, seeds);
    if (!wall.valid || wall.normal.z() >= o.min_upright - 0.1f) break;
    const auto it = std::partition(idx.begin() + first, idx.end(), [&](int32_t i) {
      return std::abs(planeDistance(wall, pts[i])) < o.wall_distance;
    });
    first = static_cast<std::size_t>(it - idx.begin());
  }
  return first;
}

// Region-wise ground plane: seeds from the lowest points, refit on the points near the plane.
GroundPlane fitBin(const std::vector<LidarPoint>& pts, std::vector<int32_t>& idx, std::size_t first,
                   const GroundSegmentationOptions& o, std::vector<int32_t>& ground) {
  GroundPlane plane;
  plane.points = static_cast<int>(idx.size());
  ground.clear();
  if (o.wall_rounds > 0) first = removeWalls(pts, idx, first, o);
  const float seed_top = lowestMean(pts, idx, first, o.seed_points) + o.seed_margin;
  for (std::size_t k = first; k < idx.size(); ++k) {
    if (pts[idx[k]].z < seed_top) ground.push_back(idx[k]);
  }
  PlaneFit fit;
  std::vector<int32_t> next;
  for (int it = 0; it < o.iterations; ++it) {
    fit = fitPlane(pts, ground);
    if (!fit.valid) break;
    const float d = -fit.normal.dot(fit.mean);
    next.clear();
    for (std::size_t k = first; k < idx.size(); ++k) {
      const int32_t i = idx[k];
      const float dist =
          fit.normal.x() * pts[i].x + fit.normal.y() * pts[i].y + fit.normal.z() * pts[i].z + d;
      if (dist < o.plane_distance) next.push_back(i);
    }
    ground.swap(next);
  }
  if (!fit.valid) {
    ground.clear();
    return plane;
  }
  plane.nx = fit.normal.x();
  plane.ny = fit.normal.y();
  plane.nz = fit.normal.z();
  plane.d = -fit.normal.dot(fit.mean);
  plane.elevation = fit.mean.z();
  plane.flatness = fit.flatness;
  return plane;
}

// Median of the lowest-point means of the first zone's bins: the ground's height below the
// sensor wherever the car sees ground around itself.
float estimateSensorHeight(const std::vector<LidarPoint>& pts,
                           std::vector<std::vector<int32_t>>& bins, const ZoneLayout& layout,
                           const GroundSegmentationOptions& o) {
  std::vector<float> lows;
  for (int b = layout.first_bin[0]; b < layout.first_bin[1]; ++b) {
    if (static_cast<int>(bins[b].size()) < o.min_bin_points) continue;
    lows.push_back(lowestMean(pts, bins[b], 0, o.seed_points));
  }
  if (lows.empty()) return 1.73f;  // KITTI's mount height when nothing is seen near the car
  std::nth_element(lows.begin(), lows.begin() + lows.size() / 2, lows.end());
  return std::max(0.1f, -lows[lows.size() / 2]);
}

// The feet of things that stand on the ground (a wall, a fence, a wheel, a leg) lie inside the
// plane's band only because the band is thick. In a small column of space that holds such a
// thing (non-ground points that start near the lowest ground point and rise well above it),
// the ground points that already climb above that lowest point are its foot. Flat ground
// under a bush stays: its points do not climb.
void clearStandingFeet(const std::vector<LidarPoint>& pts, const GroundSegmentationOptions& o,
                       std::vector<uint8_t>& is_ground) {
  struct Column {
    float ground = std::numeric_limits<float>::max();  // lowest ground point
    float start = std::numeric_limits<float>::max();   // lowest non-ground point above it
    float top = -std::numeric_limits<float>::max();    // highest one up to kReach above it
  };
  constexpr float kReach = 2.5f;
  const int side = static_cast<int>(std::ceil(2 * o.max_range / o.foot_cell));
  const float inv = 1.f / o.foot_cell;
  std::vector<int32_t> column_of(pts.size(), -1);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!pts[i].isFinite()) continue;
    const int cx = static_cast<int>(std::floor((pts[i].x + o.max_range) * inv));
    const int cy = static_cast<int>(std::floor((pts[i].y + o.max_range) * inv));
    if (cx >= 0 && cy >= 0 && cx < side && cy < side) column_of[i] = cy * side + cx;
  }
  std::vector<Column> columns(static_cast<std::size_t>(side) * side);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (is_ground[i])
      columns[column_of[i]].ground = std::min(columns[column_of[i]].ground, pts[i].z);
  }
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (is_ground[i] || column_of[i] < 0) continue;
    Column& c = columns[column_of[i]];
    const float above = pts[i].z - c.ground;  // huge negative where the column has no ground
    if (above < 0.f || above > kReach) continue;
    c.start = std::min(c.start, above);
    c.top = std::max(c.top, above);
  }
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!is_ground[i]) continue;
    const Column& c = columns[column_of[i]];
    if (c.start <= o.foot_start && c.top >= o.foot_height && pts[i].z > c.ground + o.foot_lift) {
      is_ground[i] = 0;
    }
  }
}

}  // namespace

std::size_t GroundSegmentation::groundCount() const {
  return static_cast<std::size_t>(std::count(is_ground.begin(), is_ground.end(), uint8_t{1}));
}

GroundSegmentation segmentGround(const Scan& scan, const GroundSegmentationOptions& o) {
  const ZoneLayout layout(o);
  const std::vector<LidarPoint>& pts = scan.points;
  GroundSegmentation out;
  out.is_ground.assign(pts.size(), 0);
  out.bins.assign(layout.bin_count, GroundPlane());

  std::vector<std::vector<int32_t>> bins(layout.bin_count);
  std::vector<int> ring_of_bin(layout.bin_count, 0);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!pts[i].isFinite()) continue;
    int ring = 0;
    const int b = layout.binOf(pts[i].x, pts[i].y, o, &ring);
    if (b < 0) continue;
    bins[b].push_back(static_cast<int32_t>(i));
    ring_of_bin[b] = ring;
  }
  out.sensor_height =
      o.sensor_height > 0.f ? o.sensor_height : estimateSensorHeight(pts, bins, layout, o);
  const float h = out.sensor_height;

  std::vector<std::vector<int32_t>> ground_of_bin(layout.bin_count);
  for (int b = 0; b < layout.bin_count; ++b) {
    if (static_cast<int>(bins[b].size()) < o.min_bin_points) continue;
    const float noise_below = b < layout.first_bin[1] ? -1.5f * h : -1e9f;
    const std::size_t first = setAsideNoise(pts, bins[b], noise_below);
    out.bins[b] = fitBin(pts, bins[b], first, o, ground_of_bin[b]);
  }

  // Near rings: refuse elevated, uneven planes (a car's roof, a hedge's top). Each ring's limits
  // follow what this scan's sure ground bins there (upright, low) show.
  const int near_rings = std::min(o.near_rings, 4);
  std::array<float, 4> elevation_limits = o.elevation_limits;
  std::array<float, 4> revert_flatness{};
  // A plane is the bin's surface only when it holds as many points as a bin needs for a plane
  // at all: one that holds fewer of a well-filled bin's points is fitted to its lowest few (the
  // bottom row of a wall whose foot something hides, reflections below the ground), and the
  // bin's other points stand above it.
  const auto upright = [&](int b) {
    return static_cast<int>(ground_of_bin[b].size()) >= std::max(1, o.min_bin_points) &&
           out.bins[b].nz >= o.min_upright;
  };
  for (int ring = 0; ring < near_rings; ++ring) {
    RunningStats elevation, flatness;
    for (int b = 0; b < layout.bin_count; ++b) {
      if (ring_of_bin[b] != ring || !upright(b)) continue;
      const float e = out.bins[b].elevation + h;
      if (e > o.elevation_limits[ring]) continue;
      elevation.add(e);
      flatness.add(out.bins[b].flatness);
    }
    if (elevation.count() < 3) continue;
    if (o.adaptive_sigmas > 0.f) {
      elevation_limits[ring] = std::min(
          elevation_limits[ring], elevation.mean() + o.adaptive_sigmas * elevation.deviation());
    }
    if (o.revert_sigmas > 0.f) {
      revert_flatness[ring] = flatness.mean() + o.revert_sigmas * flatness.deviation();
    }
  }
  for (int b = 0; b < layout.bin_count; ++b) {
    GroundPlane& p = out.bins[b];
    const int ring = ring_of_bin[b];
    p.ground = upright(b);
    if (p.ground && ring < near_rings && p.elevation + h > elevation_limits[ring]) {
      p.ground = p.flatness < std::max(o.flatness_limits[ring], revert_flatness[ring]);
    }
    if (!p.ground) continue;
    for (int32_t i : ground_of_bin[b]) out.is_ground[i] = 1;
  }
  if (o.borrow_inner_plane) {
    for (int b = 0; b < layout.bin_count; ++b) {
      if (bins[b].empty() || static_cast<int>(bins[b].size()) >= o.min_bin_points) continue;
      for (int32_t i : bins[b]) {
        const GroundPlane* inner = layout.innerBin(pts[i].x, pts[i].y, o, out.bins);
        if (!inner || !inner->ground) continue;
        const float dist =
            inner->nx * pts[i].x + inner->ny * pts[i].y + inner->nz * pts[i].z + inner->d;
        if (dist < o.plane_distance) out.is_ground[i] = 1;
      }
    }
  }
  if (o.grow_slope_degrees > 0.f || o.upright_lean_degrees > 0.f) {
    const BeamNeighbours beams(scan);
    if (o.grow_slope_degrees > 0.f) {
      growGroundAlongBeams(
          scan, beams, out.is_ground,
          BeamGroundGrowthOptions{o.grow_slope_degrees, o.grow_max_gap, o.min_range, o.max_range});
    }
    if (o.upright_lean_degrees > 0.f) {
      out.upright_cleared = out.is_ground;
      clearVerticalFeet(scan, beams, out.is_ground,
                        VerticalFeetOptions()
                            .maxLeanDegrees(o.upright_lean_degrees)
                            .minHeight(o.upright_min_height));
      for (std::size_t i = 0; i < pts.size(); ++i) out.upright_cleared[i] &= !out.is_ground[i];
    }
  }
  if (o.foot_cell > 0.f) clearStandingFeet(pts, o, out.is_ground);
  return out;
}

}  // namespace lps
