// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_BOUSTROPHEDON_ROUTING_H
#define CGAL_QD_INTERNAL_BOUSTROPHEDON_ROUTING_H

// The moves of the boustrophedon planner between lanes, cells and components of the
// free space: clearance tests against the polygon's edges and shortest routes in a
// visibility graph whose nodes sit around the reflex corners of the domain (where
// shortest paths that keep a clearance bend).

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/internal/segment_proximity.h>

#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/enum.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <memory>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// The interval [lo, hi] of y where the point (X, y) is closer than r to segment e
/// (the stadium of e cut by the vertical line x = X; convex, so one interval). In
/// closed form: the lanes ask this for every edge near every lane, and the numeric
/// search of `near_interval` cost a tenth of the planning time.
inline bool bcd_stadium_on_vertical(double X, const Seg3d& e, double r, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  auto cap = [&](const Vec3d& p) {
    const double dx = X - p[0];
    if (!(std::abs(dx) < r)) return;
    const double h = std::sqrt(r * r - dx * dx);
    lo = std::min(lo, p[1] - h);
    hi = std::max(hi, p[1] + h);
  };
  cap(e.a);
  cap(e.b);
  const double ux = e.b[0] - e.a[0], uy = e.b[1] - e.a[1], L = std::hypot(ux, uy);
  if (L > 0) {
    // along the edge s(y) = s0 + uy·t in [0, L]; across it d(y) = d0 + ux·t in (−r, r); t = y − a_y
    const double cx = ux / L, cy = uy / L, px = X - e.a[0];
    double t_lo = -std::numeric_limits<double>::infinity(), t_hi = -t_lo;
    auto keep = [&](double f0, double k, double a, double b) {  // a <= f0 + k t <= b
      if (k == 0) {
        if (f0 < a || f0 > b) t_hi = -std::numeric_limits<double>::infinity();
        return;
      }
      const double x = (a - f0) / k, y = (b - f0) / k;
      t_lo = std::max(t_lo, std::min(x, y));
      t_hi = std::min(t_hi, std::max(x, y));
    };
    keep(px * cx, cy, 0, L);
    keep(-px * cy, cx, -r, r);
    if (t_lo < t_hi) {
      lo = std::min(lo, e.a[1] + t_lo);
      hi = std::max(hi, e.a[1] + t_hi);
    }
  }
  return lo < hi;
}

/// The polygon (outer ring counter-clockwise, holes clockwise, in the sweep frame)
/// and the distance tests every move is checked with.
class Bcd_geometry {
public:
  using P2 = Kernel::Point_2;

  Bcd_geometry() = default;
  /// `reach`: the largest clearance any test asks for (the grid lists the edges
  /// within it of a segment).
  Bcd_geometry(std::vector<std::vector<P2>> rings, double reach) : rings_(std::move(rings)) {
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
    cell_ = std::max({2 * reach, ext_ / 512});
    reach_ = reach;
    grid_ = Segment_grid(edges_, cell_, reach + 1e-9 * ext_, box);
  }

  const std::vector<std::vector<P2>>& rings() const { return rings_; }
  const std::vector<Seg3d>& edges() const { return edges_; }
  const Segment_grid& grid() const { return grid_; }
  const std::array<double, 6>& box() const { return box_; }
  double extent() const { return ext_; }
  const P2& pt(std::size_t r, std::size_t i) const { return rings_[r][i % rings_[r].size()]; }

  /// Rounding slack of the clearance tests (rotated or offset coordinates).
  static double tol(double c) { return 1e-10 * std::max(1.0, c); }

