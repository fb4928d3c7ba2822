// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_CLEARANCE_CURVES_H
#define CGAL_QD_INTERNAL_CLEARANCE_CURVES_H

// The clearance level set {d = c} of the distance d to the boundary, as closed
// polylines on the mesh. The tool centre may go anywhere on the side d >= c, so these
// curves are where lanes end, where turns run and what the perimeter pass follows: a
// disk of radius delta = c centred on them sweeps the whole band between the boundary
// and the curve that any disk inside the domain can reach. Each curve point lies on a
// mesh edge (found by bisection with the exact distance, so d = c there up to the
// bisection tolerance) and consecutive points share a face, so the polylines are on
// the surface.

#include <CGAL_QD/internal/mesh_arrays.h>
#include <CGAL_QD/internal/path_routing.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL_QD {
namespace internal {

struct Clearance_curve {
  std::vector<Vec3> points; ///< closed polyline: segment i joins points[i] and points[i+1 mod n]
  std::vector<int> faces;   ///< faces[i] contains segment i
  std::vector<double> s;    ///< arc length at points[i]; s.back() (size n+1) is the length
  double length() const { return s.empty() ? 0 : s.back(); }
};

/// A point on a clearance curve: the curve, the segment holding it, its arc length.
struct Curve_location {
  int curve = -1;
  int segment = 0;
  double t = 0;
  Vec3 point = Vec3::Zero();
  double distance = 1e300; ///< from the query point
  int face = -1;           ///< face of the segment
};

class Clearance_curves {
public:
  Clearance_curves(const Mesh_arrays& A, const Boundary_distance& dist, double c) : A_(A) {
    if (dist.empty() || !(c > 0)) return;
    std::vector<double> dv(A.num_vertices());
    for (int v = 0; v < A.num_vertices(); ++v) dv[v] = dist(A.position[v]);
    auto free_vertex = [&](int v) { return dv[v] >= c; };
    const int ne = A.num_edges();
    std::vector<char> crossing(ne, 0), visited(ne, 0);
    std::vector<Vec3> point(ne);
    for (int e = 0; e < ne; ++e) {
      int a = A.edge_vertices[e][0], b = A.edge_vertices[e][1];
      if (free_vertex(a) == free_vertex(b)) continue;
      if (free_vertex(a)) std::swap(a, b); // a blocked, b free
      Vec3 lo = A.position[a], hi = A.position[b];
      for (int it = 0; it < 40; ++it) {
        const Vec3 mid = 0.5 * (lo + hi);
        (dist(mid) >= c ? hi : lo) = mid;
      }
      point[e] = hi; // the free end of the last bracket: d >= c
      crossing[e] = 1;
    }
    face_segments_.resize(A.num_faces());
    for (int e0 = 0; e0 < ne; ++e0) {
      if (!crossing[e0] || visited[e0]) continue;
      Clearance_curve C;
      int e = e0, f = A.edge_faces[e0][0] >= 0 ? A.edge_faces[e0][0] : A.edge_faces[e0][1];
      // each step crosses one face from one crossing edge to the other; a face has
      // exactly 0 or 2 of them, and every crossing edge is interior (the boundary has d = 0)
      for (int guard = 0; guard <= ne && f >= 0; ++guard) {
        visited[e] = 1;
        C.points.push_back(point[e]);
        C.faces.push_back(f);
        int next = -1;
        for (int j = 0; j < 3; ++j) {
          const int ej = A.edge_id[f][j];
          if (ej != e && crossing[ej]) next = ej;
        }
        if (next < 0 || next == e0) break;
        f = A.edge_faces[next][0] == f ? A.edge_faces[next][1] : A.edge_faces[next][0];
        e = next;
      }
      if (C.points.size() < 3) continue;
      refine(A, dist, c, C);
      C.s.assign(1, 0.0);
      for (std::size_t i = 0; i < C.points.size(); ++i)
        C.s.push_back(C.s.back() + (C.points[(i + 1) % C.points.size()] - C.points[i]).norm());
      for (std::size_t i = 0; i < C.faces.size(); ++i)
        face_segments_[C.faces[i]].push_back({int(curves_.size()), int(i)});
      curves_.push_back(std::move(C));
    }
  }

  const std::vector<Clearance_curve>& curves() const { return curves_; }
  std::size_t size() const { return curves_.size(); }
  bool empty() const { return curves_.empty(); }

  /// The nearest curve point to p among the segments in face f and in the faces
  /// sharing a vertex with it; distance 1e300 if there is none.
  Curve_location locate(int f, const Vec3& p) const {
    Curve_location best;
    if (f < 0 || curves_.empty()) return best;
    for (int k = 0; k < 3; ++k)
      for (int g : A_.vertex_faces[A_.corner[f][k]])
        for (const auto& [ci, i] : face_segments_[g]) consider(ci, i, p, best);
    return best;
  }

  /// The nearest point of curve `ci` to p (linear in the curve size).
  Curve_location nearest_on(int ci, const Vec3& p) const {
    Curve_location best;
    for (int i = 0; i < int(curves_[ci].points.size()); ++i) consider(ci, i, p, best);
    return best;
  }

  /// Length of the shorter way along the curve from a to b (same curve).
  double arc_length(const Curve_location& a, const Curve_location& b) const {
    const double L = curves_[a.curve].length(), fwd = std::fmod(b.t - a.t + 2 * L, L);
    return std::min(fwd, L - fwd);
  }

