// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_BOUSTROPHEDON_DECOMPOSITION_H
#define CGAL_QD_INTERNAL_BOUSTROPHEDON_DECOMPOSITION_H

// The boustrophedon cellular decomposition of a polygon with holes, in the frame
// where the sweep line is vertical and moves in +x (boustrophedon.h rotates the rings
// there). Cells change only where the number of intervals of the sweep line inside
// the domain changes: a split vertex closes one cell and opens two, a merge vertex
// closes two and opens one, a start or end vertex opens or closes one. At the other
// vertices a cell goes on with a new bottom or top edge (a new slice); the
// trapezoidal decomposition would cut there, and its cell count is kept for
// comparison. Ties in x are broken lexicographically by y (a symbolic rotation of
// the sweep line), so vertical edges need no special case.

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/exceptions.h>

#include <CGAL/enum.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_QD {
namespace internal {

struct Bcd_edge_ref {
  std::size_t ring = 0, index = 0;  ///< edge from ring[index] to ring[index+1]
  bool operator==(const Bcd_edge_ref& o) const { return ring == o.ring && index == o.index; }
};

class Bcd_decomposition {
public:
  using P2 = Kernel::Point_2;
  /// From abscissa x on, the cell lies between these two edges.
  struct Slice { double x; Bcd_edge_ref bot, top; };
  struct Cell {
    double x_open = 0, x_close = 0;
    std::vector<Slice> slices;
    std::vector<std::size_t> nbrs;  ///< cells sharing a split or merge event
    double trap_open = 0;           ///< where the current trapezoid began
  };

  /// `rings`: the outer ring counter-clockwise, then the holes clockwise, without
  /// repeated or collinear vertices. Throws `invalid_input` where rings touch or cross.
  explicit Bcd_decomposition(const std::vector<std::vector<P2>>& rings) : rings_(rings) { sweep(); }

  /// All cells, including zero-width ones (vertical edges).
  const std::vector<Cell>& cells() const { return cells_; }
  /// Cells of positive width.
  std::size_t cell_count() const {
    return std::size_t(std::count_if(cells_.begin(), cells_.end(), [](const Cell& c) { return c.x_close > c.x_open; }));
  }
  /// Cells of the trapezoidal decomposition (positive width).
  std::size_t trapezoid_count() const { return trapezoids_; }

  /// The interval [y0, y1] of the line x = X inside cell k (empty when y1 <= y0).
  std::pair<double, double> span(std::size_t k, double X) const {
    const Cell& c = cells_[k];
    std::size_t j = 0;
    for (std::size_t i = 0; i < c.slices.size(); ++i)
      if (c.slices[i].x <= X) j = i;
    return {y_at(c.slices[j].bot, X), y_at(c.slices[j].top, X)};
  }

  /// The cells depth first over the adjacency graph (the order of old, and the
  /// order in which the planner lists the lane pieces).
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

private:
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

  static Error not_simple(const P2& v) {
    return invalid_input("boustrophedon decomposition: the polygon is not simple near (" + std::to_string(v.x()) +
                         ", " + std::to_string(v.y()) + "); rings must not touch or cross");
  }

