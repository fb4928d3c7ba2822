// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_BOUSTROPHEDON_CELL_ORDER_H
#define CGAL_QD_INTERNAL_BOUSTROPHEDON_CELL_ORDER_H

// The order in which the boustrophedon planner sweeps the cells of one part of the
// free space: a short open tour over the cells, each swept in one of its variants
// (the corner it is entered at; the exit follows from the lane count parity).
//
// A generalised travelling-salesman problem, solved as field planners do: greedy
// nearest entry, then 2-opt and Or-opt moves on the sequence, and after every
// accepted move a dynamic programme that re-chooses the variant of every cell for
// the order found. Distances are straight-line: the routed transfers are at least
// that long, so the lower bound below holds for them too, and on fields (few, small
// obstacles) they are close.

#include <CGAL_QD/internal/segment_proximity.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// One cell to sweep: up to four ways through it (entry, exit). A variant that does
/// not exist has `valid` false.
struct Bcd_tour_cell {
  std::array<Vec3d, 4> entry{}, exit{};
  std::array<bool, 4> valid{};
};

/// A tour: positions into the cell list, the variant of each, its straight-line length.
struct Bcd_tour {
  std::vector<std::size_t> order;
  std::vector<int> variant;
  double length = 0;
};

class Bcd_tour_solver {
public:
  /// `start`: where the robot is (none: the tour may begin anywhere).
  Bcd_tour_solver(const std::vector<Bcd_tour_cell>& cells, std::optional<Vec3d> start)
    : cells_(cells), start_(start) {
    // the variant that drives a cell backwards: entry and exit swapped (a
    // boustrophedon sweep reversed is the sweep from the other side)
    rev_.assign(cells_.size(), {-1, -1, -1, -1});
    for (std::size_t c = 0; c < cells_.size(); ++c)
      for (int v = 0; v < 4; ++v)
        for (int w = 0; w < 4 && cells_[c].valid[v]; ++w)
          if (cells_[c].valid[w] && cells_[c].entry[w] == cells_[c].exit[v] && cells_[c].exit[w] == cells_[c].entry[v])
            rev_[c][std::size_t(v)] = w;
  }

  /// Greedy, then 2-opt and Or-opt until no move shortens the tour (at most
  /// `max_rounds` rounds of each), the variants re-chosen after every round.
  Bcd_tour solve(std::size_t max_rounds = 50) {
    Bcd_tour t = greedy();
    if (t.order.size() < 2) return t;
    choose_variants(t);
    for (std::size_t round = 0; round < max_rounds; ++round) {
      const bool a = two_opt(t);
      const bool b = or_opt(t);
      choose_variants(t);
      if (!a && !b) break;
    }
    return t;
  }

  /// Straight-line length of the tour (the move from `start` included).
  double length(const Bcd_tour& t) const {
    double L = 0;
    for (std::size_t i = 0; i < t.order.size(); ++i) L += in_cost(t, i);
    return L;
  }

  /// A lower bound on any tour's transfers: every cell is entered once, from the
  /// start or from another cell's exit, by a move at least the shortest of those.
  /// Without a start, the first cell is entered from nowhere: its term is dropped
  /// (the largest, to stay a bound whichever cell is first).
  double lower_bound() const {
    double lb = 0, largest = 0;
    for (std::size_t j = 0; j < cells_.size(); ++j) {
      double best = std::numeric_limits<double>::infinity();
      for (int w = 0; w < 4; ++w) {
        if (!cells_[j].valid[w]) continue;
        if (start_) best = std::min(best, d(*start_, cells_[j].entry[w]));
        for (std::size_t i = 0; i < cells_.size(); ++i)
          for (int u = 0; u < 4 && i != j; ++u)
            if (cells_[i].valid[u]) best = std::min(best, d(cells_[i].exit[u], cells_[j].entry[w]));
      }
      if (!std::isfinite(best)) continue;  // a lone cell without a start
      lb += best;
      largest = std::max(largest, best);
    }
    return start_ ? lb : lb - largest;
  }

private:
  static double d(const Vec3d& a, const Vec3d& b) { return norm3(sub3(a, b)); }
  const Vec3d& entry(const Bcd_tour& t, std::size_t i) const { return cells_[t.order[i]].entry[t.variant[i]]; }
  const Vec3d& exit(const Bcd_tour& t, std::size_t i) const { return cells_[t.order[i]].exit[t.variant[i]]; }
  /// The move into position i of the tour.
  double in_cost(const Bcd_tour& t, std::size_t i) const {
    if (i > 0) return d(exit(t, i - 1), entry(t, i));
    return start_ ? d(*start_, entry(t, 0)) : 0.0;
  }

