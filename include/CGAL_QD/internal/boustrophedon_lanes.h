// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_BOUSTROPHEDON_LANES_H
#define CGAL_QD_INTERNAL_BOUSTROPHEDON_LANES_H

// The lanes of the boustrophedon cells (sweep frame): where they are across the
// sweep and which pieces of each keep the clearance.
//
// Lanes sit on one lattice x = x_min + c + s·k for the whole domain, so that lanes of
// neighbouring cells continue each other's spacing, plus lanes at the ends of the
// cells that the clearance (not the sweep line) ends. A lane's pieces are the parts of
// the line inside its cell at distance at least the lane clearance from the whole
// boundary, computed exactly as the complement of the stadiums round the boundary
// edges. With the headland pass the lane clearance is c + δ (the headland sweeps
// everything nearer), held off by δ·n_x less where an edge is slanted against the
// lanes (n_x: the edge normal's part along the sweep), so that the sliver between
// two lane ends there is the headland's too.

#include <CGAL_QD/internal/boustrophedon_decomposition.h>
#include <CGAL_QD/internal/boustrophedon_routing.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// How the lanes are laid out.
struct Bcd_lane_rule {
  double delta = 0;      ///< tool radius
  double clearance = 0;  ///< what the path keeps from the boundary
  double spacing = 0;    ///< between neighbouring lanes
  bool headland = true;  ///< a headland pass sweeps the band within c + δ of the boundary
  double end_margin = 0.05;  ///< the end lanes sit δ(1 − end_margin) from the clearance end
  /// How near the lanes come to the boundary (where they are placed across the
  /// sweep): the headland sweeps everything within c + δ of it, so with one the lanes
  /// need to come only that close (less overlap, same coverage).
  double lane_clearance() const { return headland ? clearance + delta : clearance; }
};

class Bcd_lanes {
public:
  /// `g`: the rings of `d` with their edge grid (reach at least the lane clearance).
  Bcd_lanes(const Bcd_geometry& g, const Bcd_decomposition& d, const Bcd_lane_rule& rule)
    : g_(g), d_(d), r_(rule), lane_clearance_(rule.lane_clearance()) {
    // A lane that ends on an edge slanted against it (normal n, n_x its part along
    // the sweep) leaves, between its end and the next lane's, a sliver that the
    // headland (which sweeps up to c + δ from the edge) misses unless the lane runs
    // δ·n_x deeper: so each edge holds the lanes off by c + δ(1 − n_x − margin).
    for (const Seg3d& e : g_.edges()) {
      const double dx = e.b[0] - e.a[0], dy = e.b[1] - e.a[1], l = std::hypot(dx, dy);
      const double nx = l > 0 ? std::abs(dy) / l : 1;
      edge_clearance_.push_back(r_.headland ? r_.clearance + r_.delta * std::max(0.0, 1 - nx - r_.end_margin)
                                            : r_.clearance);
    }
  }

  /// The pieces [y0, y1] of the line x = X inside cell `k` at distance ≥ the lane
  /// clearance from the boundary: each edge's own (`edge_clearance_`), or with
  /// `uniform` the largest, c_l (where the lanes are placed across the sweep).
  std::vector<std::pair<double, double>> pieces(std::size_t k, double X, bool uniform = false) const {
    const auto [y0, y1] = d_.span(k, X);
    std::vector<std::pair<double, double>> out;
    if (!(y1 > y0)) return out;
    const Seg3d line{Vec3d{X, y0, 0}, Vec3d{X, y1, 0}};
    std::vector<std::pair<double, double>> blocked;
    g_.grid().candidates(line, 0.0, cand_);
    for (std::uint32_t id : cand_) {
      double lo, hi;
      const double r = (uniform ? lane_clearance_ : edge_clearance_[id]) - 0.5 * Bcd_geometry::tol(r_.clearance);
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

  /// Lane abscissae in cell k: the global lattice inside the cell's feasible
  /// x-intervals, plus the ends of those intervals where the clearance limits them.
  std::vector<double> positions(std::size_t k) const {
    const Bcd_decomposition::Cell& c = d_.cells()[k];
    std::vector<double> xs;
    const double w = c.x_close - c.x_open;
    if (!(w > 0)) return xs;
    auto feasible = [&](double X) { return !pieces(k, X, true).empty(); };
    const int steps = std::max(16, int(std::ceil(w / (r_.delta / 8))));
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
    const double x0 = g_.box()[0] + r_.clearance;
    for (const auto& [a, b] : iv) {
      std::vector<double> here;
      for (double k0 = std::ceil((a - x0) / r_.spacing); x0 + k0 * r_.spacing <= b; k0 += 1) {
        const double X = x0 + k0 * r_.spacing;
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

  /// A cheap stand-in for the path at this sweep direction (no routing): lane length
  /// plus one spacing per lane end (the turns), and two turns per lane piece.
  std::pair<double, std::size_t> estimate() const {
    double length = 0;
    std::size_t n = 0;
    for (std::size_t k = 0; k < d_.cells().size(); ++k)
      for (double X : positions(k))
        for (const auto& [a, b] : pieces(k, X)) {
          length += b - a + r_.spacing;
          ++n;
        }
    return {length, 2 * n};
  }

private:
  /// The lanes at the ends [a, b] of a feasible interval where the clearance (not
  /// the sweep line: there the next cell's lattice lanes go on) ends it. Without the
  /// headland, a lane at the very end lets the tool reach the boundary. With it, the
  /// headland sweeps up to the end, and a lane within δ(1 − margin) of it closes the
  /// strip the lattice leaves there (the donut's east side, 98.9 % before).
  void add_end_lanes(bool clear_left, bool clear_right, double a, double b, std::vector<double>& here) const {
    if (!r_.headland) {
      if (clear_left) here.push_back(a);
      if (clear_right) here.push_back(b);
      if (here.empty()) here.push_back(0.5 * (a + b));
      return;
    }
    const double side = r_.delta * (1 - r_.end_margin);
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

  const Bcd_geometry& g_;
  const Bcd_decomposition& d_;
  Bcd_lane_rule r_;
  double lane_clearance_;
  std::vector<double> edge_clearance_;  // per edge of g_: how near the lanes come
  mutable std::vector<std::uint32_t> cand_;
};

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_BOUSTROPHEDON_LANES_H
