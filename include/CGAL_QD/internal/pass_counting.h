// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_PASS_COUNTING_H
#define CGAL_QD_INTERNAL_PASS_COUNTING_H

/// \file pass_counting.h
/// The two per-(segment, point) decisions the coverage measures are built on, shared
/// by the per-sample evaluation (each sample asks for its segments) and the sweep
/// (each segment visits its samples), so that both count the same passes.
///
/// A pass at p is a maximal connected stretch of the path within δ of p
/// (DESIGN.md §4). Along one segment the points within δ of p form one interval, so
/// two consecutive segments that are both within δ belong to the same pass exactly
/// when their shared vertex is within δ. This makes the count independent of how a
/// straight run is cut into segments, and lets the segments be visited in path order
/// with only the last segment within δ remembered per point.

#include <CGAL_QD/internal/segment_proximity.h>
#include <CGAL_QD/path.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// The segments of a path as doubles (z = 0 for the planar method), with the path
/// index of each so that "follows on the same robot's path" is one comparison.
struct Path_segments {
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  std::vector<Seg3d> segs;
  std::vector<std::size_t> index;

  Path_segments() = default;
  Path_segments(const Coverage_path& path, bool planar) {
    const auto P = [&](std::size_t i) {
      const Point_3& p = path.points[i];
      return Vec3d{p.x(), p.y(), planar ? 0.0 : p.z()};
    };
    for (std::size_t i = 0; i + 1 < path.points.size(); ++i)
      if (path.has_segment(i)) { segs.push_back({P(i), P(i + 1)}); index.push_back(i); }
  }

  std::uint32_t size() const { return std::uint32_t(segs.size()); }
  /// Segment `id` starts where segment `id − 1` ends (same robot, no gap).
  bool continues(std::uint32_t id) const { return id > 0 && index[id] == index[id - 1] + 1; }
  /// No segment continues segment `id`: its end is the end of a robot's path.
  bool robot_end(std::uint32_t id) const { return id + 1 == segs.size() || index[id + 1] != index[id] + 1; }
};

/// True if segment `id` joins the pass at `c` of segment `last` (the last segment
/// within δ of `c` so far, or `none`): they are consecutive and the shared vertex is
/// within δ (`r2` = δ²).
inline bool same_pass(const Path_segments& P, std::uint32_t last, std::uint32_t id, const Vec3d& c, double r2) {
  if (last == Path_segments::none || last + 1 != id || !P.continues(id)) return false;
  const Vec3d w = sub3(P.segs[id].a, c);
  return dot3(w, w) <= r2;
}

/// How many local extrema of the distance along segment `id` may cross δ within the
/// ball B(c, ρ), each changing the pass count there by one. The count is the number of components of {t : f(t) ≤ δ}, f(t) = |γ(t) − c|
/// along the path, and it changes only where a local extremum of f crosses δ: a
/// minimum (a component appears) or a maximum (a run splits, as on the inner side of
/// a corner). Moving the point by ≤ ρ moves f by ≤ ρ, so look for extrema of f within
/// ρ of δ. Per segment f is convex, so its extrema are the interior foot point
/// (minimum) and the start vertex where f goes up on both sides or down on both
/// sides (and the ends of a robot's path where f goes up). The caller only asks for
/// segments within δ + ρ of `c`, which include the previous one whenever its start
/// vertex is near δ. A refinement criterion: an occasional miss costs the accuracy
/// of one small sub-triangle, never the correctness of the count at a sample.
inline unsigned extrema_near(const Path_segments& P, std::uint32_t id, const Vec3d& c, double r, double rho) {
  auto near = [&](double f) { return std::abs(f - r) < rho; };
  const Seg3d& s = P.segs[id];
  const Vec3d d = sub3(s.b, s.a);
  const double dd = dot3(d, d);
  const Vec3d ca = sub3(s.a, c), cb = sub3(s.b, c);
  if (dd == 0) return near(norm3(ca)) ? 1 : 0;  // degenerate segment: a possible extremum
  unsigned n = 0;
  const double t = -dot3(ca, d) / dd;
  if (t > 0 && t < 1 && near(std::sqrt(sq_dist_point_segment(c, s)))) ++n;
  if (near(norm3(ca))) {
    const double fwd = dot3(ca, d);  // > 0: f grows leaving the vertex forwards
    if (P.continues(id)) {
      const Seg3d& p = P.segs[id - 1];
      const double back = -dot3(ca, sub3(p.b, p.a));  // > 0: f grows leaving backwards
      if ((fwd >= 0 && back >= 0) || (fwd <= 0 && back <= 0)) ++n;
    } else if (fwd >= 0) {
      ++n;  // start of a robot's path
    }
  }
  if (P.robot_end(id) && near(norm3(cb)) && -dot3(cb, d) >= 0) ++n;
  return n;
}

