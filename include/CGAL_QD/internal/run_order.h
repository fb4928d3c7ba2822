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
// the partial runs with their neighbours, which end where they do; the tour of
// open_tour.h (the boustrophedon planner's cell order) then shortens that order. The
// joins are straight lines, which the turns round the boundary may not be, so
// plan_coverage_path assembles the path both ways and keeps the shorter.
// `driving_length` (straight joins) is the cheaper estimate the sub-strips are
// judged by.

#include <CGAL_QD/internal/lanes.h>
#include <CGAL_QD/internal/open_tour.h>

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

/// The runs of `lanes` (open), one per entry, each oriented as it is driven: a short
/// open tour from the first lane's start over the runs, each driven either way
/// (open_tour.h: nearest first, then 2-opt and Or-opt on the straight joins). A
/// nearest-neighbour order alone strands runs and fetches them late, by joins across
/// the cell (nl_field_188: three joins of 20-62 m, 5 % of the path); the 2-opt undoes
/// each such pair of crossing joins.
inline std::vector<std::vector<Lane>> nearest_run_order(const std::vector<std::vector<Lane>>& lanes) {
  std::vector<const Lane*> runs;
  for (const auto& l : lanes)
    for (const Lane& r : l)
      if (r.points.size() >= 2) runs.push_back(&r);
  std::vector<std::vector<Lane>> out;
  if (runs.empty()) return out;
  auto at = [](const Vec3& p) { return Vec3d{p.x(), p.y(), p.z()}; };
  std::vector<Tour_stop> stops(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {  // variant 0 forwards, 1 backwards
    const Vec3d a = at(runs[i]->points.front()), b = at(runs[i]->points.back());
    stops[i].entry = {a, b, a, b};
    stops[i].exit = {b, a, b, a};
    stops[i].valid = {true, true, false, false};
  }
  const Open_tour t = Open_tour_solver(stops, at(runs.front()->points.front())).solve();
  for (std::size_t k = 0; k < t.order.size(); ++k) {
    Lane run = *runs[t.order[k]];
    if (t.variant[k] == 1) {
      std::reverse(run.points.begin(), run.points.end());
      std::reverse(run.faces.begin(), run.faces.end());
    }
    out.push_back({std::move(run)});
  }
  return out;
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_RUN_ORDER_H
