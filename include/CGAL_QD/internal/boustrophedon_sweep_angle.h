// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_BOUSTROPHEDON_SWEEP_ANGLE_H
#define CGAL_QD_INTERNAL_BOUSTROPHEDON_SWEEP_ANGLE_H

// The sweep directions the boustrophedon planner tries when none is given: lanes
// parallel to the long edges of the outer ring (what field planners do: a field is
// worked along its longest side) and a uniform set, so that a round or ragged
// outline still gets a spread of directions.

#include <CGAL_QD/default_types.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// Distance between two directions of lines (degrees, modulo 180).
inline double bcd_angle_gap(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}

/// Candidate sweep angles in [0, 180) (the sweep moves along the angle, the lanes
/// are perpendicular to it): first the directions that make lanes parallel to the
/// outer ring's edges, edges within `merge_deg` of each other pooled and the pools
/// ranked by their total length, then 0, step, 2·step, … not within `merge_deg` of
/// those. At most `max_count` in all; the uniform set is always kept whole (when it
/// fits), so that 0 — the fixed default of old — is always tried.
inline std::vector<double> bcd_sweep_candidates(const std::vector<Point_2>& outer, double step_deg,
                                                std::size_t max_count, double merge_deg = 1.0) {
  const double pi = 3.14159265358979323846;
  std::vector<double> uniform;
  const std::size_t n_uniform = std::size_t(std::ceil(180.0 / step_deg - 1e-9));
  for (std::size_t k = 0; k < n_uniform && uniform.size() < max_count; ++k) uniform.push_back(double(k) * step_deg);
  const std::size_t budget = max_count > uniform.size() ? max_count - uniform.size() : 0;

  // pools of edge directions: bin of width merge_deg → (total length, length-weighted offset in the bin)
  std::map<long, std::pair<double, double>> pools;
  const long bins = std::max(1L, long(std::lround(180.0 / merge_deg)));
  for (std::size_t i = 0; i < outer.size(); ++i) {
    const Point_2& a = outer[i];
    const Point_2& b = outer[(i + 1) % outer.size()];
    const double dx = b.x() - a.x(), dy = b.y() - a.y(), l = std::hypot(dx, dy);
    if (!(l > 0)) continue;
    double sweep = std::fmod(std::atan2(dy, dx) * 180.0 / pi + 90.0 + 360.0, 180.0);  // lanes along the edge
    const double pos = sweep / merge_deg;
    const long bin = long(std::floor(pos)) % bins;
    auto& p = pools[bin];
    p.first += l;
    p.second += l * (pos - std::floor(pos));
  }
  std::vector<std::pair<double, double>> ranked;  // (total length, angle)
  for (const auto& [bin, p] : pools) ranked.emplace_back(p.first, (double(bin) + p.second / p.first) * merge_deg);
  std::sort(ranked.begin(), ranked.end(), [](const auto& x, const auto& y) { return x.first > y.first; });

  std::vector<double> out;
  for (const auto& r : ranked) {
    if (out.size() >= budget) break;
    const bool near = std::any_of(out.begin(), out.end(), [&](double a) { return bcd_angle_gap(a, r.second) < merge_deg; });
    if (!near) out.push_back(r.second);
  }
  const std::size_t edge_count = out.size();
  for (double u : uniform) {
    const bool near = std::any_of(out.begin(), out.begin() + std::ptrdiff_t(edge_count),
                                  [&](double a) { return bcd_angle_gap(a, u) < merge_deg && u != 0.0; });
    if (!near) out.push_back(u);
  }
  return out;
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_BOUSTROPHEDON_SWEEP_ANGLE_H
