// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_PATH_ROUTING_H
#define CGAL_QD_INTERNAL_PATH_ROUTING_H

// Distances to the boundary and shortest routes on the mesh that keep a clearance.

#include <CGAL_QD/internal/mesh_arrays.h>
#include <CGAL_QD/internal/segment_proximity.h>

#include <algorithm>
#include <limits>
#include <queue>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// Euclidean (3D) distance to the border edges, exact below `reach` and reported as
/// `reach` beyond it. On a curved surface this is the chordal distance, a good
/// stand-in for the geodesic one while the clearance is small against the curvature
/// radius.
class Boundary_distance {
public:
  /// `A` must outlive the distance (its faces settle `at_least` and `above`).
  Boundary_distance(const Mesh_arrays& A, double reach) : reach_(reach), corners_(&A.corner), positions_(&A.position) {
    std::array<double, 6> box = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
    for (const Vec3& p : A.position)
      for (int k = 0; k < 3; ++k) { box[k] = std::min(box[k], p[k]); box[k + 3] = std::max(box[k + 3], p[k]); }
    for (int e = 0; e < A.num_edges(); ++e)
      if (A.edge_faces[e][0] < 0 || A.edge_faces[e][1] < 0) {
        const Vec3& a = A.position[A.edge_vertices[e][0]];
        const Vec3& b = A.position[A.edge_vertices[e][1]];
        segs_.push_back({{a.x(), a.y(), a.z()}, {b.x(), b.y(), b.z()}});
      }
    grid_ = Segment_grid(segs_, std::max(reach, 1e-12), reach, box);
    corner_distance_.resize(A.position.size());
    for (std::size_t v = 0; v < A.position.size(); ++v) corner_distance_[v] = (*this)(A.position[v]);
  }
  /// Whether the distance at p is proved at least d (d at most `reach`) without being
  /// computed: by the corners of `face` (a face that holds p, or -1), or by an empty
  /// grid cell at p (no border edge within `reach`: where the faces are coarse). False
  /// says nothing.
  bool surely_at_least(const Vec3& p, int face, double d) const {
    return d <= reach_ && ((face >= 0 && corner_bound(p, face) >= d) || grid_.empty_at({p.x(), p.y(), p.z()}));
  }
  /// Whether the distance at p (as `operator()` gives it) is at least d. The corners
  /// of `face` settle it first when they can: the distance is 1-Lipschitz, so it is
  /// at least d(v) - |p - v| for every corner v, wherever p is. The lane spacing asks
  /// this at every point of every traced leaf, and the grid query was a tenth of a
  /// field's plan.
  bool at_least(const Vec3& p, int face, double d) const {
    if (surely_at_least(p, face, d)) return true;
    return (*this)(p) >= d;
  }
  /// Whether the distance at p is above d, settled by the corners of `face` when they can.
  bool above(const Vec3& p, int face, double d) const {
    if (d < reach_ && corner_bound(p, face) > d) return true;
    return (*this)(p) > d;
  }
  /// Whether the short piece x -> y (within a face or two) keeps at least d, sampled
  /// at its quarter points and its end (x is known to keep it).
  bool keeps_along(const Vec3& x, const Vec3& y, double d) const {
    for (double t : {0.25, 0.5, 0.75, 1.0})
      if ((*this)(x + t * (y - x)) < d) return false;
    return true;
  }
  double operator()(const Vec3& p) const {
    double best = reach_ * reach_;
    const Vec3d q = {p.x(), p.y(), p.z()};
    grid_.for_each_candidate(q, [&](std::uint32_t id) { best = std::min(best, sq_dist_point_segment(q, segs_[id])); });
    return std::sqrt(best);
  }
  /// Distance (capped at `reach`) and, when below it, the nearest boundary point.
  double nearest(const Vec3& p, Vec3& foot) const {
    double best = reach_ * reach_;
    const Vec3d q = {p.x(), p.y(), p.z()};
    grid_.for_each_candidate(q, [&](std::uint32_t id) {
      const double d2 = sq_dist_point_segment(q, segs_[id]);
      if (d2 < best) {
        best = d2;
        const Seg3d& s = segs_[id];
        const Vec3 a(s.a[0], s.a[1], s.a[2]), b(s.b[0], s.b[1], s.b[2]);
        const double l2 = (b - a).squaredNorm();
        const double t = l2 > 0 ? std::clamp((p - a).dot(b - a) / l2, 0.0, 1.0) : 0.0;
        foot = a + t * (b - a);
      }
    });
    return std::sqrt(best);
  }
  double reach() const { return reach_; }
  bool empty() const { return segs_.empty(); }

private:
  double corner_bound(const Vec3& p, int face) const {
    double b = -1;
    for (int k = 0; k < 3; ++k) {
      const int v = (*corners_)[face][k];
      b = std::max(b, corner_distance_[v] - (p - (*positions_)[v]).norm());
    }
    return b;
  }

