// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_LANE_EXCESS_H
#define CGAL_QD_INTERNAL_LANE_EXCESS_H

// How many more lanes than the area needs whole leaves would take, before any lane is
// traced: the estimate that ranks candidate foliations (a disk's rectangle corners,
// a closed surface's Strebel forms) so that only the promising ones are planned.
//
// Lanes along the level lines of a potential u are spaced as 1/|grad u|, and each is
// placed where the gap beside it is widest, so within a band of u the lanes are as
// dense everywhere as the band needs where |grad u| is smallest (its 5th percentile by
// area, so that the singularities at corners and zeros do not decide). The excess is
// the area mean of |grad u| over that low value: 1 when the leaves are evenly spaced
// along each of them, large where they fan out or crowd. A change of spacing from one
// band to the next costs nothing (the spacing follows it), so the bands are not
// compared with each other.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// A piece of the surface for the estimate: the |grad u| on it, its area, its band
/// (pieces of one band lie between two nearby level lines of one cell).
struct Banded_gradient {
  double gradient = 0;
  double area = 0;
  std::size_t band = 0;
};

/// The lane excess of `pieces` (>= 1; infinity for no area). Pieces without a gradient
/// (a face with its three corners on one level) count with excess 1.
inline double lane_excess(const std::vector<Banded_gradient>& pieces) {
  std::size_t bands = 0;
  for (const Banded_gradient& p : pieces) bands = std::max(bands, p.band + 1);
  std::vector<std::vector<std::pair<double, double>>> in_band(bands); // (|grad u|, area)
  for (const Banded_gradient& p : pieces)
    if (p.gradient > 0) in_band[p.band].push_back({p.gradient, p.area});
  std::vector<double> low(bands, 0.0);
  for (std::size_t k = 0; k < bands; ++k) {
    std::vector<std::pair<double, double>>& b = in_band[k];
    std::sort(b.begin(), b.end());
    double total = 0, acc = 0;
    for (const auto& x : b) total += x.second;
    for (const auto& [g, a] : b) {
      if (acc < 0.05 * total) low[k] = g;
      acc += a;
    }
  }
  double excess = 0, area = 0;
  for (const Banded_gradient& p : pieces) {
    const double lo = low[p.band];
    excess += p.area * (lo > 0 ? std::max(1.0, p.gradient / lo) : 1.0);
    area += p.area;
  }
  return area > 0 ? excess / area : std::numeric_limits<double>::infinity();
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_LANE_EXCESS_H