  /// Segment pq crosses no edge and stays at least c − tol(c) from every edge
  /// (c at most the `reach` of the constructor).
  ///
  /// Walked from p in pieces of one grid cell, each piece's edges tested against the
  /// whole segment, so that a long segment that an obstacle blocks stops there: the
  /// visibility graph asks mostly about such segments, and gathering (and sorting)
  /// all the edges along them first cost most of the planning time.
  bool segment_clear(const Vec3d& p, const Vec3d& q, double c) const {
    const Seg3d s{p, q};
    const double lim = c - tol(c);
    const double lim2 = lim > 0 ? lim * lim : 0;
    if (seen_.size() != edges_.size() || stamp_ == std::numeric_limits<std::uint32_t>::max()) {
      seen_.assign(edges_.size(), 0);
      stamp_ = 0;
    }
    ++stamp_;
    const double len = norm3(sub3(q, p));
    const std::size_t m = std::min<std::size_t>(1u << 20, std::max<std::size_t>(1, std::size_t(std::ceil(len / cell_))));
    for (std::size_t k = 0; k < m; ++k) {
      const Seg3d piece{lerp3(p, q, double(k) / double(m)), lerp3(p, q, double(k + 1) / double(m))};
      grid_.candidates(piece, 0.0, cand_);
      for (std::uint32_t id : cand_) {
        if (seen_[id] == stamp_) continue;
        seen_[id] = stamp_;
        const Seg3d& e = edges_[id];
        if (segments_cross_2(s, e)) return false;
        const double d2 = std::min({sq_dist_point_segment(s.a, e), sq_dist_point_segment(s.b, e),
                                    sq_dist_point_segment(e.a, s), sq_dist_point_segment(e.b, s)});
        if (d2 < lim2) return false;
      }
    }
    return true;
  }
  /// Distance from segment pq to the boundary, capped at `cap` (at most `reach`).
  double segment_distance(const Vec3d& p, const Vec3d& q, double cap) const {
    const Seg3d s{p, q};
    grid_.candidates(s, 0.0, cand_);
    double best = cap * cap;
    for (std::uint32_t id : cand_) {
      const Seg3d& e = edges_[id];
      if (segments_cross_2(s, e)) return 0;
      best = std::min({best, sq_dist_point_segment(s.a, e), sq_dist_point_segment(s.b, e),
                       sq_dist_point_segment(e.a, s), sq_dist_point_segment(e.b, s)});
    }
    return std::sqrt(best);
  }

  /// Length of the part of segment pq closer than c to the boundary (c at most
  /// `reach`): each edge's stadium cut in the frame where pq runs up the y axis.
  double length_within(const Vec3d& p, const Vec3d& q, double c) const {
    const double dx = q[0] - p[0], dy = q[1] - p[1], len = std::hypot(dx, dy);
    if (!(len > 0)) return 0;
    const double ux = dx / len, uy = dy / len;  // along pq; (uy, -ux) across it
    auto to_frame = [&](const Vec3d& v) {
      const double x = v[0] - p[0], y = v[1] - p[1];
      return Vec3d{x * uy - y * ux, x * ux + y * uy, 0};
    };
    grid_.candidates(Seg3d{p, q}, 0.0, cand_);
    std::vector<std::pair<double, double>> iv;
    for (std::uint32_t id : cand_) {
      double lo, hi;
      const Seg3d e{to_frame(edges_[id].a), to_frame(edges_[id].b)};
      if (bcd_stadium_on_vertical(0, e, c, lo, hi) && hi > 0 && lo < len)
        iv.emplace_back(std::max(lo, 0.0), std::min(hi, len));
    }
    std::sort(iv.begin(), iv.end());
    double total = 0, reach = 0;
    for (const auto& [a, b] : iv) {
      if (b > std::max(a, reach)) total += b - std::max(a, reach);
      reach = std::max(reach, b);
    }
    return total;
  }

  bool inside(const Vec3d& p) const {
    const P2 q(p[0], p[1]);
    if (CGAL::bounded_side_2(rings_[0].begin(), rings_[0].end(), q, Kernel()) != CGAL::ON_BOUNDED_SIDE) return false;
    for (std::size_t r = 1; r < rings_.size(); ++r)
      if (CGAL::bounded_side_2(rings_[r].begin(), rings_[r].end(), q, Kernel()) != CGAL::ON_UNBOUNDED_SIDE)
        return false;
    return true;
  }
  bool point_clear(const Vec3d& p, double c) const { return inside(p) && segment_clear(p, p, c); }

