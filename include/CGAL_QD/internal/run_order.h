// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_RUN_ORDER_H
#define CGAL_QD_INTERNAL_RUN_ORDER_H

// The order in which the runs of a cell swept once are driven.
//
// The lanes' own order across the cell is the boustrophedon, and it is right where
// every lane is whole. Partial lanes break it: after a short run in the middle of the
// cell the next lane's nearer end may be a cell's length away, and the path drives
// back over covered ground to get there (the long diagonal turns of a fanning field).
// Driving instead from each run's end to the nearest end of a run not yet driven pairs
// the partial runs with their neighbours, which end where they do. Nearest-neighbour
// orders can strand a run and fetch it late, so plan_coverage_path assembles the path
// both ways and keeps the shorter. `driving_length` (straight joins) is the cheaper
// estimate the sub-strips are judged by.

#include <CGAL_QD/internal/lanes.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// Length of driving lanes (each as its runs) in order, each lane from the end nearer
/// to where the last one ended (as Path_assembler::drive does), the joins straight (a
/// lower bound of the turns, which may go round the boundary).
inline double driving_length(const std::vector<std::vector<Lane>>& lanes) {
  double length = 0;
  std::optional<Vec3> here;
  for (const auto& runs : lanes) {
    if (runs.empty()) continue;
    const Vec3 a = runs.front().points.front(), b = runs.back().points.back();
    const bool reverse = here && (b - *here).squaredNorm() < (a - *here).squaredNorm();
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const Lane& run = runs[reverse ? runs.size() - 1 - r : r];
      if (here) length += ((reverse ? run.points.back() : run.points.front()) - *here).norm();
      length += run.length();
      here = reverse ? run.points.front() : run.points.back();
    }
  }
  return length;
}

/// Shortens an order of runs (one per entry, each oriented as it is driven) by 2-opt
/// moves on the straight joins: reversing the runs i+1..j (and each run in it) replaces
/// the joins (i, i+1) and (j, j+1) by (i, j) and (i+1, j+1). A nearest-neighbour order
/// strands runs and fetches them late, by joins across the cell (nl_field_188: three
/// joins of 20-62 m, 5 % of the path); each such pair of crossing joins is undone
/// here. The first run stays first (the cell is entered there). At most `max_rounds`
/// rounds of O(runs^2) each.
inline void improve_run_order(std::vector<std::vector<Lane>>& order, int max_rounds = 40) {
  const std::size_t n = order.size();
  if (n < 3) return;
  auto head = [&](std::size_t i) { return order[i].front().points.front(); };
  auto tail = [&](std::size_t i) { return order[i].front().points.back(); };
  for (int round = 0; round < max_rounds; ++round) {
    bool improved = false;
    for (std::size_t i = 0; i + 1 < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const double before = (head(i + 1) - tail(i)).norm() + (j + 1 < n ? (head(j + 1) - tail(j)).norm() : 0.0);
        const double after = (tail(j) - tail(i)).norm() + (j + 1 < n ? (head(j + 1) - head(i + 1)).norm() : 0.0);
        if (after >= before - 1e-9 * (1 + before)) continue;
        std::reverse(order.begin() + std::ptrdiff_t(i + 1), order.begin() + std::ptrdiff_t(j + 1));
        for (std::size_t k = i + 1; k <= j; ++k) {
          Lane& run = order[k].front();
          std::reverse(run.points.begin(), run.points.end());
          std::reverse(run.faces.begin(), run.faces.end());
        }
        improved = true;
      }
    if (!improved) return;
  }
}

/// The runs of `lanes` (open), one per entry, in nearest-neighbour order from the
/// first lane's start, each oriented from the end it is entered at, then shortened by
/// `improve_run_order`. O(runs^2) per round.
inline std::vector<std::vector<Lane>> nearest_run_order(const std::vector<std::vector<Lane>>& lanes) {
  std::vector<const Lane*> runs;
  for (const auto& l : lanes)
    for (const Lane& r : l)
      if (r.points.size() >= 2) runs.push_back(&r);
  std::vector<std::vector<Lane>> out;
  if (runs.empty()) return out;
  std::vector<char> driven(runs.size(), 0);
  auto take = [&](std::size_t i, bool reverse) {
    driven[i] = 1;
    Lane run = *runs[i];
    if (reverse) {
      std::reverse(run.points.begin(), run.points.end());
      std::reverse(run.faces.begin(), run.faces.end());
    }
    out.push_back({std::move(run)});
  };
  take(0, false);
  for (std::size_t step = 1; step < runs.size(); ++step) {
    const Vec3 here = out.back().front().points.back();
    std::size_t best = 0;
    bool best_reverse = false;
    double best_d2 = 1e300;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (driven[i]) continue;
      const double da = (runs[i]->points.front() - here).squaredNorm(), db = (runs[i]->points.back() - here).squaredNorm();
      if (da < best_d2) { best_d2 = da; best = i; best_reverse = false; }
      if (db < best_d2) { best_d2 = db; best = i; best_reverse = true; }
    }
    take(best, best_reverse);
  }
  improve_run_order(out);
  return out;
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_RUN_ORDER_H
