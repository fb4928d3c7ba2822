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
// open_tour.h (the boustrophedon planner's cell order) then shortens that order
// (`nearest_run_order`, planned with the lanes, one cell per thread). Its joins are
// straight lines, which the turns round the boundary and the obstacles may not be, so
// the plan orders the runs again with the moves as the path drives them
// (`driven_run_order`, after the lanes, cell by cell: the probe's routes share a
// router), assembles the path with and without the order and keeps the shorter.
// `driving_length` (straight joins) is the cheaper estimate the sub-strips are
// judged by.

#include <CGAL_QD/internal/lanes.h>
#include <CGAL_QD/internal/open_tour.h>

#include <algorithm>
#include <cstddef>
#include <functional>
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

/// How long the move from one run's end (a point and the face that holds it) to
/// another's is as the path drives it: along the clearance curve, straight, or round
/// what is in the way.
using Move_length = std::function<double(const Vec3& from, int from_face, const Vec3& to, int to_face)>;

/// The runs of `lanes` (open), one per entry, in the order of a short open tour (each
/// run driven either way): by straight joins from the first run's start, starting
/// from the greedy tour; or (`driven`) by the driven moves, with free ends, starting
/// from the runs' order as given.
inline std::vector<std::vector<Lane>> ordered_runs(const std::vector<std::vector<Lane>>& lanes,
                                                   const Move_length* driven) {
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
  // Driven, the tour's ends are free: a cell is entered from wherever the path is, and
  // the assembler drives the tour from its end nearer there (Path_assembler::drive).
  Open_tour_solver solver(stops, driven ? std::optional<Vec3d>() : std::optional<Vec3d>(at(runs.front()->points.front())));
  Open_tour t;
  if (!driven) {
    t = solver.solve();
  } else {
    for (std::size_t i = 0; i < runs.size(); ++i) { t.order.push_back(i); t.variant.push_back(0); }
    // a run's end: its point and the face that holds it (variant 0 enters at the front)
    auto end = [&](std::size_t stop, int variant, bool entering) {
      const Lane& r = *runs[stop];
      const bool front = (variant == 0) == entering;
      return std::make_pair(front ? r.points.front() : r.points.back(), front ? r.faces.front() : r.faces.back());
    };
    t = solver.solve_with_moves(t, [&](std::size_t from, int from_variant, std::size_t to, int to_variant) {
      const auto a = end(from, from_variant, false), b = end(to, to_variant, true);  // (no start: never from it)
      return (*driven)(a.first, a.second, b.first, b.second);
    });
  }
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

/// The runs of `lanes` (open), one per entry, each oriented as it is driven: a short
/// open tour from the first lane's start over the runs, each driven either way
/// (open_tour.h: nearest first, then 2-opt and Or-opt on the straight joins). A
/// nearest-neighbour order alone strands runs and fetches them late, by joins across
/// the cell (nl_field_188: three joins of 20-62 m, 5 % of the path); the 2-opt undoes
/// each such pair of crossing joins.
inline std::vector<std::vector<Lane>> nearest_run_order(const std::vector<std::vector<Lane>>& lanes) {
  return ordered_runs(lanes, nullptr);
}

/// The runs of `runs` (one per entry, each oriented, in a driving order such as
/// `nearest_run_order`'s), reordered by the moves as `driven` says they are driven
/// (Open_tour_solver::solve_with_moves): the straight joins do not see that a join
/// across a notch or a pond is driven round it (nl_field_188 at 0.01 degrees: a join
/// of 48 m driven as 155 m). The tour's ends are free: the path drives it from the
/// end nearer to where it is (Path_assembler::drive).
inline std::vector<std::vector<Lane>> driven_run_order(const std::vector<std::vector<Lane>>& runs,
                                                       const Move_length& driven) {
  return ordered_runs(runs, &driven);
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_RUN_ORDER_H