  /// The boundary point nearest p (through the grid within `reach` of p, over all
  /// edges beyond).
  Vec3d nearest_boundary_point(const Vec3d& p) const {
    grid_.candidates(Seg3d{p, p}, 0.0, cand_);
    Vec3d out = p;
    const double best = nearest_on(cand_, p, out);
    if (best <= reach_ * reach_) return out;
    all_.resize(edges_.size());
    std::iota(all_.begin(), all_.end(), 0u);
    nearest_on(all_, p, out);
    return out;
  }

  /// A closed loop of the mitred inward offset at c, pulled out onto the boundary
  /// of the true erosion (the points at distance c from the boundary).
  ///
  /// The mitred offset lies inside the eroded domain, but at a sharp reflex corner
  /// of the domain (the tip of a thin hole, a notch, the mouth of a neck) its
  /// corner sticks out far beyond the disk of radius c round that corner, so a
  /// headland on it never reaches the domain round the tip. Each point s of the
  /// loop farther than c from the boundary moves straight toward its nearest
  /// boundary point until it is c away: the distance is 1-Lipschitz, so every
  /// point of that move keeps the clearance. The loop is bisected (along the
  /// offset edge) wherever the chord between two moved points would cut into the
  /// clearance or pass more than 0.2 % of c from the true boundary (a cusp between
  /// two corner disks). Where 16 halvings do not do, the moves jump from one
  /// corner's disk to another's: a chord that keeps the clearance is bent out
  /// into the pocket by moving its own midpoints; one that does not goes back to
  /// the offset edge and out again along the two moves, which keep the clearance.
  std::vector<Vec3d> headland_loop(const std::vector<Vec3d>& loop, double c) const {
    const std::size_t n = loop.size();
    if (n < 3 || !(c > 0)) return loop;
    const double level = c * (1 + 1e-3); // a hair out, so that short chords of a corner's arc keep c
    // x moved along the ray from its nearest boundary point onto the level c: inward
    // (the move keeps the clearance: the distance is 1-Lipschitz) and, with
    // `outward`, also out of the clearance; x itself where that point is not clear
    auto onto_level = [&](const Vec3d& x, bool outward) {
      const Vec3d v = nearest_boundary_point(x);
      const Vec3d d = sub3(x, v);
      const double len = norm3(d);
      if (!(len > 0) || (!outward && !(len > level))) return x;
      const Vec3d y = {v[0] + d[0] * level / len, v[1] + d[1] * level / len, 0};
      return (len > level ? segment_clear(x, y, c) : point_clear(y, c)) ? y : x; // the nearest edge may lie beyond the grid's reach
    };
    auto moved = [&](const Vec3d& s) { return onto_level(s, false); };
    auto far_from_boundary = [&](const Vec3d& p) {
      return norm3(sub3(p, nearest_boundary_point(p))) > 1.002 * c;
    };
    std::vector<Vec3d> out;
    auto emit = [&](const Vec3d& x) {
      if (out.empty() || norm3(sub3(x, out.back())) > 1e-9 * c) out.push_back(x);
    };
    // a chord that keeps the clearance but spans a pocket of the erosion (where the
    // moves jump from one corner's disk to another's): bent out by moving its own
    // midpoints onto the level c (out along their nearest boundary point's ray when
    // a chord of a corner's arc cuts into the clearance); all or nothing
    std::vector<Vec3d> bent;
    std::function<bool(const Vec3d&, const Vec3d&, int)> bend = [&](const Vec3d& a, const Vec3d& b, int depth) {
      const Vec3d mid{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0};
      const bool clear = segment_clear(a, b, c);
      if (clear && !far_from_boundary(mid)) { bent.push_back(b); return true; }
      const Vec3d m = onto_level(mid, true);
      if (depth == 16 || m == mid) {
        if (clear) bent.push_back(b);
        return clear;
      }
      return bend(a, m, depth + 1) && bend(m, b, depth + 1);
    };
    auto pocket = [&](const Vec3d& a, const Vec3d& b) {
      bent.clear();
      if (bend(a, b, 0))
        for (const Vec3d& x : bent) emit(x);
      else
        emit(b);
    };
    // the points strictly after t0 up to t1 of edge pq, a and b their moved images
    std::function<void(const Vec3d&, const Vec3d&, double, double, const Vec3d&, const Vec3d&, int)> refine =
        [&](const Vec3d& p, const Vec3d& q, double t0, double t1, const Vec3d& a, const Vec3d& b, int depth) {
          const Vec3d mid{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0};
          const bool clear = segment_clear(a, b, c);
          if (clear && !far_from_boundary(mid)) { emit(b); return; }
          if (depth < 16) {
            const double tm = 0.5 * (t0 + t1);
            const Vec3d m = moved(lerp3(p, q, tm));
            refine(p, q, t0, tm, a, m, depth + 1);
            refine(p, q, tm, t1, m, b, depth + 1);
          } else if (clear)
            pocket(a, b);
          else { // back along the move, along the offset edge, out again
            emit(lerp3(p, q, t0));
            emit(lerp3(p, q, t1));
            emit(b);
          }
        };
    std::vector<Vec3d> image(n);
    for (std::size_t i = 0; i < n; ++i) image[i] = moved(loop[i]);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      refine(loop[i], loop[j], 0, 1, image[i], image[j], 0);
    }
    // the last point is the first again: a loop lists each vertex once
    std::rotate(out.rbegin(), out.rbegin() + 1, out.rend());
    return out;
  }