  double reach_;
  std::vector<Seg3d> segs_;
  Segment_grid grid_;
  const std::vector<std::array<int, 3>>* corners_;
  const std::vector<Vec3>* positions_;
  std::vector<double> corner_distance_; // per vertex
};

/// Shortest routes along mesh edges, through vertices at least `clearance` from the
/// boundary (the two end vertices excepted).
///
/// With `narrow_passages` every vertex and edge may be used, and an edge costs its
/// length times 1 + 20 (1 - d / clearance) where its midpoint is at d < clearance
/// from the boundary: the route through a neck narrower than twice the clearance
/// (where no route keeps it) runs along the neck's middle and leaves the clearance
/// only where it has to.
class Mesh_router {
public:
  Mesh_router(const Mesh_arrays& A, const Boundary_distance& dist, double clearance, bool narrow_passages = false)
      : A_(A) {
    allowed_.resize(A.num_vertices());
    for (int v = 0; v < A.num_vertices(); ++v) allowed_[v] = narrow_passages || dist(A.position[v]) >= clearance;
    adj_.resize(A.num_vertices());
    for (const auto& e : A.edge_vertices) {
      const Vec3 &a = A.position[e[0]], &b = A.position[e[1]];
      double cost = (b - a).norm();
      if (narrow_passages) {
        const double d = dist(0.5 * (a + b));
        if (d < clearance) cost *= 1 + 20 * (1 - d / clearance);
      } else if (allowed_[e[0]] && allowed_[e[1]] && dist(a) < clearance + (b - a).norm()) {
        // an edge between two vertices that keep the clearance may still dip below it
        // near a convex corner of the boundary; such edges are not used
        bool dips = false;
        for (double t : {0.25, 0.5, 0.75}) dips = dips || dist(a + t * (b - a)) < clearance;
        if (dips) continue;
      }
      adj_[e[0]].push_back({e[1], cost});
      adj_[e[1]].push_back({e[0], cost});
    }
    d_.assign(A.num_vertices(), std::numeric_limits<double>::infinity());
    pred_.assign(A.num_vertices(), -1);
  }

  /// Nearest corner of face f to p.
  int nearest_corner(int f, const Vec3& p) const {
    int best = A_.corner[f][0];
    for (int k = 1; k < 3; ++k)
      if ((A_.position[A_.corner[f][k]] - p).squaredNorm() < (A_.position[best] - p).squaredNorm()) best = A_.corner[f][k];
    return best;
  }

  /// Nearest corner of face f to p among those that keep the clearance, else the
  /// nearest such corner of the faces around f, else the nearest corner. From a point
  /// of f on the free side of the clearance curve the straight step to a corner of f
  /// that keeps it stays on that side.
  int nearest_allowed_corner(int f, const Vec3& p) const {
    int best = -1;
    for (int k = 0; k < 3; ++k) {
      const int v = A_.corner[f][k];
      if (allowed_[v] && (best < 0 || (A_.position[v] - p).squaredNorm() < (A_.position[best] - p).squaredNorm())) best = v;
    }
    if (best >= 0) return best;
    // none in f: the nearest allowed corner of the faces around f
    for (int k = 0; k < 3; ++k)
      for (int g : A_.vertex_faces[A_.corner[f][k]])
        for (int j = 0; j < 3; ++j) {
          const int v = A_.corner[g][j];
          if (allowed_[v] && (best < 0 || (A_.position[v] - p).squaredNorm() < (A_.position[best] - p).squaredNorm())) best = v;
        }
    return best >= 0 ? best : nearest_corner(f, p);
  }

