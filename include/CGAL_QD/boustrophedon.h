// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_BOUSTROPHEDON_H
#define CGAL_QD_BOUSTROPHEDON_H

/// \file boustrophedon.h
/// The baseline the QD planner is compared with: Choset's boustrophedon cellular
/// decomposition (BCD) of a planar polygon with holes, straight parallel lanes in
/// every cell, cells visited depth first, transfers that keep the tool clearance.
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
/// Headland. With `perimeter_pass` the path first follows the inward offset of
/// every ring at distance c (CGAL's straight-skeleton offset: mitred, so it lies
/// inside the eroded domain), which sweeps the cusps that straight lanes leave
/// along slanted boundaries.
///
/// Transfers. Between lanes and between cells the robot drives straight when the
/// straight segment keeps the clearance, and otherwise along the shortest path in
/// the visibility graph of the eroded domain, whose nodes sit at distance c
/// (mitred, and on the clearance arc) around the reflex corners of the domain —
/// where shortest paths bend.

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/exceptions.h>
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
#include <limits>
#include <map>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_QD {

/// \brief Options of `boustrophedon_coverage()`.
struct Boustrophedon_options {
  /// Distance the path keeps from the boundary; negative means the tool radius δ
  /// (the tool then touches the boundary but never crosses it).
  double clearance = -1;
  /// Direction in which the sweep line moves, degrees from the x axis; the lanes
  /// are perpendicular to it.
  double sweep_angle_deg = 0;
  /// Distance between neighbouring lanes; 0 means 2δ (no gap, no overlap).
  double lane_spacing = 0;
  /// First drive once around every boundary ring at the clearance (a headland
  /// pass). Straight lanes that end on a slanted boundary leave a cusp between
  /// every other pair of lane ends (the ends are joined alternately at the two
  /// sides); this pass sweeps them, as field robots and mowers do.
  bool perimeter_pass = true;
};

/// \brief One cell of the boustrophedon decomposition (in the sweep frame: x along
/// the sweep direction).
struct Boustrophedon_cell {
  double x_min = 0, x_max = 0;         ///< extent along the sweep direction
  std::vector<std::size_t> neighbors;  ///< cells sharing a split or merge event
  std::size_t lanes = 0;               ///< lane pieces planned in the cell
};

/// \brief The decomposition and the path.
struct Boustrophedon_result {
  std::size_t bcd_cell_count = 0;        ///< cells of positive width
  std::size_t trapezoid_count = 0;       ///< cells of the trapezoidal decomposition (positive width)
  std::vector<Boustrophedon_cell> cells; ///< all cells, including zero-width ones
  std::vector<std::size_t> visit_order;  ///< depth-first order of the cells with lanes
  Coverage_path path;                    ///< z = 0, in the input coordinates
  std::size_t lane_count = 0;            ///< lane pieces on the path
  std::size_t unreachable_lanes = 0;     ///< lane pieces that no clearance-keeping transfer reaches
  double clearance = 0;
};

namespace internal {

struct Bcd_edge_ref {
  std::size_t ring = 0, index = 0;  ///< edge from ring[index] to ring[index+1]
  bool operator==(const Bcd_edge_ref& o) const { return ring == o.ring && index == o.index; }
};

class Boustrophedon_planner {
public:
  using P2 = Kernel::Point_2;