private:
  /// The squared distance from p to the nearest of the edges `ids`, and that point.
  double nearest_on(const std::vector<std::uint32_t>& ids, const Vec3d& p, Vec3d& out) const {
    double best = std::numeric_limits<double>::infinity();
    for (std::uint32_t id : ids) {
      const Seg3d& e = edges_[id];
      const Vec3d d = sub3(e.b, e.a);
      const double dd = dot3(d, d);
      const double t = dd > 0 ? std::clamp(dot3(sub3(p, e.a), d) / dd, 0.0, 1.0) : 0.0;
      const Vec3d q = lerp3(e.a, e.b, t);
      const double d2 = dot3(sub3(p, q), sub3(p, q));
      if (d2 < best) { best = d2; out = q; }
    }
    return best;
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

  std::vector<std::vector<P2>> rings_;
  std::vector<Seg3d> edges_;
  Segment_grid grid_;
  std::array<double, 6> box_{};
  double ext_ = 1, cell_ = 1, reach_ = 0;
  mutable std::vector<std::uint32_t> cand_;
  mutable std::vector<std::uint32_t> all_;   // every edge, for a nearest point beyond the reach
  mutable std::vector<std::uint32_t> seen_;  // stamp_ where an edge was tested for the current segment
  mutable std::uint32_t stamp_ = 0;
};

/// Shortest routes between two points that keep a clearance, in the visibility graph
/// of nodes at that clearance around the reflex corners (mitred, on the clearance
/// arc, and on both edge normals).
///
/// With a `relaxed` clearance below `clearance`, the router also finds routes through
/// necks narrower than twice the clearance: the part of a segment closer than the
/// clearance costs `penalty` times its length, so a route drops below the clearance
/// only where it must (the narrow passage) and keeps it elsewhere.
class Bcd_router {
public:
  Bcd_router(const Bcd_geometry& g, double clearance, double relaxed = -1, double penalty = 10)
    : g_(&g), c_(clearance), r_(relaxed < 0 ? clearance : relaxed), penalty_(penalty) {
    add_nodes(c_);
    if (r_ < c_) add_nodes(r_);
    vis_.assign(nodes_.size(), std::vector<signed char>(nodes_.size(), -1));
  }

  double clearance() const { return c_; }
  double relaxed_clearance() const { return r_; }

