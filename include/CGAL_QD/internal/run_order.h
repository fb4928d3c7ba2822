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

/// The runs of `lanes` (open), one per entry, in nearest-neighbour order from the
/// first lane's start, each oriented from the end it is entered at. O(runs^2).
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
  return out;
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_RUN_ORDER_H
