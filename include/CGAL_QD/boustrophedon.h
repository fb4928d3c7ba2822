// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_BOUSTROPHEDON_H
#define CGAL_QD_BOUSTROPHEDON_H

/// \file boustrophedon.h
/// The baseline the QD planner is compared with: Choset's boustrophedon cellular
/// decomposition (BCD) of a planar polygon with holes, straight parallel lanes in
/// every cell, cells visited along a short tour, transfers that keep the tool clearance.
///
/// Decomposition. A line perpendicular to the sweep direction (after rotating by
/// `sweep_angle_deg`, the line is vertical and sweeps in +x) passes over the domain.
/// Cells change only where the number of intervals of the line inside the domain
/// changes: at *split* vertices (a hole begins, or a reflex vertex of the outer
/// ring points against the sweep) one cell closes and two open; at *merge* vertices
/// two close and one opens; the domain's first and last vertices open and close a
/// cell. The classical trapezoidal decomposition also cuts at every other vertex;
/// its cell count is reported for comparison (paper, Fig. 2). Ties in x (vertical
/// edges) are broken lexicographically by y, i.e. by a symbolic rotation of the
/// sweep line, and zero-width cells that this creates are not counted.
///
/// Lanes. Lanes are parallel to the sweep line, on one lattice x = x_min + c + 2δk
/// for the whole domain (so that lanes of neighbouring cells continue each other's
/// spacing). Each lane is the part of the line inside the cell at distance ≥ c_l
/// from the whole boundary, computed exactly as the complement of the stadiums of
/// radius c_l around the boundary edges, so the path never comes closer than the
/// clearance c to the boundary. With the headland pass (default) c_l = c + δ: the
/// headland sweeps everything within c + δ of the boundary, and lanes ending on
/// that line leave no cusp outside it. Without it c_l = c, and a lane is added at
/// each end of a cell that the clearance (not the sweep line) limits, so that the
/// tool reaches the boundary there.
///
/// With the headland, a lane that ends on an edge slanted against it runs deeper
/// into the headland's swath (up to δ·n_x, n_x the edge normal's part along the
/// sweep), and where the clearance ends a cell across the sweep, a lane sits
/// δ(1 − margin) from that end: so no point between lane ends is missed.
///
/// Cell order. The cells of each part of the free space, and the headland loops
/// round its holes, are stops of a short open tour from where the robot is: each
/// cell can be entered at any of its four corners (the exit follows from the lane
/// count's parity), each loop at one of four extreme vertices; greedy nearest
/// entry, then 2-opt and Or-opt with the corners re-chosen by a dynamic programme
/// (internal/open_tour.h). `Boustrophedon_cell_order::depth_first`
/// gives the order of old. The result reports the moves into the cells as routed,
/// as straight lines, and a lower bound on the latter.
///
/// Headland. With `perimeter_pass` the path follows the inward offset of every
/// ring at distance c (CGAL's straight-skeleton offset: mitred, so it lies inside
/// the eroded domain), which sweeps the cusps that straight lanes leave along
/// slanted boundaries: the outer ring's first, the holes' as stops of the tour.
///
/// Transfers. Between lanes and between cells the robot drives straight when the
/// straight segment keeps the clearance, and otherwise along the shortest path in
/// the visibility graph of the eroded domain, whose nodes sit at distance c
/// (mitred, and on the clearance arc) around the reflex corners of the domain —
/// where shortest paths bend (internal/boustrophedon_routing.h).
///
/// Parts of the free space. Shrunk by the clearance, the domain may fall apart
/// (a neck narrower than 2c). Every part is planned — its headland loops, then its
/// lane pieces cell by cell — and the parts are joined, nearest first, by *narrow
/// passages*: routes that keep the clearance wherever they can and drop below it
/// (to a half, a quarter, …, a thousandth of it) only in the neck. They are tagged
/// `Path_tag::passage`, listed with their lengths in `Boustrophedon_result::passages`
/// and named in a warning: nothing reachable is dropped silently.
///
/// Sweep direction. Unless `Boustrophedon_options::sweep_angle_deg` fixes it, the
/// planner tries the directions that make lanes parallel to the long edges of the
/// outer ring and a uniform set every `sweep_angle_step_deg` (at most
/// `max_sweep_candidates` in all; internal/boustrophedon_sweep_angle.h), estimates
/// each from its lanes, plans the best few estimates and 0° in full, and keeps the
/// plan that leaves the fewest pieces out and then has the shortest path (or the
/// fewest turns, `Boustrophedon_objective::turns`). 0° is always planned, so the
/// choice is never worse than the old fixed direction.
///
/// The rooms: the options and result (boustrophedon_result.h); in internal/, the
/// decomposition, its lanes, the free space, the pockets and the path at one
/// direction (boustrophedon_planner.h), the cell order, the routing and the
/// candidate directions (open_tour.h, boustrophedon_routing.h,
/// boustrophedon_sweep_angle.h).