  /// The sweep over the vertices in lexicographic order; each event opens, closes or
  /// continues the cells it touches.
  void sweep() {
    struct Event { std::size_t ring, index; };
    std::vector<Event> ev;
    for (std::size_t r = 0; r < rings_.size(); ++r)
      for (std::size_t i = 0; i < rings_[r].size(); ++i) ev.push_back({r, i});
    std::sort(ev.begin(), ev.end(), [&](const Event& a, const Event& b) {
      return lex_less(pt(a.ring, a.index), pt(b.ring, b.index));
    });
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
        start_or_split(v, q_low ? en : ep, q_low ? ep : en, convex);
      } else if (!p_after && !q_after) {
        end_or_merge(v, ep, en, convex);
      } else {  // regular: one edge ends here, the other begins
        go_on(v, p_after ? en : ep, p_after ? ep : en);
      }
    }
    if (!active_.empty()) throw invalid_input("boustrophedon decomposition: the sweep did not close every cell");
  }

  std::size_t open(double x, Bcd_edge_ref bot, Bcd_edge_ref top) {
    Cell c;
    c.x_open = x;
    c.trap_open = x;
    c.slices.push_back({x, bot, top});
    cells_.push_back(c);
    active_.push_back(cells_.size() - 1);
    return cells_.size() - 1;
  }
  void close(std::size_t k, double x) {
    cells_[k].x_close = x;
    if (x > cells_[k].trap_open) ++trapezoids_;
    active_.erase(std::find(active_.begin(), active_.end(), k));
  }
  void link(std::size_t a, std::size_t b) {
    cells_[a].nbrs.push_back(b);
    cells_[b].nbrs.push_back(a);
  }

  /// Both edges at v go on to the right (lo below hi): a convex v starts a cell, a
  /// reflex one splits the cell it lies in.
  void start_or_split(const P2& v, Bcd_edge_ref lo, Bcd_edge_ref hi, bool convex) {
    if (convex) {
      open(v.x(), lo, hi);
      return;
    }
    std::size_t c = std::size_t(-1);
    for (std::size_t k : active_) {
      const Slice& s = cells_[k].slices.back();
      if (above(v, s.bot) && !above(v, s.top)) { c = k; break; }
    }
    if (c == std::size_t(-1)) throw not_simple(v);
    const Slice s = cells_[c].slices.back();
    close(c, v.x());
    const std::size_t a = open(v.x(), s.bot, lo);
    const std::size_t b = open(v.x(), hi, s.top);
    link(c, a);
    link(c, b);
  }

  /// Both edges at v (ep, en) end here: a convex v ends the cell between them, a
  /// reflex one merges the cells below and above it.
  void end_or_merge(const P2& v, Bcd_edge_ref ep, Bcd_edge_ref en, bool convex) {
    auto is_one = [&](const Bcd_edge_ref& x) { return x == ep || x == en; };
    if (convex) {
      std::size_t c = std::size_t(-1);
      for (std::size_t k : active_) {
        const Slice& s = cells_[k].slices.back();
        if (is_one(s.bot) && is_one(s.top)) { c = k; break; }
      }
      if (c == std::size_t(-1)) throw not_simple(v);
      close(c, v.x());
      return;
    }
    std::size_t lo = std::size_t(-1), hi = std::size_t(-1);
    for (std::size_t k : active_) {
      const Slice& s = cells_[k].slices.back();
      if (is_one(s.top)) lo = k;
      if (is_one(s.bot)) hi = k;
    }
    if (lo == std::size_t(-1) || hi == std::size_t(-1) || lo == hi) throw not_simple(v);
    const Bcd_edge_ref bot = cells_[lo].slices.back().bot, top = cells_[hi].slices.back().top;
    close(lo, v.x());
    close(hi, v.x());
    const std::size_t c = open(v.x(), bot, top);
    link(lo, c);
    link(hi, c);
  }

  /// One edge ends at v and the next begins: the cell bounded by it goes on with a
  /// new slice (a new trapezoid).
  void go_on(const P2& v, Bcd_edge_ref ending, Bcd_edge_ref starting) {
    for (std::size_t k : active_) {
      Slice s = cells_[k].slices.back();
      if (s.bot == ending) s.bot = starting;
      else if (s.top == ending) s.top = starting;
      else continue;
      s.x = v.x();
      cells_[k].slices.push_back(s);
      if (v.x() > cells_[k].trap_open) ++trapezoids_;
      cells_[k].trap_open = v.x();
      return;
    }
    throw not_simple(v);
  }

  const std::vector<std::vector<P2>>& rings_;
  std::vector<Cell> cells_;
  std::vector<std::size_t> active_;  // the cells the sweep line crosses
  std::size_t trapezoids_ = 0;
};

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_BOUSTROPHEDON_DECOMPOSITION_H