  Boustrophedon_planner(std::vector<std::vector<P2>> rings, double radius, const Boustrophedon_options& opt)
    : rings_(std::move(rings)), delta_(radius), perimeter_(opt.perimeter_pass) {
    clearance_ = opt.clearance < 0 ? radius : opt.clearance;
    // the headland pass sweeps everything within c + δ of the boundary, so the
    // lanes need to come only that close (less overlap, same coverage)
    lane_clearance_ = perimeter_ ? clearance_ + radius : clearance_;
    spacing_ = opt.lane_spacing > 0 ? opt.lane_spacing : 2 * radius;
    for (const auto& r : rings_)
      for (std::size_t i = 0; i < r.size(); ++i) {
        const P2& a = r[i];
        const P2& b = r[(i + 1) % r.size()];
        edges_.push_back({Vec3d{a.x(), a.y(), 0.0}, Vec3d{b.x(), b.y(), 0.0}});
      }
    std::array<double, 6> box = {rings_[0][0].x(), rings_[0][0].y(), 0, rings_[0][0].x(), rings_[0][0].y(), 0};
    for (const auto& r : rings_)
      for (const P2& p : r) {
        box[0] = std::min(box[0], p.x()); box[1] = std::min(box[1], p.y());
        box[3] = std::max(box[3], p.x()); box[4] = std::max(box[4], p.y());
      }
    box_ = box;
    ext_ = std::max(box[3] - box[0], box[4] - box[1]);
    const double cell = std::max({2 * lane_clearance_, 2 * radius, ext_ / 512});
    grid_ = Segment_grid(edges_, cell, lane_clearance_ + 1e-9 * ext_, box);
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

  /// Shortest distance from segment pq to the boundary is at least c − tol (tol
  /// absorbs the rounding of rotated or offset coordinates; 1e-10·max(1, c)).
  bool segment_clear(const Vec3d& p, const Vec3d& q) const {
    const Seg3d s{p, q};
    grid_.candidates(s, 0.0, cand_);
    const double lim = clearance_ - tol();
    const double lim2 = lim > 0 ? lim * lim : 0;
    for (std::uint32_t id : cand_) {
      const Seg3d& e = edges_[id];
      if (segments_cross_2(s, e)) return false;
      const double d2 = std::min({sq_dist_point_segment(s.a, e), sq_dist_point_segment(s.b, e),
                                  sq_dist_point_segment(e.a, s), sq_dist_point_segment(e.b, s)});
      if (d2 < lim2) return false;
    }
    return true;
  }
  static bool segments_cross_2(const Seg3d& s, const Seg3d& e) {
    auto orient = [](const Vec3d& a, const Vec3d& b, const Vec3d& c) {
      const double v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      return (v > 0) - (v < 0);
    };
    const int o1 = orient(s.a, s.b, e.a), o2 = orient(s.a, s.b, e.b);
    const int o3 = orient(e.a, e.b, s.a), o4 = orient(e.a, e.b, s.b);
    return o1 * o2 < 0 && o3 * o4 < 0;
  }
  bool inside(const Vec3d& p) const {
    const P2 q(p[0], p[1]);
    if (CGAL::bounded_side_2(rings_[0].begin(), rings_[0].end(), q, Kernel()) != CGAL::ON_BOUNDED_SIDE) return false;
    for (std::size_t r = 1; r < rings_.size(); ++r)
      if (CGAL::bounded_side_2(rings_[r].begin(), rings_[r].end(), q, Kernel()) != CGAL::ON_UNBOUNDED_SIDE)
        return false;
    return true;
  }
  bool point_clear(const Vec3d& p) const { return inside(p) && segment_clear(p, p); }
  double tol() const { return 1e-10 * std::max(1.0, clearance_); }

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
  /// The pieces [y0, y1] of the line x = X inside cell `k` at distance ≥ c from
  /// the boundary.
  std::vector<std::pair<double, double>> lane_pieces(std::size_t k, double X) const {
    const Cell& c = cells_[k];
    std::size_t j = 0;
    for (std::size_t i = 0; i < c.slices.size(); ++i)
      if (c.slices[i].x <= X) j = i;
    const double y0 = y_at(c.slices[j].bot, X), y1 = y_at(c.slices[j].top, X);
    std::vector<std::pair<double, double>> out;
    if (!(y1 > y0)) return out;
    const Seg3d line{Vec3d{X, y0, 0}, Vec3d{X, y1, 0}};
    std::vector<std::pair<double, double>> blocked;
    grid_.candidates(line, 0.0, cand_);
    for (std::uint32_t id : cand_) {
      double t0, t1;
      if (near_interval(line, edges_[id], lane_clearance_ - 0.5 * tol(), t0, t1)) blocked.emplace_back(t0, t1);
    }
    std::sort(blocked.begin(), blocked.end());
    double t = 0;
    const double H = y1 - y0;
    for (const auto& [a, b] : blocked) {
      if (a > t) out.emplace_back(y0 + t * H, y0 + a * H);
      t = std::max(t, b);
    }
    if (t < 1) out.emplace_back(y0 + t * H, y1);
    return out;
  }

  /// Lane abscissae in cell k: the global lattice inside the cell's feasible
  /// x-intervals, plus the ends of those intervals where the clearance limits them.
  std::vector<double> lane_positions(std::size_t k) const {
    const Cell& c = cells_[k];
    std::vector<double> xs;
    const double w = c.x_close - c.x_open;
    if (!(w > 0)) return xs;
    auto feasible = [&](double X) { return !lane_pieces(k, X).empty(); };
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
    const double eps = 1e-12 * std::max(1.0, ext_);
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
    const double x0 = box_[0] + clearance_;
    for (const auto& [a, b] : iv) {
      std::vector<double> here;
      // where the clearance (not the sweep line) ends the cell, a lane at the very
      // end lets the tool reach the boundary; the headland pass does that instead
      const bool clear_left = !perimeter_ && a > c.x_open + 1e3 * eps;
      const bool clear_right = !perimeter_ && b < c.x_close - 1e3 * eps;
      if (clear_left) here.push_back(a);
      for (double k0 = std::ceil((a - x0) / spacing_); x0 + k0 * spacing_ <= b; k0 += 1) {
        const double X = x0 + k0 * spacing_;
        if (X >= a && X <= b) here.push_back(X);
      }
      if (clear_right) here.push_back(b);
      if (here.empty()) here.push_back(0.5 * (a + b));
      std::sort(here.begin(), here.end());
      // drop near-duplicates (a lattice lane on a clearance end)
      for (double X : here)
        if (xs.empty() || X - xs.back() > 1e-9 * std::max(1.0, ext_)) xs.push_back(X);
    }
    return xs;
  }

  // ------------------------------------------------------------ transfers
  void build_nodes() {
    const double c = clearance_ * (1 + 1e-9) + 2 * tol();
    for (std::size_t r = 0; r < rings_.size(); ++r) {
      const std::size_t n = rings_[r].size();
      for (std::size_t i = 0; i < n; ++i) {
        const P2 &p = pt(r, i + n - 1), &v = pt(r, i), &q = pt(r, i + 1);
        if (CGAL::orientation(p, v, q) != CGAL::RIGHT_TURN) continue;  // only reflex corners of the free space
        // inward normals of the two edges (interior on the left of each edge)
        auto normal = [](const P2& a, const P2& b) {
          const double dx = b.x() - a.x(), dy = b.y() - a.y(), l = std::hypot(dx, dy);
          return std::array<double, 2>{-dy / l, dx / l};
        };
        const auto n1 = normal(p, v), n2 = normal(v, q);
        std::array<double, 2> b = {n1[0] + n2[0], n1[1] + n2[1]};
        const double bl = std::hypot(b[0], b[1]);
        std::vector<Vec3d> cand = {Vec3d{v.x() + c * n1[0], v.y() + c * n1[1], 0},
                                   Vec3d{v.x() + c * n2[0], v.y() + c * n2[1], 0}};
        if (bl > 1e-12) {
          b = {b[0] / bl, b[1] / bl};
          const double cos_half = std::max(1e-3, b[0] * n1[0] + b[1] * n1[1]);
          cand.push_back(Vec3d{v.x() + c / cos_half * b[0], v.y() + c / cos_half * b[1], 0});  // mitred
          cand.push_back(Vec3d{v.x() + c * b[0], v.y() + c * b[1], 0});                         // on the arc
        }
        for (const Vec3d& x : cand)
          if (point_clear(x)) nodes_.push_back(x);
      }
    }
    vis_.assign(nodes_.size(), std::vector<signed char>(nodes_.size(), -1));
  }

  bool visible(std::size_t a, std::size_t b) {
    signed char& v = vis_[std::min(a, b)][std::max(a, b)];
    if (v < 0) v = segment_clear(nodes_[a], nodes_[b]) ? 1 : 0;
    return v == 1;
  }

  /// Clearance-keeping route from p to q (excluding p, including q); false if none.
  bool route(const Vec3d& p, const Vec3d& q, std::vector<Vec3d>& out) {
    out.clear();
    if (segment_clear(p, q)) { out.push_back(q); return true; }
    const std::size_t N = nodes_.size();
    // Dijkstra over nodes N (=p) and N+1 (=q) plus the corner nodes
    auto pos = [&](std::size_t i) -> const Vec3d& { return i < N ? nodes_[i] : (i == N ? p : q); };
    std::vector<double> dist(N + 2, std::numeric_limits<double>::infinity());
    std::vector<std::size_t> from(N + 2, std::size_t(-1));
    std::vector<char> done(N + 2, 0);
    using QE = std::pair<double, std::size_t>;
    std::priority_queue<QE, std::vector<QE>, std::greater<QE>> pq;
    dist[N] = 0;
    pq.push({0, N});
    auto sees = [&](std::size_t a, std::size_t b) {
      if (a < N && b < N) return visible(a, b);
      return segment_clear(pos(a), pos(b));
    };
    while (!pq.empty()) {
      const auto [d, u] = pq.top();
      pq.pop();
      if (done[u]) continue;
      done[u] = 1;
      if (u == N + 1) break;
      for (std::size_t w = 0; w < N + 2; ++w) {
        if (done[w] || w == N) continue;
        const double l = norm3(sub3(pos(u), pos(w)));
        if (d + l >= dist[w]) continue;
        if (!sees(u, w)) continue;
        dist[w] = d + l;
        from[w] = u;
        pq.push({dist[w], w});
      }
    }
    if (!done[N + 1]) return false;
    for (std::size_t u = N + 1; u != N; u = from[u]) out.push_back(pos(u));
    std::reverse(out.begin(), out.end());
    return true;
  }

  /// The rings of the inward offset of the domain at the clearance.
  std::vector<std::vector<Vec3d>> offset_loops() const {
    using Polygon = CGAL::Polygon_2<Kernel>;
    CGAL::Polygon_with_holes_2<Kernel> pwh(Polygon(rings_[0].begin(), rings_[0].end()));
    for (std::size_t r = 1; r < rings_.size(); ++r) pwh.add_hole(Polygon(rings_[r].begin(), rings_[r].end()));
    // a hair more than c, so that rounding cannot put the loop inside the clearance
    const double c = clearance_ + tol();
    std::vector<std::vector<Vec3d>> loops;
    if (!(c > 0)) {
      for (const auto& r : rings_) {
        loops.emplace_back();
        for (const P2& p : r) loops.back().push_back(Vec3d{p.x(), p.y(), 0});
      }
      return loops;
    }
    const auto offs = CGAL::create_interior_skeleton_and_offset_polygons_with_holes_2(c, pwh);
    auto add = [&](const Polygon& poly) {
      std::vector<Vec3d> l;
      for (auto it = poly.vertices_begin(); it != poly.vertices_end(); ++it) {
        const Vec3d v{CGAL::to_double(it->x()), CGAL::to_double(it->y()), 0};
        if (point_clear(v)) l.push_back(v);
      }
      if (l.size() >= 2) loops.push_back(std::move(l));
    };
    for (const auto& o : offs) {
      add(o->outer_boundary());
      for (auto h = o->holes_begin(); h != o->holes_end(); ++h) add(*h);
    }
    return loops;
  }

  // ---------------------------------------------------------------- the path
  void plan(Boustrophedon_result& R) {
    build_nodes();
    // depth-first order over the cell graph, from the first cell
    std::vector<std::size_t> order;
    {
      std::vector<char> seen(cells_.size(), 0);
      std::vector<std::size_t> stack;
      for (std::size_t s = 0; s < cells_.size(); ++s) {
        if (seen[s]) continue;
        stack.push_back(s);
        while (!stack.empty()) {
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
    }
    Coverage_path& path = R.path;
    bool have_pos = false;
    Vec3d cur{0, 0, 0};
    std::vector<Vec3d> hop;
    auto emit = [&](const Vec3d& p, Path_tag t) {
      if (!path.points.empty()) path.tags.back() = t;
      path.push_back(Point_3(p[0], p[1], 0), Path_tag::lane);
      cur = p;
      have_pos = true;
    };
    if (perimeter_) {
      for (const auto& loop : offset_loops()) {
        // enter the loop at its vertex nearest to the robot, drive around, close it
        std::size_t first = 0;
        if (have_pos) {
          double best = std::numeric_limits<double>::infinity();
          for (std::size_t i = 0; i < loop.size(); ++i) {
            const double d = norm3(sub3(loop[i], cur));
            if (d < best) { best = d; first = i; }
          }
          if (!route(cur, loop[first], hop)) { ++R.unreachable_lanes; continue; }
          for (const Vec3d& h : hop) emit(h, Path_tag::transfer);
        } else {
          emit(loop[first], Path_tag::perimeter);
        }
        for (std::size_t j = 1; j <= loop.size(); ++j) {
          const Vec3d& q = loop[(first + j) % loop.size()];
          if (!route(cur, q, hop)) break;  // cannot happen for a mitred offset; keep the path valid
          for (const Vec3d& h : hop) emit(h, Path_tag::perimeter);
        }
        ++R.lane_count;
      }
    }
    for (std::size_t k : order) {
      const std::vector<double> xs = lane_positions(k);
      std::vector<std::vector<std::pair<double, double>>> lanes;
      for (double X : xs) lanes.push_back(lane_pieces(k, X));
      std::size_t pieces = 0;
      for (const auto& l : lanes) pieces += l.size();
      R.cells[k].lanes = pieces;
      if (pieces == 0) continue;
      R.visit_order.push_back(k);
      // choose the sweep direction (left/right) and the first lane's direction
      // (up/down) that start nearest to where the robot is
      bool left_to_right = true, up = true;
      if (have_pos) {
        double best = std::numeric_limits<double>::infinity();
        for (int lr = 0; lr < 2; ++lr)
          for (int ud = 0; ud < 2; ++ud) {
            const std::size_t li = lr ? 0 : lanes.size() - 1;
            std::size_t l = li;
            while (lanes[l].empty()) l = lr ? l + 1 : l - 1;
            const double y = ud ? lanes[l].front().first : lanes[l].back().second;
            const double d = norm3(sub3(Vec3d{xs[l], y, 0}, cur));
            if (d < best) { best = d; left_to_right = lr; up = ud; }
          }
      }
      for (std::size_t s = 0; s < lanes.size(); ++s) {
        const std::size_t l = left_to_right ? s : lanes.size() - 1 - s;
        if (lanes[l].empty()) continue;
        std::vector<std::pair<double, double>> ps = lanes[l];
        if (!up) {
          std::reverse(ps.begin(), ps.end());
          for (auto& pr : ps) std::swap(pr.first, pr.second);
        }
        for (const auto& [ya, yb] : ps) {
          const Vec3d a{xs[l], ya, 0}, b{xs[l], yb, 0};
          if (have_pos) {
            if (!route(cur, a, hop)) { ++R.unreachable_lanes; continue; }
            // a short straight hop to the next lane is a turn; anything else a transfer
            const Path_tag t = norm3(sub3(a, cur)) <= 2.5 * spacing_ && hop.size() == 1 ? Path_tag::turn
                                                                                       : Path_tag::transfer;
            for (const Vec3d& h : hop) emit(h, t);
          } else {
            emit(a, Path_tag::lane);
          }
          if (norm3(sub3(b, a)) > 0) emit(b, Path_tag::lane);
          ++R.lane_count;
        }
        up = !up;
      }
    }
  }

  std::vector<std::vector<P2>> rings_;
  double delta_;
  bool perimeter_;
  double clearance_ = 0, lane_clearance_ = 0, spacing_ = 0, ext_ = 1;
  std::array<double, 6> box_{};
  std::vector<Seg3d> edges_;
  Segment_grid grid_;
  std::vector<Cell> cells_;
  std::vector<Vec3d> nodes_;
  std::vector<std::vector<signed char>> vis_;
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

/// \brief Boustrophedon cellular decomposition and coverage path of the polygon
/// with holes (`outer` counter-clockwise, `holes` clockwise; other orientations are
/// corrected) for a tool of radius `radius`.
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
  if (!std::isfinite(opt.clearance) || !std::isfinite(opt.sweep_angle_deg))
    throw invalid_argument("boustrophedon: clearance and sweep angle must be finite");
  const double a = -opt.sweep_angle_deg * 3.14159265358979323846 / 180.0;
  const double c = std::cos(a), s = std::sin(a);
  std::vector<std::vector<Point_2>> rings;
  auto rotated = [&](const std::vector<Point_2>& r) {
    std::vector<Point_2> o;
    for (const Point_2& p : r) o.push_back(opt.sweep_angle_deg == 0 ? p : internal::bcd_rotate(p, c, s));
    return o;
  };
  rings.push_back(internal::bcd_clean_ring(rotated(outer), true, "outer ring"));
  for (const auto& h : holes) rings.push_back(internal::bcd_clean_ring(rotated(h), false, "hole"));
  internal::Boustrophedon_planner planner(std::move(rings), radius, opt);
  Boustrophedon_result R = planner.run();
  if (opt.sweep_angle_deg != 0)
    for (Point_3& p : R.path.points) {
      const Point_2 q = internal::bcd_rotate(Point_2(p.x(), p.y()), c, -s);
      p = Point_3(q.x(), q.y(), 0);
    }
  return R;
}

} // namespace CGAL_QD

#endif // CGAL_QD_BOUSTROPHEDON_H