  /// Vertex path from a to b (inclusive); empty if none. A* search: an edge costs at
  /// least its length, so the straight distance to b is a consistent estimate, and a
  /// route searches the faces near the straight line instead of a disk round a (the
  /// run orders ask for hundreds of routes, run_order.h).
  std::vector<int> route(int a, int b) {
    using Item = std::pair<double, int>;  // (distance from a + straight distance to b, vertex)
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
    for (int v : touched_) { d_[v] = std::numeric_limits<double>::infinity(); pred_[v] = -1; }
    touched_.clear();
    const Vec3 target = A_.position[b];
    auto to_go = [&](int v) { return (A_.position[v] - target).norm(); };
    d_[a] = 0;
    touched_.push_back(a);
    pq.push({to_go(a), a});
    while (!pq.empty()) {
      const auto [f, v] = pq.top();
      pq.pop();
      if (f > d_[v] + to_go(v)) continue;  // a stale entry
      if (v == b) break;
      for (const auto& [w, cost] : adj_[v]) {
        if (!allowed_[w] && w != b) continue;
        const double nd = d_[v] + cost;
        if (nd < d_[w]) {
          if (std::isinf(d_[w])) touched_.push_back(w);
          d_[w] = nd; pred_[w] = v; pq.push({nd + to_go(w), w});
        }
      }
    }
    std::vector<int> path;
    if (std::isinf(d_[b])) return path;
    for (int v = b; v >= 0; v = pred_[v]) { path.push_back(v); if (v == a) break; }
    std::reverse(path.begin(), path.end());
    return path;
  }

private:
  const Mesh_arrays& A_;
  std::vector<char> allowed_;
  std::vector<std::vector<std::pair<int, double>>> adj_; // neighbour, cost
  std::vector<double> d_;
  std::vector<int> pred_, touched_;
};

/// The face around f (f itself or one sharing a vertex with it) that holds p and the
/// start of the segment from p towards q, or -1.
inline int face_towards(const Mesh_arrays& A, int f, const Vec3& p, const Vec3& q) {
  const Vec3 ahead = p + 1e-7 * (q - p);
  if (point_in_face(A, f, p) && point_in_face(A, f, ahead)) return f;
  for (int k = 0; k < 3; ++k)
    for (int g : A.vertex_faces[A.corner[f][k]])
      if (point_in_face(A, g, p) && point_in_face(A, g, ahead)) return g;
  return -1;
}

/// Where the ray from P in direction D (both in the frame of face f, P relative to its
/// corner 0) leaves face f: the local edge, the ray parameter t (beyond t_after) and
/// the position u along the edge; edge -1 if none. `skip` is the edge it came in by.
struct Face_exit {
  int edge = -1;
  double t = 1e300, u = 0;
};
inline Face_exit face_exit(const Mesh_arrays& A, int f, Complex P, Complex D, int skip, double t_after) {
  auto cross = [](Complex a, Complex b) { return a.real() * b.imag() - a.imag() * b.real(); };
  const Vec3& o = A.position[A.corner[f][0]];
  Face_exit best;
  for (int j = 0; j < 3; ++j) {
    if (j == skip) continue;
    const Complex a = A.in_frame(f, A.position[A.corner[f][j]] - o), e = A.in_frame(f, A.edge_vector(f, j));
    const double den = cross(D, e);
    if (std::abs(den) < 1e-300) continue;
    const double t = cross(a - P, e) / den, u = cross(a - P, D) / den;
    if (t > t_after && u >= -1e-9 && u <= 1 + 1e-9 && t < best.t) best = {j, t, u};
  }
  return best;
}

/// Through a vertex: the face round vertex v, other than f, that holds the way ahead
/// (stepping edge to edge round the vertex would circle it without progress); -1 if none.
inline int face_ahead_at_vertex(const Mesh_arrays& A, int f, int v, const Vec3& ahead) {
  for (int g : A.vertex_faces[v])
    if (g != f && point_in_face(A, g, ahead)) return g;
  return -1;
}