  /// Route from p to q (excluding p, including q); false if none keeps the relaxed
  /// clearance. `below` (if given) receives the length of the route's segments that
  /// keep only the relaxed clearance, `kept` their smallest distance to the boundary.
  bool route(const Vec3d& p, const Vec3d& q, std::vector<Vec3d>& out, double* below = nullptr,
             double* kept = nullptr) {
    out.clear();
    if (below) *below = 0;
    if (kept) *kept = c_;
    if (g_->segment_clear(p, q, c_)) { out.push_back(q); return true; }
    const std::size_t N = nodes_.size();
    // A* over the corner nodes plus N (= p) and N+1 (= q); every cost is at least
    // the length, so the distance to q is an admissible, consistent estimate
    auto pos = [&](std::size_t i) -> const Vec3d& { return i < N ? nodes_[i] : (i == N ? p : q); };
    std::vector<double> dist(N + 2, std::numeric_limits<double>::infinity());
    std::vector<std::size_t> from(N + 2, std::size_t(-1));
    std::vector<char> done(N + 2, 0), weak(N + 2, 0);  // weak: the edge into w keeps only r_
    using QE = std::pair<double, std::size_t>;
    std::priority_queue<QE, std::vector<QE>, std::greater<QE>> pq;
    auto est = [&](std::size_t w) { return norm3(sub3(pos(w), q)); };
    dist[N] = 0;
    pq.push({est(N), N});
    // 2: keeps c_; 1: keeps only r_; 0: blocked
    auto sees = [&](std::size_t a, std::size_t b) -> int {
      if (a < N && b < N) {
        signed char& v = vis_[std::min(a, b)][std::max(a, b)];
        if (v < 0) v = level(nodes_[a], nodes_[b]);
        return v;
      }
      return level(pos(a), pos(b));
    };
    // every node is settled once: the loop runs at most N + 2 times
    while (!pq.empty()) {
      const std::size_t u = pq.top().second;
      pq.pop();
      if (done[u]) continue;
      const double d = dist[u];
      done[u] = 1;
      if (u == N + 1) break;
      for (std::size_t w = 0; w < N + 2; ++w) {
        if (done[w] || w == N) continue;
        const double l = norm3(sub3(pos(u), pos(w)));
        if (d + l >= dist[w]) continue;
        const int s = sees(u, w);
        if (s == 0) continue;
        // a segment that keeps only the relaxed clearance pays the penalty on its
        // part closer than the clearance: on all of it, a long segment through a
        // short neck cost so much that the search explored nearly the whole domain
        const double cost = s == 2 ? l : l + (penalty_ - 1) * g_->length_within(pos(u), pos(w), c_);
        if (d + cost >= dist[w]) continue;
        dist[w] = d + cost;
        from[w] = u;
        weak[w] = s == 1;
        pq.push({dist[w] + est(w), w});
      }
    }
    if (!done[N + 1]) return false;
    for (std::size_t u = N + 1; u != N; u = from[u]) {
      out.push_back(pos(u));
      if (weak[u]) {
        if (below) *below += g_->length_within(pos(from[u]), pos(u), c_);
        if (kept) *kept = std::min(*kept, g_->segment_distance(pos(from[u]), pos(u), c_));
      }
    }
    std::reverse(out.begin(), out.end());
    return true;
  }

private:
  int level(const Vec3d& a, const Vec3d& b) const {
    if (g_->segment_clear(a, b, c_)) return 2;
    if (r_ < c_ && g_->segment_clear(a, b, r_)) return 1;
    return 0;
  }

