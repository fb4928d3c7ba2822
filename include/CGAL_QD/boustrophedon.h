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
/// (internal/boustrophedon_cell_order.h). `Boustrophedon_cell_order::depth_first`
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

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/internal/boustrophedon_cell_order.h>
#include <CGAL_QD/internal/boustrophedon_routing.h>
#include <CGAL_QD/internal/boustrophedon_sweep_angle.h>
#include <CGAL_QD/internal/segment_proximity.h>
#include <CGAL_QD/path.h>

#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/create_offset_polygons_from_polygon_with_holes_2.h>
#include <CGAL/enum.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <tuple>
#include <string>
#include <utility>
#include <functional>
#include <numeric>
#include <vector>

namespace CGAL_QD {

/// \brief What the automatic sweep direction minimises.
enum class Boustrophedon_objective {
  length,  ///< the path length
  turns    ///< the heading changes above 45° (as `Coverage_measures::turns` counts them)
};

/// \brief The order in which the cells of a part of the free space are swept.
enum class Boustrophedon_cell_order {
  tour,        ///< a short tour over the cells' entry and exit corners (greedy, 2-opt, Or-opt)
  depth_first  ///< depth first over the adjacency graph, each cell entered at its corner nearest the robot
};

/// \brief Options of `boustrophedon_coverage()`.
struct Boustrophedon_options {
  /// Distance the path keeps from the boundary; negative means the tool radius δ
  /// (the tool then touches the boundary but never crosses it).
  double clearance = -1;
  /// Direction in which the sweep line moves, degrees from the x axis; the lanes
  /// are perpendicular to it. Empty (the default): chosen among candidates, see
  /// `objective`, `sweep_angle_step_deg`, `max_sweep_candidates`. Set it to 0 for
  /// the fixed direction of old.
  std::optional<double> sweep_angle_deg;
  /// What the chosen sweep direction minimises.
  Boustrophedon_objective objective = Boustrophedon_objective::length;
  /// Spacing of the uniform candidate directions (degrees, in (0, 180]).
  double sweep_angle_step_deg = 15;
  /// Most candidate directions tried. Each is first estimated from its lanes alone
  /// (decomposition, no routing); the `planned_sweep_candidates` best estimates and
  /// 0° are then planned in full (without measures) and the best plan kept.
  std::size_t max_sweep_candidates = 24;
  /// How many of the best-estimated directions are planned in full (at least 1).
  std::size_t planned_sweep_candidates = 3;
  /// Distance between neighbouring lanes; 0 means 2δ (no gap, no overlap).
  double lane_spacing = 0;
  /// First drive once around every boundary ring at the clearance (a headland
  /// pass). Straight lanes that end on a slanted boundary leave a cusp between
  /// every other pair of lane ends (the ends are joined alternately at the two
  /// sides); this pass sweeps them, as field robots and mowers do.
  bool perimeter_pass = true;
  /// How the cells are ordered (internal/boustrophedon_cell_order.h).
  Boustrophedon_cell_order cell_order = Boustrophedon_cell_order::tour;
};

/// \brief One cell of the boustrophedon decomposition (in the sweep frame: x along
/// the sweep direction).
struct Boustrophedon_cell {
  double x_min = 0, x_max = 0;         ///< extent along the sweep direction
  std::vector<std::size_t> neighbors;  ///< cells sharing a split or merge event
  std::size_t lanes = 0;               ///< lane pieces planned in the cell
};

/// \brief A part of the free space at the clearance (see the file comment) and what
/// the path does in it.
struct Boustrophedon_component {
  double area = 0;                 ///< area of the part (the mitred offset polygon with holes)
  std::size_t order = 0;           ///< its rank in `Boustrophedon_result::component_order`
  std::size_t cells = 0;           ///< cell visits with lanes in it
  std::size_t lane_pieces = 0;     ///< lane pieces on the path in it
  std::size_t perimeter_loops = 0; ///< headland loops driven in it
  double path_length = 0;          ///< path length from entering it to leaving it, passages into it included
  double passage_length = 0;       ///< length of the narrow passages that lead into (or within) it
};

/// \brief A move through a neck narrower than twice the clearance.
struct Boustrophedon_passage {
  std::size_t component = 0;         ///< the part it leads into
  Point_2 from, to;                  ///< its ends (input coordinates)
  double length = 0;                 ///< its length
  double length_below_clearance = 0; ///< the length of its part closer than the clearance to the boundary
  double clearance_kept = 0;         ///< the clearance it keeps there (at least)
};

/// \brief One sweep direction tried (`Boustrophedon_options::sweep_angle_deg` empty).
struct Boustrophedon_sweep_candidate {
  double angle_deg = 0;
  double estimated_length = 0;  ///< lane length plus a spacing per lane end (no transfers, no headland)
  std::size_t estimated_turns = 0;  ///< two per lane piece
  bool planned = false;         ///< planned in full: the three below are set
  double length = 0;            ///< path length
  std::size_t turns = 0;        ///< heading changes above 45°
  std::size_t unreachable = 0;  ///< pieces left out (`Boustrophedon_result::unreachable_lanes`)
};

/// \brief The decomposition and the path.
struct Boustrophedon_result {
  std::size_t bcd_cell_count = 0;        ///< cells of positive width
  std::size_t trapezoid_count = 0;       ///< cells of the trapezoidal decomposition (positive width)
  std::vector<Boustrophedon_cell> cells; ///< all cells, including zero-width ones
  /// Cells with lanes in the order they are swept (depth first within each part of
  /// the free space; a cell that several parts cross appears once per part).
  std::vector<std::size_t> visit_order;
  Coverage_path path;                    ///< z = 0, in the input coordinates
  std::size_t lane_count = 0;            ///< lane pieces (and headland loops) on the path
  /// Pockets that neither the lanes nor the headland swept (slivers where a bump
  /// of the boundary clips a lane), driven at the end of the path.
  std::size_t pocket_count = 0;
  /// Lane pieces and loops that no move reaches, not even a narrow passage (only
  /// where the domain itself is disconnected by rounding); they are not on the path.
  std::size_t unreachable_lanes = 0;
  double clearance = 0;
  double sweep_angle_deg = 0;                               ///< the sweep direction used
  std::vector<Boustrophedon_sweep_candidate> sweep_candidates; ///< the directions tried, in order
  std::vector<Boustrophedon_component> components;          ///< the parts of the free space
  std::vector<std::size_t> component_order;                 ///< the parts in the order the path covers them
  std::vector<Boustrophedon_passage> passages;              ///< the narrow passages on the path
  std::vector<std::string> warnings;                        ///< for the user: passages, pieces left out
  /// The moves into the cells (from the previous cell, the headland or the start
  /// of a part), as routed: what the cell order decides.
  double cell_transfer_length = 0;
  /// The same moves as straight lines (the length the cell order minimises), and a
  /// lower bound on it for any order (each cell entered from the nearest other exit).
  double cell_tour_length = 0, cell_tour_lower_bound = 0;
};

namespace internal {

struct Bcd_edge_ref {
  std::size_t ring = 0, index = 0;  ///< edge from ring[index] to ring[index+1]
  bool operator==(const Bcd_edge_ref& o) const { return ring == o.ring && index == o.index; }
};

class Boustrophedon_planner {
public:
  using P2 = Kernel::Point_2;

