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
// and small they are close. Where they are not (a join across a notch of the field is
// driven round it, three times its straight length), `solve_with_moves` learns the
// driven length of the moves the tour takes and searches again.

#include <CGAL_QD/internal/segment_proximity.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <unordered_set>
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
  /// Where a stop is not entered from another stop: the tour's start.
  static constexpr std::size_t from_start = std::numeric_limits<std::size_t>::max();

  /// `start`: where the robot is (none: the tour may begin anywhere).
  Open_tour_solver(const std::vector<Tour_stop>& stops, std::optional<Vec3d> start) : stops_(stops) {
    // every distinct point (the start, the entries and exits) gets a number, by which
    // the moves whose length is known (`solve_with_moves`) are looked up
    std::map<std::array<double, 3>, int> number;
    auto id = [&](const Vec3d& p) {
      const auto it = number.emplace(std::array<double, 3>{p[0], p[1], p[2]}, int(points_.size()));
      if (it.second) points_.push_back(p);
      return it.first->second;
    };
    if (start) start_ = id(*start);
    entry_.assign(stops_.size(), {-1, -1, -1, -1});
    exit_.assign(stops_.size(), {-1, -1, -1, -1});
    for (std::size_t c = 0; c < stops_.size(); ++c)
      for (std::size_t v = 0; v < 4; ++v)
        if (stops_[c].valid[v]) { entry_[c][v] = id(stops_[c].entry[v]); exit_[c][v] = id(stops_[c].exit[v]); }
    longer_.resize(points_.size());
    // the variant that drives a stop backwards: entry and exit swapped (a
    // boustrophedon sweep reversed is the sweep from the other side)
    rev_.assign(stops_.size(), {-1, -1, -1, -1});
    for (std::size_t c = 0; c < stops_.size(); ++c)
      for (std::size_t v = 0; v < 4; ++v)
        for (std::size_t w = 0; w < 4 && stops_[c].valid[v]; ++w)
          if (stops_[c].valid[w] && entry_[c][w] == exit_[c][v] && exit_[c][w] == entry_[c][v]) rev_[c][v] = int(w);
  }

  /// Greedy, then 2-opt and Or-opt until no move shortens the tour, the variants
  /// re-chosen after every round: at most `max_rounds` rounds, and at most
  /// `max_work` move evaluations (a round costs about 6.5 n^2 of them; the runs of a
  /// big cell swept once are a thousand stops).
  Open_tour solve(std::size_t max_rounds = 50, double max_work = 5e7) {
    Open_tour t = greedy();
    improve(t, max_rounds, max_work);
    return t;
  }

  /// The local search of `solve` from the tour t; the move evaluations it took.
  double improve(Open_tour& t, std::size_t max_rounds = 50, double max_work = 5e7) const {
    if (t.order.size() < 2) return 0;
    choose_variants(t);
    const double n = double(t.order.size()), per_round = 6.5 * n * n;
    double spent = 0;
    for (std::size_t round = 0; round < max_rounds && spent < max_work; ++round) {
      const bool a = two_opt(t);
      const bool b = or_opt(t);
      choose_variants(t);
      spent += per_round;
      if (!a && !b) break;
    }
    return spent;
  }

  /// A tour whose moves are driven as `move_length(from_stop, from_variant, to_stop,
  /// to_variant)` says (from_stop `from_start`: the move from the start), a length at
  /// least the straight line's: a move round an obstacle or along the boundary is
  /// longer. Asking it of every pair of stops would be a route search per pair, so it
  /// is asked of the moves of the tour found, the lengths learnt, and the tour
  /// improved again with them, until its moves are all known (`settle`). A join
  /// learnt long makes better an order that no single move reaches (the runs beyond
  /// a notch driven the other way round), so the settled tour is then kicked (a
  /// double bridge: three cuts, the middle pieces swapped) and settled again, up to
  /// `max_kicks` times while the kicks' local searches stay within `max_kick_work`
  /// move evaluations (a tour of 70 runs takes all 30, one of 450 a few), the
  /// better kept; the kicks are drawn from a
  /// fixed sequence, so the answer is the same on every run. The tour kept is the
  /// shortest whose every move was asked; its `length` is the driven one. Moves are
  /// taken as long either way. The search starts from t (`solve`'s tour, or an order
  /// known to be good).
  template <class Move_length>
  Open_tour solve_with_moves(Open_tour t, Move_length&& move_length, std::size_t max_kicks = 30,
                             double max_kick_work = 2e7) {
    const std::size_t n = t.order.size();
    double spent = 0;
    Open_tour best = settle(std::move(t), move_length, spent);
    spent = 0;
    std::uint64_t state = 0x9E3779B97F4A7C15ull;
    auto draw = [&](std::size_t below) {  // (a fixed LCG: std's distributions differ between libraries)
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      return std::size_t((state >> 33) % below);
    };
    const double per_round = 6.5 * double(n) * double(n);
    for (std::size_t kick = 0; kick < max_kicks && n >= 4 && spent + 3 * per_round <= max_kick_work; ++kick) {
      // cuts 1 <= a < b < c <= n: [0, a) [b, c) [a, b) [c, n)
      std::array<std::size_t, 3> cut{};
      do {
        for (std::size_t& x : cut) x = 1 + draw(n);
        std::sort(cut.begin(), cut.end());
      } while (cut[0] == cut[1] || cut[1] == cut[2]);
      Open_tour k = best;
      std::rotate(k.order.begin() + std::ptrdiff_t(cut[0]), k.order.begin() + std::ptrdiff_t(cut[1]),
                  k.order.begin() + std::ptrdiff_t(cut[2]));
      std::rotate(k.variant.begin() + std::ptrdiff_t(cut[0]), k.variant.begin() + std::ptrdiff_t(cut[1]),
                  k.variant.begin() + std::ptrdiff_t(cut[2]));
      k = settle(std::move(k), move_length, spent);
      if (k.length < best.length - 1e-9 * (1 + best.length)) best = std::move(k);
    }
    return best;
  }

  /// Length of the tour (the move from `start` included): straight moves, and those
  /// `solve_with_moves` learnt as they are driven.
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
      for (std::size_t w = 0; w < 4; ++w) {
        if (!stops_[j].valid[w]) continue;
        if (start_ >= 0) best = std::min(best, straight(start_, entry_[j][w]));
        for (std::size_t i = 0; i < stops_.size(); ++i)
          for (std::size_t u = 0; u < 4 && i != j; ++u)
            if (stops_[i].valid[u]) best = std::min(best, straight(exit_[i][u], entry_[j][w]));
      }
      if (!std::isfinite(best)) continue;  // a lone stop without a start
      lb += best;
      largest = std::max(largest, best);
    }
    return start_ >= 0 ? lb : lb - largest;
  }