#include <CGAL_QD/boustrophedon_result.h>
#include <CGAL_QD/default_types.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/internal/boustrophedon_planner.h>
#include <CGAL_QD/internal/boustrophedon_routing.h>
#include <CGAL_QD/internal/boustrophedon_sweep_angle.h>
#include <CGAL_QD/path.h>

#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL_QD {

namespace internal {

/// A ring without repeated or collinear vertices, oriented as asked.
inline std::vector<Point_2> bcd_clean_ring(const std::vector<Point_2>& in, bool want_ccw, const char* what) {
  std::vector<Point_2> r;
  for (const Point_2& p : in) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
      throw invalid_input(std::string("boustrophedon: the ") + what + " has a non-finite coordinate");
    if (r.empty() || r.back() != p) r.push_back(p);
  }
  while (r.size() > 1 && r.front() == r.back()) r.pop_back();
  // drop collinear vertices: they are neither events nor corners
  bool changed = true;
  while (changed && r.size() > 3) {
    changed = false;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const std::size_t n = r.size();
      if (CGAL::collinear(r[(i + n - 1) % n], r[i], r[(i + 1) % n])) {
        r.erase(r.begin() + std::ptrdiff_t(i));
        changed = true;
        break;
      }
    }
  }
  if (r.size() < 3)
    throw invalid_input(std::string("boustrophedon: the ") + what + " has fewer than 3 distinct vertices");
  const double area = CGAL::polygon_area_2(r.begin(), r.end(), Kernel());
  if (!(std::abs(area) > 0)) throw invalid_input(std::string("boustrophedon: the ") + what + " has zero area");
  if ((area > 0) != want_ccw) std::reverse(r.begin(), r.end());
  return r;
}

inline Point_2 bcd_rotate(const Point_2& p, double c, double s) {
  return Point_2(c * p.x() - s * p.y(), s * p.x() + c * p.y());
}


/// The cleaned rings in the frame where the sweep moves along +x (cos, sin of the
/// rotation in `c`, `s`).
inline std::vector<std::vector<Point_2>> bcd_rings_at_angle(const std::vector<Point_2>& outer,
                                                            const std::vector<std::vector<Point_2>>& holes,
                                                            double angle_deg, double& c, double& s) {
  const double a = -angle_deg * 3.14159265358979323846 / 180.0;
  c = std::cos(a);
  s = std::sin(a);
  std::vector<std::vector<Point_2>> rings;
  auto rotated = [&](const std::vector<Point_2>& r) {
    std::vector<Point_2> o;
    for (const Point_2& p : r) o.push_back(angle_deg == 0 ? p : bcd_rotate(p, c, s));
    return o;
  };
  rings.push_back(bcd_clean_ring(rotated(outer), true, "outer ring"));
  for (const auto& h : holes) rings.push_back(bcd_clean_ring(rotated(h), false, "hole"));
  return rings;
}