  /// `shared`: a router in the input frame, from which the rings are rotated by
  /// (cos_a, sin_a); none: the planner builds its own in the sweep frame.
  Boustrophedon_planner(std::vector<std::vector<P2>> rings, double radius, const Boustrophedon_options& opt,
                        Bcd_passage_router* shared = nullptr, double cos_a = 1, double sin_a = 0)
    : delta_(radius), perimeter_(opt.perimeter_pass), order_(opt.cell_order), shared_(shared),
      cos_a_(cos_a), sin_a_(sin_a) {
    clearance_ = opt.clearance < 0 ? radius : opt.clearance;
    // the headland pass sweeps everything within c + δ of the boundary, so the
    // lanes need to come only that close (less overlap, same coverage)
    lane_clearance_ = perimeter_ ? clearance_ + radius : clearance_;
    spacing_ = opt.lane_spacing > 0 ? opt.lane_spacing : 2 * radius;
    g_ = Bcd_geometry(std::move(rings), std::max(lane_clearance_, radius));
    // A lane that ends on an edge slanted against it (normal n, n_x its part along
    // the sweep) leaves, between its end and the next lane's, a sliver that the
    // headland (which sweeps up to c + δ from the edge) misses unless the lane runs
    // δ·n_x deeper: so each edge holds the lanes off by c + δ(1 − n_x − margin).
    for (const Seg3d& e : g_.edges()) {
      const double dx = e.b[0] - e.a[0], dy = e.b[1] - e.a[1], l = std::hypot(dx, dy);
      const double nx = l > 0 ? std::abs(dy) / l : 1;
      edge_clearance_.push_back(perimeter_ ? clearance_ + radius * std::max(0.0, 1 - nx - end_margin_) : clearance_);
    }
  }

  /// A cheap stand-in for the path at this sweep direction: the decomposition and
  /// the lanes, no routing. Lane length plus one spacing per lane end (the turns),
  /// and two turns per lane piece; the headland is the same at every direction.
  std::pair<double, std::size_t> estimate() {
    Boustrophedon_result R;
    decompose(R);
    double length = 0;
    std::size_t pieces = 0;
    for (std::size_t k = 0; k < cells_.size(); ++k)
      for (double X : lane_positions(k))
        for (const auto& [a, b] : lane_pieces(k, X)) {
          length += b - a + spacing_;
          ++pieces;
        }
    return {length, 2 * pieces};
  }

  Boustrophedon_result run() {
    Boustrophedon_result R;
    R.clearance = clearance_;
    decompose(R);
    plan(R);
    return R;
  }

private:
  struct Slice { double x; Bcd_edge_ref bot, top; };
  struct Cell {
    double x_open = 0, x_close = 0;
    std::vector<Slice> slices;  // (x from which, bottom edge, top edge)
    std::vector<std::size_t> nbrs;
    double trap_open = 0;
  };

  // ------------------------------------------------------------ geometry helpers
  const P2& pt(std::size_t r, std::size_t i) const { return rings_[r][i % rings_[r].size()]; }
  static bool lex_less(const P2& a, const P2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); }
  P2 edge_left(const Bcd_edge_ref& e) const {
    const P2 &a = pt(e.ring, e.index), &b = pt(e.ring, e.index + 1);
    return lex_less(a, b) ? a : b;
  }
  P2 edge_right(const Bcd_edge_ref& e) const {
    const P2 &a = pt(e.ring, e.index), &b = pt(e.ring, e.index + 1);
    return lex_less(a, b) ? b : a;
  }
  /// v strictly above the (lexicographically left-to-right) edge e.
  bool above(const P2& v, const Bcd_edge_ref& e) const {
    return CGAL::orientation(edge_left(e), edge_right(e), v) == CGAL::LEFT_TURN;
  }
  double y_at(const Bcd_edge_ref& e, double x) const {
    const P2 a = edge_left(e), b = edge_right(e);
    if (b.x() == a.x()) return 0.5 * (a.y() + b.y());
    const double t = std::clamp((x - a.x()) / (b.x() - a.x()), 0.0, 1.0);
    return a.y() + t * (b.y() - a.y());
  }

  bool point_clear(const Vec3d& p) const { return g_.point_clear(p, clearance_); }
  double tol() const { return Bcd_geometry::tol(clearance_); }