private:
  /// Local search from t with the moves known, the moves of the tour found asked,
  /// again until they are all known (at most 8 times, and while the searches take
  /// fewer than 5e7 move evaluations, `solve`'s bound): the shortest tour whose moves
  /// were all asked, its length the driven one. The evaluations are added to `spent`.
  template <class Move_length>
  Open_tour settle(Open_tour t, Move_length& move_length, double& spent) {
    Open_tour best;
    best.length = std::numeric_limits<double>::infinity();
    double here = 0;
    for (std::size_t repair = 0;; ++repair) {
      here += improve(t);
      const bool learnt = learn_moves(t, move_length);
      t.length = length(t);
      if (t.length < best.length) best = t;
      if (!learnt || repair == 8 || here >= 5e7) break;
    }
    spent += here;
    return best;
  }

  /// Asks the moves of t not yet known; true if there were any.
  template <class Move_length>
  bool learn_moves(const Open_tour& t, Move_length& move_length) {
    bool learnt = false;
    for (std::size_t i = 0; i < t.order.size(); ++i) {
      const int a = i > 0 ? exit(t, i - 1) : start_;
      const int b = entry(t, i);
      if (a < 0 || a == b || known(a, b)) continue;
      const double driven = i > 0 ? move_length(t.order[i - 1], t.variant[i - 1], t.order[i], t.variant[i])
                                  : move_length(from_start, 0, t.order[i], t.variant[i]);
      asked_.insert(pair_key(a, b));
      learnt = true;
      if (!(driven > straight(a, b) * (1 + 1e-9))) continue;  // (NaN: taken as straight)
      longer_[std::size_t(a)].push_back({b, driven});
      longer_[std::size_t(b)].push_back({a, driven});
    }
    return learnt;
  }

  double straight(int a, int b) const { return norm3(sub3(points_[std::size_t(a)], points_[std::size_t(b)])); }
  std::uint64_t pair_key(int a, int b) const {
    return std::uint64_t(std::min(a, b)) * points_.size() + std::uint64_t(std::max(a, b));
  }
  bool known(int a, int b) const { return asked_.count(pair_key(a, b)) > 0; }
  /// The move a -> b: as learnt if it is driven longer than straight, else straight.
  /// (Only the moves round something or along a curved boundary are longer, so the
  /// lookup is nearly always an empty list or a short one.)
  double d(int a, int b) const {
    for (const auto& k : longer_[std::size_t(a)])
      if (k.first == b) return k.second;
    return straight(a, b);
  }
  int entry(const Open_tour& t, std::size_t i) const { return entry_[t.order[i]][std::size_t(t.variant[i])]; }
  int exit(const Open_tour& t, std::size_t i) const { return exit_[t.order[i]][std::size_t(t.variant[i])]; }
  /// The move into position i of the tour.
  double in_cost(const Open_tour& t, std::size_t i) const {
    if (i > 0) return d(exit(t, i - 1), entry(t, i));
    return start_ >= 0 ? d(start_, entry(t, 0)) : 0.0;
  }
  /// The move from a (-1: from nowhere, free) to b.
  double from(int a, int b) const { return a >= 0 ? d(a, b) : 0.0; }

  Open_tour greedy() const {
    Open_tour t;
    std::vector<char> used(stops_.size(), 0);
    int cur = start_;
    for (std::size_t it = 0; it < stops_.size(); ++it) {  // one stop placed per round
      double best = std::numeric_limits<double>::infinity();
      std::size_t bc = stops_.size();
      int bv = 0;
      for (std::size_t c = 0; c < stops_.size(); ++c)
        for (std::size_t v = 0; v < 4 && !used[c]; ++v) {
          if (!stops_[c].valid[v]) continue;
          const double x = from(cur, entry_[c][v]);
          if (x < best) { best = x; bc = c; bv = int(v); }
        }
      if (bc == stops_.size()) break;  // stops without a variant are left out
      used[bc] = 1;
      t.order.push_back(bc);
      t.variant.push_back(bv);
      cur = exit_[bc][std::size_t(bv)];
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
    std::vector<std::array<int, 4>> came(n, {0, 0, 0, 0});
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t c = t.order[i];
      for (std::size_t v = 0; v < 4; ++v) {
        if (!stops_[c].valid[v]) continue;
        if (i == 0) { f[0][v] = from(start_, entry_[c][v]); continue; }
        const std::size_t p = t.order[i - 1];
        for (std::size_t u = 0; u < 4; ++u) {
          if (!stops_[p].valid[u]) continue;
          const double x = f[i - 1][u] + d(exit_[p][u], entry_[c][v]);
          if (x < f[i][v]) { f[i][v] = x; came[i][v] = int(u); }
        }
      }
    }
    int v = int(std::min_element(f[n - 1].begin(), f[n - 1].end()) - f[n - 1].begin());
    for (std::size_t i = n; i-- > 0;) {
      t.variant[i] = v;
      v = came[i][std::size_t(v)];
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
        const int new_in = exit(t, j);   // the reversed segment starts where t[j] ended
        const int new_out = entry(t, i); // and ends where t[i] began
        double after = from(i > 0 ? exit(t, i - 1) : start_, new_in);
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
    auto pt_before = [&](std::size_t i) { return i > 0 ? exit(t, i - 1) : start_; };  // -1: nowhere
    const double removed =
        in_cost(t, s) + (e < n ? in_cost(t, e) : 0.0) - (e < n ? from(pt_before(s), entry(t, e)) : 0.0);
    const int run_in = entry(t, s), run_out = exit(t, e - 1);
    double best = 1e-9 * (1 + t.length);
    std::size_t best_p = n;
    bool best_rev = false;
    // insert before position p of the tour without the run (p in [0, n-L])
    for (std::size_t p = 0; p + L <= n; ++p) {
      if (p == s) continue;  // where it is
      const std::size_t q = p < s ? p : p + L;  // the position p in the full tour
      const int a = pt_before(q);
      const bool has_next = q < n;
      for (int r = 0; r < (can_rev ? 2 : 1); ++r) {
        const int in = r ? run_out : run_in;
        const int out = r ? run_in : run_out;
        const double old_edge = has_next ? from(a, entry(t, q)) : 0.0;
        const double added = from(a, in) + (has_next ? d(out, entry(t, q)) : 0.0) - old_edge;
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
  std::vector<Vec3d> points_;                   // the start, the entries and exits, each once
  int start_ = -1;                              // its number in points_, -1: none
  std::vector<std::array<int, 4>> entry_, exit_; // per stop and variant, numbers in points_ (-1: no variant)
  std::vector<std::array<int, 4>> rev_;
  std::unordered_set<std::uint64_t> asked_;                // the moves whose driven length was asked
  std::vector<std::vector<std::pair<int, double>>> longer_; // per point: the moves from it driven longer than straight
};

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_OPEN_TOUR_H