/// The plan at one sweep direction: rotate the rings into the sweep frame, plan,
/// rotate the path back.
inline Boustrophedon_result boustrophedon_at_angle(const std::vector<Point_2>& outer,
                                                   const std::vector<std::vector<Point_2>>& holes, double radius,
                                                   const Boustrophedon_options& opt, double angle_deg,
                                                   Bcd_passage_router* shared = nullptr) {
  double c = 1, s = 0;
  auto rings = bcd_rings_at_angle(outer, holes, angle_deg, c, s);  // sets c, s: before they are passed on
  Boustrophedon_planner planner(std::move(rings), radius, opt, shared, c, s);
  Boustrophedon_result R = planner.run();
  R.sweep_angle_deg = angle_deg;
  if (angle_deg != 0) {
    for (Point_3& p : R.path.points) {
      const Point_2 q = bcd_rotate(Point_2(p.x(), p.y()), c, -s);
      p = Point_3(q.x(), q.y(), 0);
    }
    for (Boustrophedon_passage& ps : R.passages) {
      ps.from = bcd_rotate(ps.from, c, -s);
      ps.to = bcd_rotate(ps.to, c, -s);
    }
  }
  return R;
}

/// The routes every candidate direction shares: the domain in the input frame and
/// its router at the clearance (see `Bcd_frame_router`).
struct Bcd_shared_routing {
  Bcd_geometry g;
  Bcd_passage_router router;
  Bcd_shared_routing(const std::vector<Point_2>& outer, const std::vector<std::vector<Point_2>>& holes, double radius,
                     const Boustrophedon_options& opt, double c = 1, double s = 0)
    : g(bcd_rings_at_angle(outer, holes, 0, c, s), reach(radius, opt)), router(g, clearance(radius, opt)) {}
  static double clearance(double radius, const Boustrophedon_options& opt) {
    return opt.clearance < 0 ? radius : opt.clearance;
  }
  /// As the planner's own geometry (its grid cells are as large).
  static double reach(double radius, const Boustrophedon_options& opt) {
    return std::max(clearance(radius, opt) + (opt.perimeter_pass ? radius : 0.0), radius);
  }
};

/// The estimate of `Boustrophedon_planner::estimate()` at one direction.
inline Boustrophedon_sweep_candidate bcd_estimate(const std::vector<Point_2>& outer,
                                                  const std::vector<std::vector<Point_2>>& holes, double radius,
                                                  const Boustrophedon_options& opt, double angle_deg) {
  double c = 1, s = 0;
  Boustrophedon_sweep_candidate k;
  k.angle_deg = angle_deg;
  std::tie(k.estimated_length, k.estimated_turns) =
      Boustrophedon_planner(bcd_rings_at_angle(outer, holes, angle_deg, c, s), radius, opt).estimate();
  return k;
}

/// Length and turns of a plan, as the measures count them (45°, no window).
inline Boustrophedon_sweep_candidate bcd_score(const Boustrophedon_result& R, double angle_deg,
                                               Boustrophedon_sweep_candidate c = {}) {
  c.angle_deg = angle_deg;
  c.planned = true;
  c.unreachable = R.unreachable_lanes;
  std::vector<Vec3d> pts;
  double ext = 0;
  for (const Point_3& p : R.path.points) {
    pts.push_back(Vec3d{p.x(), p.y(), 0});
    ext = std::max({ext, std::abs(p.x()), std::abs(p.y())});
  }
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) c.length += norm3(sub3(pts[i + 1], pts[i]));
  c.turns = count_turns(pts, 45, 0, 1e-12 * std::max(1.0, ext));
  return c;
}

} // namespace internal