  // ---------------------------------------------------------------- the sweep
  void decompose(Boustrophedon_result& R) {
    struct Event { std::size_t ring, index; };
    std::vector<Event> ev;
    for (std::size_t r = 0; r < rings_.size(); ++r)
      for (std::size_t i = 0; i < rings_[r].size(); ++i) ev.push_back({r, i});
    std::sort(ev.begin(), ev.end(), [&](const Event& a, const Event& b) {
      return lex_less(pt(a.ring, a.index), pt(b.ring, b.index));
    });
    std::vector<std::size_t> active;  // indices into cells_
    auto bad = [&](const P2& v) {
      return invalid_input("boustrophedon decomposition: the polygon is not simple near (" + std::to_string(v.x()) +
                           ", " + std::to_string(v.y()) + "); rings must not touch or cross");
    };
    auto open = [&](double x, Bcd_edge_ref bot, Bcd_edge_ref top) {
      Cell c;
      c.x_open = x;
      c.trap_open = x;
      c.slices.push_back({x, bot, top});
      cells_.push_back(c);
      active.push_back(cells_.size() - 1);
      return cells_.size() - 1;
    };
    auto close = [&](std::size_t k, double x) {
      cells_[k].x_close = x;
      if (x > cells_[k].trap_open) ++R.trapezoid_count;
      active.erase(std::find(active.begin(), active.end(), k));
    };
    auto link = [&](std::size_t a, std::size_t b) {
      cells_[a].nbrs.push_back(b);
      cells_[b].nbrs.push_back(a);
    };
    for (const Event& e : ev) {
      const std::size_t r = e.ring, n = rings_[r].size(), i = e.index;
      const P2& v = pt(r, i);
      const P2& p = pt(r, i + n - 1);
      const P2& q = pt(r, i + 1);
      const Bcd_edge_ref ep{r, (i + n - 1) % n}, en{r, i};  // p→v, v→q
      const bool p_after = lex_less(v, p), q_after = lex_less(v, q);
      const bool convex = CGAL::orientation(p, v, q) == CGAL::LEFT_TURN;
      if (p_after && q_after) {
        // the edge to the lower neighbour is the lower edge
        const bool q_low = CGAL::orientation(v, q, p) == CGAL::LEFT_TURN;
        const Bcd_edge_ref lo = q_low ? en : ep, hi = q_low ? ep : en;
        if (convex) {
          open(v.x(), lo, hi);  // start
        } else {               // split
          std::size_t c = std::size_t(-1);
          for (std::size_t k : active) {
            const Slice& s = cells_[k].slices.back();
            if (above(v, s.bot) && !above(v, s.top)) { c = k; break; }
          }
          if (c == std::size_t(-1)) throw bad(v);
          const Slice s = cells_[c].slices.back();
          close(c, v.x());
          const std::size_t a = open(v.x(), s.bot, lo);
          const std::size_t b = open(v.x(), hi, s.top);
          link(c, a);
          link(c, b);
        }
      } else if (!p_after && !q_after) {
        if (convex) {  // end
          std::size_t c = std::size_t(-1);
          for (std::size_t k : active) {
            const Slice& s = cells_[k].slices.back();
            if ((s.bot == ep || s.bot == en) && (s.top == ep || s.top == en)) { c = k; break; }
          }
          if (c == std::size_t(-1)) throw bad(v);
          close(c, v.x());
        } else {  // merge
          std::size_t lo = std::size_t(-1), hi = std::size_t(-1);
          for (std::size_t k : active) {
            const Slice& s = cells_[k].slices.back();
            if (s.top == ep || s.top == en) lo = k;
            if (s.bot == ep || s.bot == en) hi = k;
          }
          if (lo == std::size_t(-1) || hi == std::size_t(-1) || lo == hi) throw bad(v);
          const Bcd_edge_ref bot = cells_[lo].slices.back().bot, top = cells_[hi].slices.back().top;
          close(lo, v.x());
          close(hi, v.x());
          const std::size_t c = open(v.x(), bot, top);
          link(lo, c);
          link(hi, c);
        }
      } else {  // regular: one edge ends here, the other begins
        const Bcd_edge_ref ending = p_after ? en : ep, starting = p_after ? ep : en;
        bool found = false;
        for (std::size_t k : active) {
          Slice s = cells_[k].slices.back();
          if (s.bot == ending) s.bot = starting;
          else if (s.top == ending) s.top = starting;
          else continue;
          s.x = v.x();
          cells_[k].slices.push_back(s);
          if (v.x() > cells_[k].trap_open) ++R.trapezoid_count;
          cells_[k].trap_open = v.x();
          found = true;
          break;
        }
        if (!found) throw bad(v);
      }
    }
    if (!active.empty()) throw invalid_input("boustrophedon decomposition: the sweep did not close every cell");
    for (const Cell& c : cells_) {
      if (c.x_close > c.x_open) ++R.bcd_cell_count;
      Boustrophedon_cell bc;
      bc.x_min = c.x_open;
      bc.x_max = c.x_close;
      bc.neighbors = c.nbrs;
      R.cells.push_back(bc);
    }
  }

  // ---------------------------------------------------------------- the lanes
  /// The pieces [y0, y1] of the line x = X inside cell `k` at distance ≥ the lane
  /// clearance from the boundary: each edge's own (`edge_clearance_`), or with
  /// `uniform` the largest, c_l (where the lanes are placed across the sweep).
  std::vector<std::pair<double, double>> lane_pieces(std::size_t k, double X, bool uniform = false) const {
    const Cell& c = cells_[k];
    std::size_t j = 0;
    for (std::size_t i = 0; i < c.slices.size(); ++i)
      if (c.slices[i].x <= X) j = i;
    const double y0 = y_at(c.slices[j].bot, X), y1 = y_at(c.slices[j].top, X);
    std::vector<std::pair<double, double>> out;
    if (!(y1 > y0)) return out;
    const Seg3d line{Vec3d{X, y0, 0}, Vec3d{X, y1, 0}};
    std::vector<std::pair<double, double>> blocked;
    g_.grid().candidates(line, 0.0, cand_);
    for (std::uint32_t id : cand_) {
      double lo, hi;
      const double r = (uniform ? lane_clearance_ : edge_clearance_[id]) - 0.5 * tol();
      if (bcd_stadium_on_vertical(X, g_.edges()[id], r, lo, hi) && hi > y0 && lo < y1)
        blocked.emplace_back(std::max(lo, y0), std::min(hi, y1));
    }
    std::sort(blocked.begin(), blocked.end());
    double y = y0;
    for (const auto& [a, b] : blocked) {
      if (a > y) out.emplace_back(y, a);
      y = std::max(y, b);
    }
    if (y < y1) out.emplace_back(y, y1);
    return out;
  }

