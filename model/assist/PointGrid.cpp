#include "model/assist/PointGrid.h"

#include <algorithm>
#include <cmath>

namespace lps {
namespace {
constexpr int64_t kAxisBias = 1 << 20;  // 21 bits per axis
}

uint64_t PointGrid::keyOf(int64_t x, int64_t y, int64_t z) const {
  return (static_cast<uint64_t>(x + kAxisBias) << 42) |
         (static_cast<uint64_t>(y + kAxisBias) << 21) | static_cast<uint64_t>(z + kAxisBias);
}

PointGrid::PointGrid(const std::vector<Eigen::Vector3f>& points, float cell)
    : points_(&points), cell_(cell), inverse_cell_(1.f / cell) {
  std::vector<std::pair<uint64_t, uint32_t>> keyed;
  keyed.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f& p = points[i];
    if (!p.allFinite()) continue;
    const Eigen::Vector3f c = (p * inverse_cell_).array().floor();
    keyed.emplace_back(keyOf(static_cast<int64_t>(c.x()), static_cast<int64_t>(c.y()),
                             static_cast<int64_t>(c.z())),
                       static_cast<uint32_t>(i));
  }
  std::sort(keyed.begin(), keyed.end());
  order_.reserve(keyed.size());
  cells_.reserve(keyed.size() / 4 + 16);
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    if (i == 0 || keyed[i].first != keyed[i - 1].first) {
      cells_[keyed[i].first] = {static_cast<uint32_t>(i), 0u};
    }
    ++cells_[keyed[i].first].second;
    order_.push_back(keyed[i].second);
  }
}

template <class Visit>
void PointGrid::visitAround(const Eigen::Vector3f& q, Visit&& visit) const {
  const Eigen::Vector3f c = (q * inverse_cell_).array().floor();
  const int64_t cx = static_cast<int64_t>(c.x()), cy = static_cast<int64_t>(c.y()),
                cz = static_cast<int64_t>(c.z());
  for (int64_t dx = -1; dx <= 1; ++dx) {
    for (int64_t dy = -1; dy <= 1; ++dy) {
      for (int64_t dz = -1; dz <= 1; ++dz) {
        const auto it = cells_.find(keyOf(cx + dx, cy + dy, cz + dz));
        if (it == cells_.end()) continue;
        const auto [first, count] = it->second;
        for (uint32_t k = first; k < first + count; ++k) visit(order_[k]);
      }
    }
  }
}

int64_t PointGrid::nearest(const Eigen::Vector3f& q, float radius) const {
  if (!q.allFinite()) return -1;
  const Eigen::Vector3f c = (q * inverse_cell_).array().floor();
  const int64_t cx = static_cast<int64_t>(c.x()), cy = static_cast<int64_t>(c.y()),
                cz = static_cast<int64_t>(c.z());
  const int64_t shells = static_cast<int64_t>(std::ceil(radius * inverse_cell_));
  int64_t best = -1;
  float best_d2 = radius * radius;
  const auto visitCell = [&](int64_t x, int64_t y, int64_t z) {
    const auto it = cells_.find(keyOf(x, y, z));
    if (it == cells_.end()) return;
    const auto [first, count] = it->second;
    for (uint32_t k = first; k < first + count; ++k) {
      const uint32_t i = order_[k];
      const float d2 = ((*points_)[i] - q).squaredNorm();
      // Ties go to the lower index, so the answer does not depend on the visiting order.
      if (d2 < best_d2 || (d2 == best_d2 && best >= 0 && i < best)) best_d2 = d2, best = i;
    }
  };
  // Shells of cells by Chebyshev distance; a point in shell s + 1 is at least s cells away,
  // so once the best point is nearer than that the search is over.
  for (int64_t s = 0; s <= shells; ++s) {
    for (int64_t dx = -s; dx <= s; ++dx) {
      for (int64_t dy = -s; dy <= s; ++dy) {
        const bool face = std::abs(dx) == s || std::abs(dy) == s;
        for (int64_t dz = -s; dz <= s; dz += (face || s == 0) ? 1 : 2 * s) {
          visitCell(cx + dx, cy + dy, cz + dz);
        }
      }
    }
    const float reach = static_cast<float>(s) * cell_;
    if (best >= 0 && best_d2 <= reach * reach) break;
  }
  return best;
}

void PointGrid::nearestK(const Eigen::Vector3f& q, std::size_t k, float radius,
                         std::vector<std::pair<float, uint32_t>>& out) const {
  out.clear();
  if (!q.allFinite() || k == 0) return;
  const Eigen::Vector3f c = (q * inverse_cell_).array().floor();
  const int64_t cx = static_cast<int64_t>(c.x()), cy = static_cast<int64_t>(c.y()),
                cz = static_cast<int64_t>(c.z());
  const int64_t shells = static_cast<int64_t>(std::ceil(radius * inverse_cell_));
  const float r2 = radius * radius;
  for (int64_t s = 0; s <= shells; ++s) {
    for (int64_t dx = -s; dx <= s; ++dx) {
      for (int64_t dy = -s; dy <= s; ++dy) {
        const bool face = std::abs(dx) == s || std::abs(dy) == s;
        for (int64_t dz = -s; dz <= s; dz += (face || s == 0) ? 1 : 2 * s) {
          const auto it = cells_.find(keyOf(cx + dx, cy + dy, cz + dz));
          if (it == cells_.end()) continue;
          const auto [first, count] = it->second;
          for (uint32_t j = first; j < first + count; ++j) {
            const float d2 = ((*points_)[order_[j]] - q).squaredNorm();
            if (d2 < r2) out.emplace_back(d2, order_[j]);
          }
        }
      }
    }
    // Points of later shells are at least s cells away.
    if (out.size() >= k) {
      std::nth_element(out.begin(), out.begin() + (k - 1), out.end());
      const float reach = static_cast<float>(s) * cell_;
      if (out[k - 1].first <= reach * reach) break;
    }
  }
  std::sort(out.begin(), out.end());
  if (out.size() > k) out.resize(k);
}

void PointGrid::within(const Eigen::Vector3f& q, float radius, std::vector<uint32_t>& out) const {
  out.clear();
  if (!q.allFinite()) return;
  const float r2 = radius * radius;
  visitAround(q, [&](uint32_t i) {
    if (((*points_)[i] - q).squaredNorm() <= r2) out.push_back(i);
  });
}

}  // namespace lps