/// Planar meshes: the points where the straight segment from p (in face f) to q
/// crosses mesh edges, appended to `out`; false if it leaves the mesh or does not
/// reach q within a bound. With them every point shares a face with the next.
/// `keep(a, b)` is asked of every piece a -> b between crossings as the walk goes;
/// false ends the walk (false), so that a segment that fails a test early (say the
/// clearance) is not walked to its end.
template <class Keep_piece>
bool walk_segment(const Mesh_arrays& A, int f, const Vec3& p, const Vec3& q, std::vector<Vec3>& out, Keep_piece&& keep) {
  f = face_towards(A, f, p, q);
  if (f < 0) return false;
  // The next crossing lies beyond t_now + t_min: past the start point itself, which may
  // sit on an edge or a vertex of the start face, and past a vertex just gone through.
  double t_now = 0, t_min = 1e-9;
  int entry = -1, stalled = 0;
  Vec3 last = p;
  for (int step = 0; step < A.num_faces() + 1; ++step) {
    if (point_in_face(A, f, q)) return keep(last, q);
    const Vec3& o = A.position[A.corner[f][0]];
    const Face_exit x_exit = face_exit(A, f, A.in_frame(f, p - o), A.in_frame(f, q - p), entry, t_now + t_min);
    if (x_exit.edge < 0 || x_exit.t > 1 + 1e-9) return false;
    const double best_t = x_exit.t, best_u = x_exit.u;
    const int best_j = x_exit.edge;
    // a crossing that makes no headway, many times over, goes round a vertex
    stalled = best_t - t_now < 1e-12 ? stalled + 1 : 0;
    if (stalled > 64) return false;
    const Vec3 x = p + best_t * (q - p);
    const bool at_vertex = best_u < 1e-7 || best_u > 1 - 1e-7;
    const int next = at_vertex ? face_ahead_at_vertex(A, f, A.corner[f][best_u < 0.5 ? best_j : (best_j + 1) % 3],
                                                      x + 1e-7 * (q - p))
                               : A.neighbor[f][best_j];
    if (next < 0) return false; // the segment leaves the mesh
    out.push_back(x);
    if (!keep(last, out.back())) return false;
    last = out.back();
    entry = at_vertex ? -1 : A.neighbor_edge[f][best_j];
    t_min = at_vertex ? 1e-9 : -1e-12;
    f = next;
    t_now = best_t;
  }
  return false;
}

/// Face f holds the point q of the surface: q projects into it and lies in its plane
/// (a point far across a curved surface can project into a face too).
inline bool surface_point_in_face(const Mesh_arrays& A, int f, const Vec3& q) {
  const Vec3& o = A.position[A.corner[f][0]];
  const double size = (A.position[A.corner[f][1]] - o).norm() + (A.position[A.corner[f][2]] - o).norm();
  return std::abs((q - o).dot(A.normal[f])) <= 1e-7 * size && point_in_face(A, f, q);
}

/// Curved surfaces: a short move from p (in face f) to the point q of face q_face,
/// walked face by face, each step aimed at q in the plane of its face; its points are
/// the edge crossings (on the edges, so on the surface), appended to `out`. Where the
/// surface is flat this is the straight segment. False if the walk leaves the mesh,
/// goes through a vertex no face round which leads on, or grows longer than 1.5 times
/// the chord (the surface bends too much between p and q for a short move). `keep` as
/// for `walk_segment`.
template <class Keep_piece>
bool walk_on_surface(const Mesh_arrays& A, int f, const Vec3& p, const Vec3& q, int q_face, std::vector<Vec3>& out,
                     Keep_piece&& keep) {
  if (f == q_face) return keep(p, q);
  f = face_towards(A, f, p, q); // a route's vertex: the face round it the move starts into
  if (f < 0) return false;
  const double bound = 1.5 * (q - p).norm();
  double walked = 0;
  int entry = -1;
  Vec3 x = p;
  for (int step = 0; step < A.num_faces() + 1; ++step) {
    if (f == q_face || surface_point_in_face(A, f, q)) return keep(x, q);
    const Vec3& o = A.position[A.corner[f][0]];
    const Face_exit x_exit = face_exit(A, f, A.in_frame(f, x - o), A.in_frame(f, q - x), entry, 1e-9);
    if (x_exit.edge < 0) return false;
    const int j = x_exit.edge;
    const Vec3 y = A.position[A.corner[f][j]] + std::clamp(x_exit.u, 0.0, 1.0) * A.edge_vector(f, j);
    const bool at_vertex = x_exit.u < 1e-7 || x_exit.u > 1 - 1e-7;
    const int next = at_vertex ? face_ahead_at_vertex(A, f, A.corner[f][x_exit.u < 0.5 ? j : (j + 1) % 3],
                                                      y + 1e-7 * (q - y))
                               : A.neighbor[f][j];
    walked += (y - x).norm();
    if (next < 0 || walked > bound) return false;
    out.push_back(y);
    if (!keep(x, y)) return false;
    x = y;
    entry = at_vertex ? -1 : A.neighbor_edge[f][j];
    f = next;
  }
  return false;
}

inline bool walk_segment(const Mesh_arrays& A, int f, const Vec3& p, const Vec3& q, std::vector<Vec3>& out) {
  return walk_segment(A, f, p, q, out, [](const Vec3&, const Vec3&) { return true; });
}

} // namespace internal
} // namespace CGAL_QD

#endif
