// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_OPEN_TOUR_H
#define CGAL_QD_INTERNAL_OPEN_TOUR_H

// A short open tour over stops, each of which can be driven in one of up to four
// ways (its variants: where it is entered and where that leaves the robot). Both
// planners order their work with it: the boustrophedon planner the cells of a part
// of the free space and its headland loops (a cell is entered at one of its four
// corners, the exit follows from the lane count's parity; boustrophedon_planner.h),
// the QD planner the runs of a cell swept once (a run is driven either way;
// run_order.h).
//
// A generalised travelling-salesman problem, solved as field planners do: greedy
// nearest entry, then 2-opt and Or-opt moves on the sequence, and after every
// accepted move a dynamic programme that re-chooses the variant of every stop for
// the order found. Distances are straight-line: the routed moves are at least that
// long, so the lower bound below holds for them too, and where the obstacles are few
// and small they are close.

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

/// One stop: up to four ways through it (entry, exit). A variant that does not exist
/// has `valid` false.
struct Tour_stop {
  std::array<Vec3d, 4> entry{}, exit{};
  std::array<bool, 4> valid{};
};

/// A tour: positions into the stop list, the variant of each, its straight-line length.
struct Open_tour {
  std::vector<std::size_t> order;
  std::vector<int> variant;
  double length = 0;
};

class Open_tour_solver {
public:
  /// `start`: where the robot is (none: the tour may begin anywhere).
  Open_tour_solver(const std::vector<Tour_stop>& stops, std::optional<Vec3d> start)
    : stops_(stops), start_(start) {
    // the variant that drives a stop backwards: entry and exit swapped (a
    // boustrophedon sweep reversed is the sweep from the other side)
    rev_.assign(stops_.size(), {-1, -1, -1, -1});
    for (std::size_t c = 0; c < stops_.size(); ++c)
      for (int v = 0; v < 4; ++v)
        for (int w = 0; w < 4 && stops_[c].valid[v]; ++w)
          if (stops_[c].valid[w] && stops_[c].entry[w] == stops_[c].exit[v] && stops_[c].exit[w] == stops_[c].entry[v])
            rev_[c][std::size_t(v)] = w;
  }

  /// Greedy, then 2-opt and Or-opt until no move shortens the tour, the variants
  /// re-chosen after every round: at most `max_rounds` rounds, and at most
  /// `max_work` move evaluations (a round costs about 6.5 n^2 of them; the runs of a
  /// big cell swept once are a thousand stops).
  Open_tour solve(std::size_t max_rounds = 50, double max_work = 5e7) {
    Open_tour t = greedy();
    if (t.order.size() < 2) return t;
    choose_variants(t);
    const double n = double(t.order.size()), per_round = 6.5 * n * n;
    for (std::size_t round = 0; round < max_rounds && double(round) * per_round < max_work; ++round) {
      const bool a = two_opt(t);
      const bool b = or_opt(t);
      choose_variants(t);
      if (!a && !b) break;
    }
    return t;
  }

  /// Straight-line length of the tour (the move from `start` included).
  double length(const Open_tour& t) const {
    double L = 0;
    for (std::size_t i = 0; i < t.order.size(); ++i) L += in_cost(t, i);
    return L;
  }