  Bcd_tour greedy() const {
    Bcd_tour t;
    std::vector<char> used(cells_.size(), 0);
    std::optional<Vec3d> cur = start_;
    for (std::size_t it = 0; it < cells_.size(); ++it) {  // one cell placed per round
      double best = std::numeric_limits<double>::infinity();
      std::size_t bc = cells_.size();
      int bv = 0;
      for (std::size_t c = 0; c < cells_.size(); ++c)
        for (int v = 0; v < 4 && !used[c]; ++v) {
          if (!cells_[c].valid[v]) continue;
          const double x = cur ? d(*cur, cells_[c].entry[v]) : 0.0;
          if (x < best) { best = x; bc = c; bv = v; }
        }
      if (bc == cells_.size()) break;  // cells without a variant are not swept
      used[bc] = 1;
      t.order.push_back(bc);
      t.variant.push_back(bv);
      cur = cells_[bc].exit[bv];
    }
    t.length = length(t);
    return t;
  }

  /// For the order of t, the variants that make it shortest (a shortest path
  /// through the layers of four variants).
  void choose_variants(Bcd_tour& t) const {
    const std::size_t n = t.order.size();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<std::array<double, 4>> f(n, {inf, inf, inf, inf});
    std::vector<std::array<int, 4>> from(n, {0, 0, 0, 0});
    for (std::size_t i = 0; i < n; ++i) {
      const Bcd_tour_cell& c = cells_[t.order[i]];
      for (int v = 0; v < 4; ++v) {
        if (!c.valid[v]) continue;
        if (i == 0) { f[0][v] = start_ ? d(*start_, c.entry[v]) : 0.0; continue; }
        const Bcd_tour_cell& p = cells_[t.order[i - 1]];
        for (int u = 0; u < 4; ++u) {
          if (!p.valid[u]) continue;
          const double x = f[i - 1][u] + d(p.exit[u], c.entry[v]);
          if (x < f[i][v]) { f[i][v] = x; from[i][v] = u; }
        }
      }
    }
    int v = int(std::min_element(f[n - 1].begin(), f[n - 1].end()) - f[n - 1].begin());
    for (std::size_t i = n; i-- > 0;) {
      t.variant[i] = v;
      v = from[i][v];
    }
    t.length = length(t);
  }