  /// The lanes at the ends [a, b] of a feasible interval where the clearance (not
  /// the sweep line: there the next cell's lattice lanes go on) ends it. Without the
  /// headland, a lane at the very end lets the tool reach the boundary. With it, the
  /// headland sweeps up to the end, and a lane within δ(1 − margin) of it closes the
  /// strip the lattice leaves there (the donut's east side, 98.9 % before).
  void add_end_lanes(bool clear_left, bool clear_right, double a, double b, std::vector<double>& here) const {
    if (!perimeter_) {
      if (clear_left) here.push_back(a);
      if (clear_right) here.push_back(b);
      if (here.empty()) here.push_back(0.5 * (a + b));
      return;
    }
    const double side = delta_ * (1 - end_margin_);
    if (here.empty()) {
      if (!(clear_left && clear_right) || b - a <= 2 * side) {
        here.push_back(0.5 * (a + b));
        return;
      }
      here.push_back(a + side);
      here.push_back(b - side);
      return;
    }
    const double lo = *std::min_element(here.begin(), here.end()), hi = *std::max_element(here.begin(), here.end());
    if (clear_left && lo - a > side) here.push_back(a + side);
    if (clear_right && b - hi > side) here.push_back(b - side);
  }

  /// Lane abscissae in cell k: the global lattice inside the cell's feasible
  /// x-intervals, plus the ends of those intervals where the clearance limits them.
  std::vector<double> lane_positions(std::size_t k) const {
    const Cell& c = cells_[k];
    std::vector<double> xs;
    const double w = c.x_close - c.x_open;
    if (!(w > 0)) return xs;
    auto feasible = [&](double X) { return !lane_pieces(k, X, true).empty(); };
    const int steps = std::max(16, int(std::ceil(w / (delta_ / 8))));
    std::vector<std::pair<double, double>> iv;
    auto refine = [&](double in, double out) {
      for (int it = 0; it < 60; ++it) {
        const double m = 0.5 * (in + out);
        if (feasible(m)) in = m; else out = m;
      }
      return in;
    };
    // sample strictly inside, so that a degenerate slice at an event is not used
    const double eps = 1e-12 * std::max(1.0, g_.extent());
    double prev_x = c.x_open + eps;
    bool prev_f = feasible(prev_x);
    double start = prev_f ? prev_x : 0;
    for (int s = 1; s <= steps; ++s) {
      const double X = s == steps ? c.x_close - eps : c.x_open + w * s / steps;
      const bool f = feasible(X);
      if (f && !prev_f) start = refine(X, prev_x);
      if (!f && prev_f) iv.emplace_back(start, refine(prev_x, X));
      prev_x = X;
      prev_f = f;
    }
    if (prev_f) iv.emplace_back(start, prev_x);
    const double x0 = g_.box()[0] + clearance_;
    for (const auto& [a, b] : iv) {
      std::vector<double> here;
      for (double k0 = std::ceil((a - x0) / spacing_); x0 + k0 * spacing_ <= b; k0 += 1) {
        const double X = x0 + k0 * spacing_;
        if (X >= a && X <= b) here.push_back(X);
      }
      add_end_lanes(a > c.x_open + 1e3 * eps, b < c.x_close - 1e3 * eps, a, b, here);
      std::sort(here.begin(), here.end());
      // drop near-duplicates (a lattice lane on a clearance end)
      for (double X : here)
        if (xs.empty() || X - xs.back() > 1e-9 * std::max(1.0, g_.extent())) xs.push_back(X);
    }
    return xs;
  }

  // ------------------------------------------------------------ components
  /// The parts of the free space at the clearance: CGAL's mitred inward offset of
  /// the domain at c, one polygon with holes a part (mitred, so inside the eroded
  /// domain). Their rings, pulled out onto the true erosion where the mitre cuts
  /// corners, are the headland loops.
  void build_components() {
    using Polygon = CGAL::Polygon_2<Kernel>;
    // a hair more than c, so that rounding cannot put the loop inside the clearance
    const double c = clearance_ + tol();
    auto to_loop = [&](auto begin, auto end) {
      std::vector<Vec3d> l;
      for (auto it = begin; it != end; ++it) {
        const Vec3d v{CGAL::to_double(it->x()), CGAL::to_double(it->y()), 0};
        if (!(c > 0) || point_clear(v)) l.push_back(v);
      }
      return c > 0 ? g_.headland_loop(l, c) : l;
    };
    if (!(c > 0)) {  // no clearance: the domain itself, one part
      Component k;
      for (const auto& r : rings_) {
        k.rings.push_back(r);
        k.loops.push_back(to_loop(r.begin(), r.end()));
      }
      comps_.push_back(std::move(k));
      return;
    }
    CGAL::Polygon_with_holes_2<Kernel> pwh(Polygon(rings_[0].begin(), rings_[0].end()));
    for (std::size_t r = 1; r < rings_.size(); ++r) pwh.add_hole(Polygon(rings_[r].begin(), rings_[r].end()));
    for (const auto& o : CGAL::create_interior_skeleton_and_offset_polygons_with_holes_2(c, pwh)) {
      Component k;
      k.area = CGAL::to_double(o->outer_boundary().area());
      auto add = [&](const Polygon& poly) {
        k.rings.emplace_back();
        for (auto it = poly.vertices_begin(); it != poly.vertices_end(); ++it)
          k.rings.back().emplace_back(CGAL::to_double(it->x()), CGAL::to_double(it->y()));
        std::vector<Vec3d> l = to_loop(poly.vertices_begin(), poly.vertices_end());
        if (l.size() >= 2) k.loops.push_back(std::move(l));
      };
      add(o->outer_boundary());
      for (auto h = o->holes_begin(); h != o->holes_end(); ++h) {
        add(*h);
        k.area += CGAL::to_double(h->area());  // holes are clockwise: negative area
      }
      comps_.push_back(std::move(k));
    }
  }