  /// A lower bound on any tour's transfers: every stop is entered once, from the
  /// start or from another stop's exit, by a move at least the shortest of those.
  /// Without a start, the first stop is entered from nowhere: its term is dropped
  /// (the largest, to stay a bound whichever stop is first).
  double lower_bound() const {
    double lb = 0, largest = 0;
    for (std::size_t j = 0; j < stops_.size(); ++j) {
      double best = std::numeric_limits<double>::infinity();
      for (int w = 0; w < 4; ++w) {
        if (!stops_[j].valid[w]) continue;
        if (start_) best = std::min(best, d(*start_, stops_[j].entry[w]));
        for (std::size_t i = 0; i < stops_.size(); ++i)
          for (int u = 0; u < 4 && i != j; ++u)
            if (stops_[i].valid[u]) best = std::min(best, d(stops_[i].exit[u], stops_[j].entry[w]));
      }
      if (!std::isfinite(best)) continue;  // a lone stop without a start
      lb += best;
      largest = std::max(largest, best);
    }
    return start_ ? lb : lb - largest;
  }

private:
  static double d(const Vec3d& a, const Vec3d& b) { return norm3(sub3(a, b)); }
  const Vec3d& entry(const Open_tour& t, std::size_t i) const { return stops_[t.order[i]].entry[t.variant[i]]; }
  const Vec3d& exit(const Open_tour& t, std::size_t i) const { return stops_[t.order[i]].exit[t.variant[i]]; }
  /// The move into position i of the tour.
  double in_cost(const Open_tour& t, std::size_t i) const {
    if (i > 0) return d(exit(t, i - 1), entry(t, i));
    return start_ ? d(*start_, entry(t, 0)) : 0.0;
  }

  Open_tour greedy() const {
    Open_tour t;
    std::vector<char> used(stops_.size(), 0);
    std::optional<Vec3d> cur = start_;
    for (std::size_t it = 0; it < stops_.size(); ++it) {  // one stop placed per round
      double best = std::numeric_limits<double>::infinity();
      std::size_t bc = stops_.size();
      int bv = 0;
      for (std::size_t c = 0; c < stops_.size(); ++c)
        for (int v = 0; v < 4 && !used[c]; ++v) {
          if (!stops_[c].valid[v]) continue;
          const double x = cur ? d(*cur, stops_[c].entry[v]) : 0.0;
          if (x < best) { best = x; bc = c; bv = v; }
        }
      if (bc == stops_.size()) break;  // stops without a variant are left out
      used[bc] = 1;
      t.order.push_back(bc);
      t.variant.push_back(bv);
      cur = stops_[bc].exit[bv];
    }
    t.length = length(t);
    return t;
  }

  /// For the order of t, the variants that make it shortest (a shortest path
  /// through the layers of four variants).
  void choose_variants(Open_tour& t) const {
    const std::size_t n = t.order.size();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<std::array<double, 4>> f(n, {inf, inf, inf, inf});
    std::vector<std::array<int, 4>> from(n, {0, 0, 0, 0});
    for (std::size_t i = 0; i < n; ++i) {
      const Tour_stop& c = stops_[t.order[i]];
      for (int v = 0; v < 4; ++v) {
        if (!c.valid[v]) continue;
        if (i == 0) { f[0][v] = start_ ? d(*start_, c.entry[v]) : 0.0; continue; }
        const Tour_stop& p = stops_[t.order[i - 1]];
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

  /// Reverses t[i..j] when that shortens the tour (each stop then driven
  /// backwards, so the moves inside the segment keep their lengths). First
  /// improvement; true if some move was made.
  bool two_opt(Open_tour& t) const {
    const std::size_t n = t.order.size();
    bool moved = false;
    auto reversible = [&](std::size_t k) { return rev_[t.order[k]][std::size_t(t.variant[k])] >= 0; };
    for (std::size_t i = 0; i < n; ++i)
      // t[i..j] can be reversed if every stop in it can; a reversed stop can be again
      for (std::size_t j = i + 1; j < n && reversible(i) && reversible(j); ++j) {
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

  /// Moves a run of 1 to 3 stops elsewhere in the tour (forwards or backwards)
  /// when that shortens it. First improvement; true if some move was made.
  bool or_opt(Open_tour& t) const {
    bool moved = false;
    for (std::size_t L = 1; L <= 3; ++L)
      for (std::size_t s = 0; s + L <= t.order.size(); ++s)
        if (or_move(t, s, L)) moved = true;
    t.length = length(t);
    return moved;
  }

  /// Tries every place for the run t[s..s+L-1], kept or reversed; makes the best
  /// move if it shortens the tour.
  bool or_move(Open_tour& t, std::size_t s, std::size_t L) const {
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

  const std::vector<Tour_stop>& stops_;
  std::optional<Vec3d> start_;
  std::vector<std::array<int, 4>> rev_;
};

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_OPEN_TOUR_H