  /// Reverses t[i..j] when that shortens the tour (each cell then driven
  /// backwards, so the moves inside the segment keep their lengths). First
  /// improvement; true if some move was made.
  bool two_opt(Bcd_tour& t) const {
    const std::size_t n = t.order.size();
    bool moved = false;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        bool ok = true;
        for (std::size_t k = i; k <= j && ok; ++k) ok = rev_[t.order[k]][std::size_t(t.variant[k])] >= 0;
        if (!ok) continue;
        const double before = in_cost(t, i) + (j + 1 < n ? in_cost(t, j + 1) : 0.0);
        const Vec3d& new_in = exit(t, j);   // the reversed segment starts where t[j] ended
        const Vec3d& new_out = entry(t, i); // and ends where t[i] began
        double after = i > 0 ? d(exit(t, i - 1), new_in) : (start_ ? d(*start_, new_in) : 0.0);
        if (j + 1 < n) after += d(new_out, entry(t, j + 1));
        if (after < before - 1e-9 * (1 + before)) {
          std::reverse(t.order.begin() + std::ptrdiff_t(i), t.order.begin() + std::ptrdiff_t(j + 1));
          std::reverse(t.variant.begin() + std::ptrdiff_t(i), t.variant.begin() + std::ptrdiff_t(j + 1));
          for (std::size_t k = i; k <= j; ++k) t.variant[k] = rev_[t.order[k]][std::size_t(t.variant[k])];
          moved = true;
        }
      }
    t.length = length(t);
    return moved;
  }

  /// Moves a run of 1 to 3 cells elsewhere in the tour (forwards or backwards)
  /// when that shortens it. First improvement; true if some move was made.
  bool or_opt(Bcd_tour& t) const {
    bool moved = false;
    for (std::size_t L = 1; L <= 3; ++L)
      for (std::size_t s = 0; s + L <= t.order.size(); ++s)
        if (or_move(t, s, L)) moved = true;
    t.length = length(t);
    return moved;
  }

  /// Tries every place for the run t[s..s+L-1], kept or reversed; makes the best
  /// move if it shortens the tour.
  bool or_move(Bcd_tour& t, std::size_t s, std::size_t L) const {
    const std::size_t n = t.order.size(), e = s + L;  // run is [s, e)
    if (n <= L) return false;
    bool can_rev = true;
    for (std::size_t k = s; k < e; ++k) can_rev = can_rev && rev_[t.order[k]][std::size_t(t.variant[k])] >= 0;
    // the tour without the run: what removing it saves
    auto pt_before = [&](std::size_t i) -> std::optional<Vec3d> {  // exit of position i-1, or the start
      if (i > 0) return exit(t, i - 1);
      return start_;
    };
    auto dd = [&](const std::optional<Vec3d>& a, const Vec3d& b) { return a ? d(*a, b) : 0.0; };
    const double removed = in_cost(t, s) + (e < n ? in_cost(t, e) : 0.0) -
                           (e < n ? dd(pt_before(s), entry(t, e)) : 0.0);
    const Vec3d run_in = entry(t, s), run_out = exit(t, e - 1);
    double best = 1e-9 * (1 + t.length);
    std::size_t best_p = n;
    bool best_rev = false;
    // insert before position p of the tour without the run (p in [0, n-L])
    for (std::size_t p = 0; p + L <= n; ++p) {
      if (p == s) continue;  // where it is
      const std::size_t q = p < s ? p : p + L;  // the position p in the full tour
      const std::optional<Vec3d> a = pt_before(q);
      const bool has_next = q < n;
      for (int r = 0; r < (can_rev ? 2 : 1); ++r) {
        const Vec3d& in = r ? run_out : run_in;
        const Vec3d& out = r ? run_in : run_out;
        const double old_edge = has_next ? dd(a, entry(t, q)) : 0.0;
        const double added = dd(a, in) + (has_next ? d(out, entry(t, q)) : 0.0) - old_edge;
        const double gain = removed - added;
        if (gain > best) { best = gain; best_p = p; best_rev = r; }
      }
    }
    if (best_p == n) return false;
    std::vector<std::size_t> ro(t.order.begin() + std::ptrdiff_t(s), t.order.begin() + std::ptrdiff_t(e));
    std::vector<int> rv(t.variant.begin() + std::ptrdiff_t(s), t.variant.begin() + std::ptrdiff_t(e));
    if (best_rev) {
      std::reverse(ro.begin(), ro.end());
      std::reverse(rv.begin(), rv.end());
      for (std::size_t k = 0; k < L; ++k) rv[k] = rev_[ro[k]][std::size_t(rv[k])];
    }
    t.order.erase(t.order.begin() + std::ptrdiff_t(s), t.order.begin() + std::ptrdiff_t(e));
    t.variant.erase(t.variant.begin() + std::ptrdiff_t(s), t.variant.begin() + std::ptrdiff_t(e));
    t.order.insert(t.order.begin() + std::ptrdiff_t(best_p), ro.begin(), ro.end());
    t.variant.insert(t.variant.begin() + std::ptrdiff_t(best_p), rv.begin(), rv.end());
    t.length = length(t);
    return true;
  }

  const std::vector<Bcd_tour_cell>& cells_;
  std::optional<Vec3d> start_;
  std::vector<std::array<int, 4>> rev_;
};

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_BOUSTROPHEDON_CELL_ORDER_H