  /// The part holding p; a point in none of them (the true erosion is rounder than
  /// the mitred offset at reflex corners) goes to the part with the nearest ring.
  std::size_t component_of(const Vec3d& p) const {
    const P2 q(p[0], p[1]);
    auto in_ring = [&](const std::vector<P2>& r) {
      return CGAL::bounded_side_2(r.begin(), r.end(), q, Kernel()) != CGAL::ON_UNBOUNDED_SIDE;
    };
    for (std::size_t k = 0; k < comps_.size(); ++k) {
      const auto& rs = comps_[k].rings;
      if (rs.empty() || !in_ring(rs[0])) continue;
      if (std::none_of(rs.begin() + 1, rs.end(), [&](const std::vector<P2>& h) {
            return CGAL::bounded_side_2(h.begin(), h.end(), q, Kernel()) == CGAL::ON_BOUNDED_SIDE;
          }))
        return k;
    }
    std::size_t best = 0;
    double bd = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < comps_.size(); ++k)
      for (const auto& r : comps_[k].rings)
        for (std::size_t i = 0; i < r.size(); ++i) {
          const Seg3d s{Vec3d{r[i].x(), r[i].y(), 0}, Vec3d{r[(i + 1) % r.size()].x(), r[(i + 1) % r.size()].y(), 0}};
          const double d = sq_dist_point_segment(p, s);
          if (d < bd) { bd = d; best = k; }
        }
    return best;
  }

  // ---------------------------------------------------------------- the path
  std::vector<std::size_t> depth_first_order() const {
    std::vector<std::size_t> order;
    std::vector<char> seen(cells_.size(), 0);
    std::vector<std::size_t> stack;
    for (std::size_t s = 0; s < cells_.size(); ++s) {
      if (seen[s]) continue;
      stack.push_back(s);
      while (!stack.empty()) {  // every cell is pushed at most once per neighbour
        const std::size_t u = stack.back();
        stack.pop_back();
        if (seen[u]) continue;
        seen[u] = 1;
        order.push_back(u);
        // push in reverse so that the first-listed (earliest) neighbour is visited first
        for (auto it = cells_[u].nbrs.rbegin(); it != cells_[u].nbrs.rend(); ++it)
          if (!seen[*it]) stack.push_back(*it);
      }
    }
    return order;
  }