  /// The curve points strictly between a and b along the shorter way (same curve).
  /// Walked by arc length, not by segment index: a and b at one point where two
  /// segments meet carry different segments, and an index walk from one to the
  /// other went the whole way round (a second perimeter pass on nl_field_188).
  void arc(const Curve_location& a, const Curve_location& b, std::vector<Vec3>& out) const {
    out.clear();
    const Clearance_curve& C = curves_[a.curve];
    const int n = int(C.points.size());
    const double L = C.length(), fwd = std::fmod(b.t - a.t + 2 * L, L);
    if (fwd <= L - fwd) {
      double along = C.s[a.segment + 1] - a.t; // to the next curve point
      for (int k = 1; k <= n && along < fwd; ++k) {
        const int i = (a.segment + k) % n;
        out.push_back(C.points[i]);
        along += C.s[i + 1] - C.s[i];
      }
    } else {
      const double back = L - fwd;
      double along = a.t - C.s[a.segment]; // back to the segment's start
      for (int k = 0; k < n && along < back; ++k) {
        const int i = (a.segment - k + n) % n;
        out.push_back(C.points[i]);
        const int before = (i + n - 1) % n;
        along += C.s[before + 1] - C.s[before];
      }
    }
  }

  /// The whole curve from a round to a (a itself excluded at both ends).
  void loop(const Curve_location& a, std::vector<Vec3>& out) const {
    out.clear();
    const Clearance_curve& C = curves_[a.curve];
    const int n = int(C.points.size());
    for (int k = 1; k <= n; ++k) out.push_back(C.points[(a.segment + k) % n]);
  }

  Curve_location start_of(int ci) const {
    Curve_location l;
    l.curve = ci;
    l.point = curves_[ci].points[0];
    l.face = curves_[ci].faces[0];
    l.distance = 0;
    return l;
  }

private:
  // The chord between two points at distance c sags below c where the level set
  // bends (around a convex corner of an obstacle it is a circle of radius c). Chords
  // whose midpoint sags are split there, the midpoint moved in the plane of its face
  // away from the nearest boundary point onto the level set, until every chord keeps
  // c (1 - 1e-4) or the level set leaves the face.
  static void refine(const Mesh_arrays& A, const Boundary_distance& dist, double c, Clearance_curve& C) {
    std::vector<Vec3> pts;
    std::vector<int> faces;
    const std::size_t n = C.points.size();
    std::vector<std::pair<Vec3, int>> stack;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 a = C.points[i], b = C.points[(i + 1) % n];
      const int f = C.faces[i];
      pts.push_back(a);
      faces.push_back(f);
      // depth-first split of [a, b]; `stack` holds the pending right ends
      Vec3 left = a;
      stack.clear();
      stack.push_back({b, 0});
      while (!stack.empty()) {
        const auto [right, depth] = stack.back();
        Vec3 mid = 0.5 * (left + right), foot = Vec3::Zero();
        const double d = dist.nearest(mid, foot);
        if (depth >= 8 || d >= c * (1 - 1e-4) || !(d > 0)) {
          stack.pop_back();
          if (!stack.empty()) { pts.push_back(right); faces.push_back(f); }
          left = right;
          continue;
        }
        // move the midpoint in the face's plane, away from the boundary, onto d = c
        const Vec3& n = A.normal[f];
        Vec3 dir = mid - foot;
        dir -= n * n.dot(dir);
        double hi = (right - left).norm();
        bool found = dir.norm() > 0;
        if (found) {
          dir.normalize();
          while (hi > 1e-6 * (right - left).norm() && !point_in_face(A, f, mid + hi * dir)) hi *= 0.5;
          found = point_in_face(A, f, mid + hi * dir) && dist(mid + hi * dir) >= c;
        }
        if (!found) { // the level set leaves the face here (a fold): keep the chord
          stack.pop_back();
          if (!stack.empty()) { pts.push_back(right); faces.push_back(f); }
          left = right;
          continue;
        }
        double lo = 0;
        for (int it = 0; it < 30; ++it) {
          const double t = 0.5 * (lo + hi);
          (dist(mid + t * dir) >= c ? hi : lo) = t;
        }
        mid += hi * dir;
        stack.back().second = depth + 1;
        stack.push_back({mid, depth + 1});
      }
    }
    C.points = std::move(pts);
    C.faces = std::move(faces);
  }

  void consider(int ci, int i, const Vec3& p, Curve_location& best) const {
    const Clearance_curve& C = curves_[ci];
    const Vec3& a = C.points[i];
    const Vec3& b = C.points[(i + 1) % C.points.size()];
    const double l2 = (b - a).squaredNorm();
    const double w = l2 > 0 ? std::clamp((p - a).dot(b - a) / l2, 0.0, 1.0) : 0.0;
    const Vec3 q = a + w * (b - a);
    const double d = (p - q).norm();
    if (d < best.distance) {
      best.curve = ci;
      best.segment = i;
      best.t = C.s[i] + w * (C.s[i + 1] - C.s[i]);
      best.point = q;
      best.distance = d;
      best.face = C.faces[i];
    }
  }

  const Mesh_arrays& A_;
  std::vector<Clearance_curve> curves_;
  std::vector<std::vector<std::pair<int, int>>> face_segments_;
};

} // namespace internal
} // namespace CGAL_QD

#endif