  void add_nodes(double clearance) {
    const double c = clearance * (1 + 1e-9) + 2 * Bcd_geometry::tol(clearance);
    const auto& rings = g_->rings();
    for (std::size_t r = 0; r < rings.size(); ++r) {
      const std::size_t n = rings[r].size();
      for (std::size_t i = 0; i < n; ++i) {
        const Kernel::Point_2 &p = g_->pt(r, i + n - 1), &v = g_->pt(r, i), &q = g_->pt(r, i + 1);
        if (CGAL::orientation(p, v, q) != CGAL::RIGHT_TURN) continue;  // only reflex corners of the free space
        // inward normals of the two edges (interior on the left of each edge)
        auto normal = [](const Kernel::Point_2& a, const Kernel::Point_2& b) {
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
          if (g_->point_clear(x, clearance)) nodes_.push_back(x);
      }
    }
  }

  const Bcd_geometry* g_;
  double c_, r_, penalty_;
  std::vector<Vec3d> nodes_;
  std::vector<std::vector<signed char>> vis_;
};

/// Routes that keep the clearance where they can: the plain router first, then
/// routers whose relaxed clearance is a shrinking fraction of it, built when first
/// needed, so that a route through a neck narrower than twice the clearance keeps a
/// good part of it where the neck allows. Only two fractions: a search that fails
/// explores all the free space it can reach, and on sample_2.dat (δ = 1.5) each
/// level tried cost about five seconds.
class Bcd_passage_router {
public:
  Bcd_passage_router(const Bcd_geometry& g, double clearance) : g_(&g), c_(clearance), plain_(g, clearance) {}

  /// Keeping the clearance all the way (a normal transfer).
  bool route(const Vec3d& p, const Vec3d& q, std::vector<Vec3d>& out) { return plain_.route(p, q, out); }

  /// Through a neck: true with the route, the length of its part below the
  /// clearance and the least distance to the boundary it keeps; false if not even the smallest
  /// fraction leaves a way (the points are in different parts of the domain).
  bool passage(const Vec3d& p, const Vec3d& q, std::vector<Vec3d>& out, double& below, double& kept) {
    static constexpr double fractions[] = {0.25, 1e-3};
    for (std::size_t k = 0; k < std::size(fractions); ++k) {
      if (k >= relaxed_.size()) relaxed_.push_back(std::make_unique<Bcd_router>(*g_, c_, fractions[k] * c_));
      if (relaxed_[k]->route(p, q, out, &below, &kept)) return true;
    }
    return false;
  }

private:
  const Bcd_geometry* g_;
  double c_;
  Bcd_router plain_;
  std::vector<std::unique_ptr<Bcd_router>> relaxed_;
};

/// The routes of a `Bcd_passage_router` built in the input frame, asked in a sweep
/// frame rotated from it by (cos, sin): routes do not depend on the frame, so the
/// plans at every candidate direction share one router and its visibility cache
/// (on sample_2.dat, filling that cache was most of each plan's time).
class Bcd_frame_router {
public:
  Bcd_frame_router(Bcd_passage_router& r, double cos_a, double sin_a) : r_(&r), c_(cos_a), s_(sin_a) {}

  bool route(const Vec3d& p, const Vec3d& q, std::vector<Vec3d>& out) {
    const bool ok = r_->route(to_input(p), to_input(q), out);
    back(out, q);
    return ok;
  }
  bool passage(const Vec3d& p, const Vec3d& q, std::vector<Vec3d>& out, double& below, double& kept) {
    const bool ok = r_->passage(to_input(p), to_input(q), out, below, kept);
    back(out, q);
    return ok;
  }

private:
  Vec3d to_input(const Vec3d& v) const { return Vec3d{c_ * v[0] + s_ * v[1], -s_ * v[0] + c_ * v[1], 0}; }
  Vec3d to_sweep(const Vec3d& v) const { return Vec3d{c_ * v[0] - s_ * v[1], s_ * v[0] + c_ * v[1], 0}; }
  /// The route in the sweep frame, ending exactly at q (not at q rotated twice).
  void back(std::vector<Vec3d>& out, const Vec3d& q) const {
    for (Vec3d& v : out) v = to_sweep(v);
    if (!out.empty()) out.back() = q;
  }
  Bcd_passage_router* r_;
  double c_, s_;
};

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_BOUSTROPHEDON_ROUTING_H