/// Whether every point of the triangle `t` is within δ (`r`) of the path, decided
/// exactly from `ids`, a superset of the segments within δ + ρ of its centroid (ρ its
/// radius about the centroid). The distance to one segment is convex, so a convex
/// polygon lies within δ of a segment exactly when its vertices do. The triangle is
/// covered if one segment covers it, or if a line cuts it into two parts each covered
/// by one segment; the line tried is the one through the points of two edges where
/// the nearer of two segments changes (between two neighbouring lanes: the middle
/// line of their gap), but any line would prove it. False when neither holds (three
/// passes meet there, or a point is not covered): the triangle is then refined or
/// counted uncertain.
///
/// Why: the 1-Lipschitz test |d(c) − δ| < ρ does not tell a piece on the middle line
/// of a gap a little narrower than 2δ (every gap of a guaranteed-spacing plan, at
/// 2δ(1 − m)) from one on the edge of the covered region; such pieces were split down
/// to the margin's size, 3.6 leaves per sample on a field of a square kilometre.
template <class Ids>
bool triangle_covered(const Path_segments& P, const std::array<Vec3d, 3>& t, double r, const Ids& ids) {
  const double r2 = r * r;
  auto d2 = [&](std::uint32_t id, const Vec3d& p) { return sq_dist_point_segment(p, P.segs[id]); };
  std::uint32_t nearest[3];
  for (int k = 0; k < 3; ++k) {
    double best = std::numeric_limits<double>::infinity();
    for (std::uint32_t id : ids) {
      const double d = d2(id, t[k]);
      if (d < best) { best = d; nearest[k] = id; }
    }
    if (!(best <= r2)) return false;
  }
  for (int k = 0; k < 3; ++k)
    if (d2(nearest[k], t[0]) <= r2 && d2(nearest[k], t[1]) <= r2 && d2(nearest[k], t[2]) <= r2) return true;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const std::uint32_t seg[2] = {nearest[i], nearest[j]};
      if (seg[0] == seg[1]) continue;
      int side[3];
      for (int k = 0; k < 3; ++k) side[k] = d2(seg[0], t[k]) <= d2(seg[1], t[k]) ? 0 : 1;
      // the point of edge (u, v), whose ends are on different sides, where the two
      // distances are equal (bisection: any point of the edge would do for the proof)
      Vec3d cut[2];
      int cuts = 0;
      for (int u = 0; u < 3; ++u) {
        const int v = (u + 1) % 3;
        if (side[u] == side[v]) continue;
        Vec3d lo = t[u], hi = t[v]; // lo on side[u]
        for (int it = 0; it < 16; ++it) {
          const Vec3d mid = lerp3(lo, hi, 0.5);
          ((d2(seg[0], mid) <= d2(seg[1], mid) ? 0 : 1) == side[u] ? lo : hi) = mid;
        }
        cut[cuts++] = lerp3(lo, hi, 0.5);
      }
      bool covered = cuts == 2;
      for (int part = 0; part < 2 && covered; ++part) {
        covered = d2(seg[part], cut[0]) <= r2 && d2(seg[part], cut[1]) <= r2;
        for (int k = 0; k < 3 && covered; ++k)
          if (side[k] == part) covered = d2(seg[part], t[k]) <= r2;
      }
      if (covered) return true;
    }
  return false;
}

/// Whether a sample is split, and how deep, at the edge of the covered region and at
/// the edge of the overlap. Coverage may change within a sample of radius ρ exactly
/// when its centroid's distance to the path is within ρ of δ (the distance is
/// 1-Lipschitz): `coverage_uncertain`. The count within a sample with `passes` at its
/// centroid and `extrema` extrema near δ (`extrema_near()`, summed over the segments)
/// lies in [passes − extrema, passes + extrema], and overlap may change only if that
/// interval straddles 2. Splitting only there, rather than wherever some pass begins
/// or ends, keeps the pieces ∝ the edges of the covered and overlap regions instead
/// of the edges of every pass (on a field with 74 % overlap: 4× fewer).
struct Refinement {
  int coverage_depth = 4, overlap_depth = 4;
  int max_depth() const { return std::max(coverage_depth, overlap_depth); }
  bool split(int level, bool coverage_uncertain, unsigned passes, unsigned extrema) const {
    if (level < coverage_depth && coverage_uncertain) return true;
    return level < overlap_depth && extrema > 0 && passes < 2 + extrema && passes + extrema >= 2;
  }
};

/// The leaf test of the error bound and of the coverage refinement.
inline bool coverage_uncertain(double distance, double r, double rho) { return std::abs(distance - r) < rho; }

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_PASS_COUNTING_H