  /// The safety net. The headland sweeps up to c + δ from the boundary and the
  /// lattice lanes the rest, but where a bump of the boundary clips a lattice lane
  /// while the lane beside it runs on farther than c + 2δ from the boundary, a
  /// sliver between the two sweeps is left. Points of the band c … c + 3δ from the
  /// boundary (where lanes end) that keep the clearance and lie farther than δ from
  /// the path are gathered into pockets (within 0.75 δ of each other); each pocket
  /// is driven as a chain through its points along its main axis, nearest first,
  /// after the rest of the path.
  void cover_missed_pockets(Boustrophedon_result& R) {
    if (R.path.points.size() < 2) return;
    std::vector<Seg3d> segs;
    for (std::size_t i = 0; i + 1 < R.path.points.size(); ++i) {
      const Point_3& a = R.path.points[i];
      const Point_3& b = R.path.points[i + 1];
      segs.push_back({Vec3d{a.x(), a.y(), 0}, Vec3d{b.x(), b.y(), 0}});
    }
    const double reach = delta_ * (1 + 5e-3);
    const Segment_grid near_path(segs, std::max(2 * reach, g_.extent() / 4096), reach, g_.box());
    auto covered = [&](const Vec3d& q) {
      bool hit = false;
      near_path.for_each_candidate(q, [&](std::uint32_t id) {
        if (!hit && sq_dist_point_segment(q, segs[id]) <= reach * reach) hit = true;
      });
      return hit;
    };
    // the band, sampled every δ/3 along each edge and δ/4 across it
    std::vector<Vec3d> missed;
    const double step = delta_ / 3;
    for (const Seg3d& e : g_.edges()) {
      const Vec3d d = sub3(e.b, e.a);
      const double len = norm3(d);
      if (!(len > 0)) continue;
      const Vec3d n{-d[1] / len, d[0] / len, 0};
      const std::size_t m = std::min<std::size_t>(1u << 16, std::size_t(std::ceil(len / step)));
      for (std::size_t i = 0; i <= m; ++i)
        for (int j = 0; j <= 8; ++j)
          for (const double side : {-1.0, 1.0}) {
            const double o = side * (clearance_ + delta_ * (1 + 0.25 * j));
            const Vec3d q = lerp3(e.a, e.b, double(i) / double(m));
            const Vec3d p{q[0] + o * n[0], q[1] + o * n[1], 0};
            if (!covered(p) && point_clear(p)) missed.push_back(p);
          }
    }
    if (missed.empty()) return;
    // pockets: points within 0.75 δ of each other (union-find over a hash grid)
    const double link = 0.75 * delta_;
    std::vector<std::size_t> parent(missed.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](std::size_t i) { // iterative, with path halving: no recursion depth
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::size_t>> cells;
    auto key = [&](const Vec3d& p) {
      return std::make_pair(std::int64_t(std::floor(p[0] / link)), std::int64_t(std::floor(p[1] / link)));
    };
    for (std::size_t i = 0; i < missed.size(); ++i) cells[key(missed[i])].push_back(i);
    for (std::size_t i = 0; i < missed.size(); ++i) {
      const auto [kx, ky] = key(missed[i]);
      for (std::int64_t dx = -1; dx <= 1; ++dx)
        for (std::int64_t dy = -1; dy <= 1; ++dy) {
          const auto it = cells.find({kx + dx, ky + dy});
          if (it == cells.end()) continue;
          for (std::size_t j : it->second)
            if (norm3(sub3(missed[i], missed[j])) <= link) parent[find(i)] = find(j);
        }
    }
    std::map<std::size_t, std::vector<Vec3d>> by_root;
    for (std::size_t i = 0; i < missed.size(); ++i) by_root[find(i)].push_back(missed[i]);
    // each pocket a chain along its main axis, a point kept where the chain so far
    // is farther than δ/2 from it
    std::vector<std::vector<Vec3d>> chains;
    for (auto& [root, pts] : by_root) {
      double mx = 0, my = 0;
      for (const Vec3d& p : pts) { mx += p[0]; my += p[1]; }
      mx /= double(pts.size());
      my /= double(pts.size());
      double sxx = 0, sxy = 0, syy = 0;
      for (const Vec3d& p : pts) {
        sxx += (p[0] - mx) * (p[0] - mx);
        sxy += (p[0] - mx) * (p[1] - my);
        syy += (p[1] - my) * (p[1] - my);
      }
      const double th = 0.5 * std::atan2(2 * sxy, sxx - syy);
      const double ux = std::cos(th), uy = std::sin(th);
      std::sort(pts.begin(), pts.end(), [&](const Vec3d& a, const Vec3d& b) {
        return a[0] * ux + a[1] * uy < b[0] * ux + b[1] * uy;
      });
      std::vector<Vec3d> chain;
      for (const Vec3d& p : pts)
        if (chain.empty() || norm3(sub3(p, chain.back())) > 0.5 * delta_) chain.push_back(p);
      chains.push_back(std::move(chain));
    }
    std::vector<char> driven(chains.size(), 0);
    for (std::size_t it = 0; it < chains.size(); ++it) {
      std::size_t best = chains.size();
      bool reversed = false;
      double bd = std::numeric_limits<double>::infinity();
      for (std::size_t c = 0; c < chains.size(); ++c) {
        if (driven[c]) continue;
        const double d0 = norm3(sub3(chains[c].front(), cur_)), d1 = norm3(sub3(chains[c].back(), cur_));
        if (std::min(d0, d1) < bd) { bd = std::min(d0, d1); best = c; reversed = d1 < d0; }
      }
      driven[best] = 1;
      std::vector<Vec3d>& chain = chains[best];
      if (reversed) std::reverse(chain.begin(), chain.end());
      current_ = component_of(chain.front());
      if (move_to(chain.front(), Path_tag::transfer, Path_tag::transfer, R) == Move::none) {
        ++R.unreachable_lanes;
        continue;
      }
      for (std::size_t j = 1; j < chain.size(); ++j)
        if (move_to(chain[j], Path_tag::lane, Path_tag::lane, R) == Move::none) break;
      ++R.lane_count;
      ++R.pocket_count;
    }
  }

  enum class Move { direct, passage, none };

  /// Drives from the robot's position to p, in part `current_`: keeping the
  /// clearance if any route does (tag `t`, or `t_direct` when the route is one
  /// straight segment), else through the narrowest necks it must (tagged and
  /// measured), else not at all. Between two parts no route keeps the clearance, so
  /// none is searched for.
  Move move_to(const Vec3d& p, Path_tag t, Path_tag t_direct, Boustrophedon_result& R) {
    if (pos_comp_ == current_ && router_->route(cur_, p, hop_)) {
      for (const Vec3d& h : hop_) emit(h, hop_.size() == 1 ? t_direct : t, R);
      return Move::direct;
    }
    Boustrophedon_passage ps;
    if (!router_->passage(cur_, p, hop_, ps.length_below_clearance, ps.clearance_kept)) return Move::none;
    pos_comp_ = current_;
    if (!(ps.length_below_clearance > 0)) {  // the offset split what the clearance does not: a transfer
      for (const Vec3d& h : hop_) emit(h, Path_tag::transfer, R);
      return Move::direct;
    }
    ps.component = current_;
    const Vec3d from = cur_;
    ps.from = Point_2(from[0], from[1]);
    for (const Vec3d& h : hop_) {
      ps.length += norm3(sub3(h, cur_));
      emit(h, Path_tag::passage, R);
    }
    ps.to = Point_2(p[0], p[1]);
    R.passages.push_back(ps);
    R.components[current_].passage_length += ps.length;
    return Move::passage;
  }

  void emit(const Vec3d& p, Path_tag t, Boustrophedon_result& R) {
    Coverage_path& path = R.path;
    if (!path.points.empty()) {
      path.tags.back() = t;
      R.components[current_].path_length += norm3(sub3(p, cur_));
    }
    path.push_back(Point_3(p[0], p[1], 0), Path_tag::lane);
    cur_ = p;
    have_pos_ = true;
  }

  struct Piece { double y0, y1; std::size_t comp; };
  struct Cell_lanes {
    std::vector<double> xs;
    std::vector<std::vector<Piece>> pieces;  // per abscissa, bottom to top
  };

  /// Drives headland loop `loop` of part k once around from its vertex `first`;
  /// the length of the move to it.
  double drive_loop(std::size_t k, const std::vector<Vec3d>& loop, std::size_t first, Boustrophedon_result& R) {
    double move = 0;
    if (have_pos_) {
      const double before = R.components[k].path_length;
      if (move_to(loop[first], Path_tag::transfer, Path_tag::transfer, R) == Move::none) {
        ++R.unreachable_lanes;
        return 0;
      }
      move = R.components[k].path_length - before;
    } else {
      emit(loop[first], Path_tag::perimeter, R);
      pos_comp_ = k;
    }
    for (std::size_t j = 1; j <= loop.size(); ++j) {
      const Vec3d& q = loop[(first + j) % loop.size()];
      if (!router_->route(cur_, q, hop_)) break;  // cannot happen for a mitred offset; keep the path valid
      for (const Vec3d& h : hop_) emit(h, Path_tag::perimeter, R);
    }
    ++R.lane_count;
    ++R.components[k].perimeter_loops;
    return move;
  }

  /// The vertex of a loop nearest the robot (0 before the path begins).
  std::size_t nearest_vertex(const std::vector<Vec3d>& loop) const {
    std::size_t first = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < loop.size() && have_pos_; ++i) {
      const double d = norm3(sub3(loop[i], cur_));
      if (d < best) { best = d; first = i; }
    }
    return first;
  }

  /// The headland loops of part k from `from` on, each entered at its vertex
  /// nearest the robot (the depth-first order drives them all before the lanes).
  void plan_perimeter(std::size_t k, std::size_t from, std::size_t to, Boustrophedon_result& R) {
    for (std::size_t i = from; i < to && i < comps_[k].loops.size(); ++i)
      drive_loop(k, comps_[k].loops[i], nearest_vertex(comps_[k].loops[i]), R);
  }

  /// The lanes of one cell in one part, as (abscissa, pieces bottom to top).
  using Cell_sweep = std::vector<std::pair<double, std::vector<std::pair<double, double>>>>;