/// \brief Boustrophedon cellular decomposition and coverage path of the polygon
/// with holes (`outer` counter-clockwise, `holes` clockwise; other orientations are
/// corrected) for a tool of radius `radius`.
///
/// With `opt.sweep_angle_deg` empty, every candidate direction is planned (see the
/// file comment) and the best kept; its `sweep_candidates` lists them all.
///
/// \throws Error `invalid_argument` for a non-positive radius or spacing,
/// `invalid_input` for degenerate rings or rings that touch or cross.
inline Boustrophedon_result boustrophedon_coverage(const std::vector<Point_2>& outer,
                                                   const std::vector<std::vector<Point_2>>& holes, double radius,
                                                   const Boustrophedon_options& opt = {}) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw invalid_argument("boustrophedon: the tool radius must be a positive finite number");
  if (opt.lane_spacing < 0 || !std::isfinite(opt.lane_spacing))
    throw invalid_argument("boustrophedon: the lane spacing must be positive (or 0 for 2 x radius)");
  if (!std::isfinite(opt.clearance) || (opt.sweep_angle_deg && !std::isfinite(*opt.sweep_angle_deg)))
    throw invalid_argument("boustrophedon: clearance and sweep angle must be finite");
  if (!opt.sweep_angle_deg) {  // (planned_sweep_candidates 0 plans one)
    if (!(opt.sweep_angle_step_deg > 0) || !(opt.sweep_angle_step_deg <= 180))
      throw invalid_argument("boustrophedon: the sweep angle step must be in (0, 180] degrees");
    if (opt.max_sweep_candidates == 0)
      throw invalid_argument("boustrophedon: at least one sweep direction must be tried");
  }
  if (opt.sweep_angle_deg) {
    Boustrophedon_result R = internal::boustrophedon_at_angle(outer, holes, radius, opt, *opt.sweep_angle_deg);
    R.sweep_candidates.push_back(internal::bcd_score(R, *opt.sweep_angle_deg));
    return R;
  }
  const bool turns = opt.objective == Boustrophedon_objective::turns;
  const std::vector<double> angles =
      internal::bcd_sweep_candidates(outer, opt.sweep_angle_step_deg, opt.max_sweep_candidates);
  // estimate every direction (cheap), plan the best few and 0° in full (a plan can
  // cost seconds: routing, narrow passages)
  std::vector<Boustrophedon_sweep_candidate> tried;
  for (double angle : angles) tried.push_back(internal::bcd_estimate(outer, holes, radius, opt, angle));
  std::vector<std::size_t> rank(tried.size());
  for (std::size_t i = 0; i < rank.size(); ++i) rank[i] = i;
  std::stable_sort(rank.begin(), rank.end(), [&](std::size_t x, std::size_t y) {
    const auto &a = tried[x], &b = tried[y];
    if (turns && a.estimated_turns != b.estimated_turns) return a.estimated_turns < b.estimated_turns;
    return a.estimated_length < b.estimated_length;
  });
  std::vector<std::size_t> full(rank.begin(), rank.begin() + std::ptrdiff_t(std::min(
                                                  rank.size(), std::max<std::size_t>(1, opt.planned_sweep_candidates))));
  for (std::size_t i = 0; i < tried.size(); ++i)
    if (tried[i].angle_deg == 0 && std::find(full.begin(), full.end(), i) == full.end()) full.push_back(i);
  auto better = [&](const Boustrophedon_sweep_candidate& x, const Boustrophedon_sweep_candidate& y) {
    if (x.unreachable != y.unreachable) return x.unreachable < y.unreachable;
    if (turns && x.turns != y.turns) return x.turns < y.turns;
    return x.length < y.length;
  };
  std::optional<Boustrophedon_result> best;
  std::size_t best_k = 0;
  internal::Bcd_shared_routing shared(outer, holes, radius, opt);
  for (std::size_t i : full) {  // at most planned_sweep_candidates + 1
    Boustrophedon_result R =
        internal::boustrophedon_at_angle(outer, holes, radius, opt, tried[i].angle_deg, &shared.router);
    tried[i] = internal::bcd_score(R, tried[i].angle_deg, tried[i]);
    if (!best || better(tried[i], tried[best_k])) {
      best = std::move(R);
      best_k = i;
    }
  }
  best->sweep_candidates = std::move(tried);
  return std::move(*best);
}

} // namespace CGAL_QD

#endif // CGAL_QD_BOUSTROPHEDON_H