  /// The lanes of part k in cell ci (empty lanes left out).
  static Cell_sweep sweep_of(std::size_t k, const Cell_lanes& cl) {
    Cell_sweep s;
    for (std::size_t l = 0; l < cl.xs.size(); ++l) {
      std::vector<std::pair<double, double>> ps;
      for (const Piece& p : cl.pieces[l])
        if (p.comp == k) ps.emplace_back(p.y0, p.y1);
      if (!ps.empty()) s.emplace_back(cl.xs[l], std::move(ps));
    }
    return s;
  }

  /// The pieces of a cell in the order variant v drives them: v & 1 sweeps right to
  /// left, v & 2 starts downwards; the direction alternates from lane to lane.
  static std::vector<std::pair<Vec3d, Vec3d>> driven(const Cell_sweep& s, int v) {
    std::vector<std::pair<Vec3d, Vec3d>> out;
    bool up = !(v & 2);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const auto& [x, ps] = s[(v & 1) ? s.size() - 1 - i : i];
      for (std::size_t j = 0; j < ps.size(); ++j) {
        const auto& pr = ps[up ? j : ps.size() - 1 - j];
        out.push_back(up ? std::pair{Vec3d{x, pr.first, 0}, Vec3d{x, pr.second, 0}}
                         : std::pair{Vec3d{x, pr.second, 0}, Vec3d{x, pr.first, 0}});
      }
      up = !up;
    }
    return out;
  }

  /// The order of the cells of part k and the variant of each: depth first, each
  /// entered at its corner nearest the robot (the old order), or a short tour.
  std::vector<std::pair<std::size_t, int>> cell_order(const std::vector<Bcd_tour_cell>& tc,
                                                      Boustrophedon_result& R) const {
    Bcd_tour_solver solver(tc, have_pos_ ? std::optional<Vec3d>(cur_) : std::nullopt);
    R.cell_tour_lower_bound += solver.lower_bound();
    Bcd_tour t;
    if (order_ == Boustrophedon_cell_order::tour) {
      t = solver.solve();
    } else {
      bool placed = have_pos_;  // (a plain flag: GCC warns on an optional here)
      Vec3d at = cur_;
      for (std::size_t i = 0; i < tc.size(); ++i) {
        int best_v = -1;
        double best = std::numeric_limits<double>::infinity();
        for (int v = 0; v < 4; ++v) {
          const double d = !tc[i].valid[v] ? best : placed ? norm3(sub3(tc[i].entry[v], at)) : 0.0;
          if (d < best) { best = d; best_v = v; }
        }
        if (best_v < 0) continue;
        t.order.push_back(i);
        t.variant.push_back(best_v);
        at = tc[i].exit[best_v];
        placed = true;
      }
    }
    R.cell_tour_length += solver.length(t);
    std::vector<std::pair<std::size_t, int>> out;
    for (std::size_t i = 0; i < t.order.size(); ++i) out.emplace_back(t.order[i], t.variant[i]);
    return out;
  }

  /// The ways through a cell (its four corners) and round a headland loop (entered
  /// and left at one of its four extreme vertices), for the tour.
  static Bcd_tour_cell tour_cell(const Cell_sweep& s) {
    Bcd_tour_cell c;
    for (int v = 0; v < 4; ++v) {
      const auto d = driven(s, v);
      c.valid[v] = !d.empty();
      if (d.empty()) continue;
      c.entry[v] = d.front().first;
      c.exit[v] = d.back().second;
    }
    return c;
  }
  static std::array<std::size_t, 4> loop_vertices(const std::vector<Vec3d>& loop) {
    std::array<std::size_t, 4> e = {0, 0, 0, 0};
    for (std::size_t i = 0; i < loop.size(); ++i) {
      if (loop[i][0] < loop[e[0]][0]) e[0] = i;
      if (loop[i][0] > loop[e[1]][0]) e[1] = i;
      if (loop[i][1] < loop[e[2]][1]) e[2] = i;
      if (loop[i][1] > loop[e[3]][1]) e[3] = i;
    }
    return e;
  }
  static Bcd_tour_cell tour_loop(const std::vector<Vec3d>& loop) {
    Bcd_tour_cell c;
    const auto e = loop_vertices(loop);
    for (int v = 0; v < 4; ++v) {
      c.valid[v] = !loop.empty();
      if (!loop.empty()) c.entry[v] = c.exit[v] = loop[e[std::size_t(v)]];
    }
    return c;
  }

  /// The lane pieces of part k, cell by cell in the order of `cell_order`, and in a
  /// tour also its headland loops round the holes.
  void plan_lanes(std::size_t k, const std::vector<std::size_t>& order, const std::vector<Cell_lanes>& all,
                  Boustrophedon_result& R) {
    std::vector<std::size_t> cells;
    std::vector<Cell_sweep> sweeps;
    std::vector<Bcd_tour_cell> tc;
    for (std::size_t ci : order) {
      Cell_sweep s = sweep_of(k, all[ci]);
      if (s.empty()) continue;
      cells.push_back(ci);
      tc.push_back(tour_cell(s));
      sweeps.push_back(std::move(s));
    }
    const auto& loops = comps_[k].loops;
    const bool with_loops = perimeter_ && order_ == Boustrophedon_cell_order::tour;
    for (std::size_t j = 1; j < loops.size() && with_loops; ++j) tc.push_back(tour_loop(loops[j]));
    for (const auto& [i, v] : cell_order(tc, R)) {
      const double before = R.components[k].path_length;
      if (i >= sweeps.size()) {  // a headland loop
        const auto& loop = loops[i - sweeps.size() + 1];
        R.cell_transfer_length += drive_loop(k, loop, loop_vertices(loop)[std::size_t(v)], R);
        continue;
      }
      R.visit_order.push_back(cells[i]);
      ++R.components[k].cells;
      bool first_piece = true;
      for (const auto& [a, b] : driven(sweeps[i], v)) {
        if (have_pos_) {
          // a short straight hop to the next lane is a turn; anything else a transfer
          const Path_tag t = norm3(sub3(a, cur_)) <= 2.5 * spacing_ ? Path_tag::turn : Path_tag::transfer;
          if (move_to(a, Path_tag::transfer, t, R) == Move::none) { ++R.unreachable_lanes; continue; }
          if (first_piece) R.cell_transfer_length += R.components[k].path_length - before;
        } else {
          emit(a, Path_tag::lane, R);
          pos_comp_ = k;
        }
        first_piece = false;
        if (norm3(sub3(b, a)) > 0) emit(b, Path_tag::lane, R);
        ++R.lane_count;
        ++R.components[k].lane_pieces;
      }
    }
  }

  void plan(Boustrophedon_result& R) {
    if (!shared_) {
      own_router_ = std::make_unique<Bcd_passage_router>(g_, clearance_);
      cos_a_ = 1;
      sin_a_ = 0;
    }
    router_ = std::make_unique<Bcd_frame_router>(shared_ ? *shared_ : *own_router_, cos_a_, sin_a_);
    build_components();
    const std::vector<std::size_t> order = depth_first_order();
    // every lane piece, with the part of the free space that holds it
    std::vector<Cell_lanes> all(cells_.size());
    std::vector<std::vector<Vec3d>> anchors(comps_.size());  // where a part can be entered
    std::size_t first = comps_.size();
    for (std::size_t ci : order) {
      Cell_lanes& cl = all[ci];
      cl.xs = lane_positions(ci);
      for (double X : cl.xs) {
        cl.pieces.emplace_back();
        for (const auto& [a, b] : lane_pieces(ci, X)) {
          const std::size_t k = component_of(Vec3d{X, 0.5 * (a + b), 0});
          cl.pieces.back().push_back({a, b, k});
          anchors[k].push_back(Vec3d{X, a, 0});
          anchors[k].push_back(Vec3d{X, b, 0});
          if (first == comps_.size()) first = k;
          ++R.cells[ci].lanes;
        }
      }
    }
    if (perimeter_)
      for (std::size_t k = 0; k < comps_.size(); ++k)
        for (const auto& loop : comps_[k].loops) anchors[k].insert(anchors[k].end(), loop.begin(), loop.end());
    R.components.assign(comps_.size(), Boustrophedon_component{});
    for (std::size_t k = 0; k < comps_.size(); ++k) R.components[k].area = comps_[k].area;
    if (first == comps_.size()) first = 0;
    // the part of the first cell's first lane first (as before, when the free space
    // is in one piece), then always the part nearest to the robot
    std::vector<char> done(comps_.size(), 0);
    for (std::size_t it = 0; it < comps_.size(); ++it) {
      std::size_t k = first;
      if (it > 0) {
        double best = std::numeric_limits<double>::infinity();
        k = comps_.size();
        for (std::size_t j = 0; j < comps_.size(); ++j) {
          if (done[j]) continue;
          for (const Vec3d& a : anchors[j]) {
            const double d = norm3(sub3(a, cur_));
            if (d < best) { best = d; k = j; }
          }
        }
        if (k == comps_.size()) break;  // the rest hold nothing
      }
      done[k] = 1;
      if (anchors[k].empty()) continue;
      current_ = k;
      R.components[k].order = R.component_order.size();
      R.component_order.push_back(k);
      // the outer headland first; in a tour, the loops round the holes are stops of
      // the tour (driven where the path passes them), else all of them first
      const bool tour = order_ == Boustrophedon_cell_order::tour;
      if (perimeter_) plan_perimeter(k, 0, tour ? 1 : comps_[k].loops.size(), R);
      plan_lanes(k, order, all, R);
    }
    if (perimeter_) cover_missed_pockets(R);
    // what the user must know: moves below the clearance, and anything left out
    if (!R.passages.empty()) {
      double len = 0, below = 0, kept = clearance_;
      for (const auto& p : R.passages) { len += p.length; below += p.length_below_clearance; kept = std::min(kept, p.clearance_kept); }
      // unit-free, so that it reads the same whatever the caller's scale
      double total = 0;
      for (const auto& c : R.components) total += c.path_length;
      auto pct = [](double x) {
        char b[32];
        std::snprintf(b, sizeof b, "%.1f %%", 100 * x);
        return std::string(b);
      };
      R.warnings.push_back("the free space at the clearance is in " + std::to_string(comps_.size()) + " parts; " +
                           std::to_string(R.passages.size()) + " narrow passages join them (" +
                           pct(len / std::max(total, 1e-300)) + " of the path length, " +
                           pct(below / std::max(total, 1e-300)) + " closer to the boundary than the clearance, down to " +
                           pct(kept / clearance_) + " of it)");
    }
    if (R.unreachable_lanes > 0)
      R.warnings.push_back(std::to_string(R.unreachable_lanes) +
                           " lane pieces or headland loops cannot be reached from the rest of the path, not even "
                           "through a narrow passage; they are not on the path");
  }

  /// A part of the free space: its rings (the offset polygon with holes), headland
  /// loops and area.
  struct Component {
    std::vector<std::vector<P2>> rings;
    std::vector<std::vector<Vec3d>> loops;
    double area = 0;
  };

  Bcd_geometry g_;
  const std::vector<std::vector<P2>>& rings_ = g_.rings();
  double delta_;
  bool perimeter_;
  Boustrophedon_cell_order order_;
  double clearance_ = 0, lane_clearance_ = 0, spacing_ = 0;
  double end_margin_ = 0.05;  // the end lanes sit δ(1 − end_margin_) from the clearance end
  std::vector<double> edge_clearance_;  // per edge of g_: how near the lanes come
  std::vector<Cell> cells_;
  std::vector<Component> comps_;
  Bcd_passage_router* shared_;
  double cos_a_, sin_a_;
  std::unique_ptr<Bcd_passage_router> own_router_;
  std::unique_ptr<Bcd_frame_router> router_;
  // the robot while the path is planned: where it is, and the part it covers
  Vec3d cur_{0, 0, 0};
  bool have_pos_ = false;
  std::size_t current_ = 0, pos_comp_ = 0;  // the part being covered, the part the robot is in
  std::vector<Vec3d> hop_;
  mutable std::vector<std::uint32_t> cand_;
};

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

} // namespace internal

namespace internal {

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
