// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_LANES_H
#define CGAL_QD_INTERNAL_LANES_H

// Lanes and transversals of the cells: leaves of the horizontal foliation (level sets
// of h = Im xi) traced through a point, gradient lines of h across a cell, the gap
// between two lanes, and the runs of a lane that keep the clearance.

#include <CGAL_QD/cells.h>
#include <CGAL_QD/critical_graph.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/internal/level_set_tracer.h>
#include <CGAL_QD/internal/mesh_arrays.h>
#include <CGAL_QD/internal/path_routing.h>
#include <CGAL_QD/internal/segment_proximity.h>
#include <CGAL_QD/natural_coordinates.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#ifndef DBGW
#define DBGW(x)
#endif

namespace CGAL_QD {
namespace internal {

struct Surface_point {
  int face = -1;
  Vec3 p = Vec3::Zero();
};

/// A lane: a polyline on the surface, each point with a face that contains it.
struct Lane {
  std::vector<Vec3> points;
  std::vector<int> faces;
  bool closed = false;
  /// Lanes of the spacing search: per point, whether it keeps the clearance. Only those
  /// points need the neighbouring lanes (the perimeter pass sweeps the band inside the
  /// clearance); empty: every point counts.
  std::vector<char> clear;
  /// Re xi along the lane, 0 where it crosses its guide (sub-strip spacing only; empty
  /// otherwise): Re xi is constant along the guide, so the values of one guide's lanes
  /// agree and a window of them cuts every lane along the same vertical leaf.
  std::vector<double> abscissa;
  /// Horizontal lanes of the spacing search on planar domains: the lane's level of
  /// Im xi, and per point the sides (bit 1: increasing Im xi, bit 2: decreasing) on
  /// which the perimeter pass, not a lane, is the point's neighbour. Empty: no such
  /// points.
  double level = 0;
  std::vector<signed char> boundary_side;
  double length() const {
    double l = 0;
    for (std::size_t i = 1; i < points.size(); ++i) l += (points[i] - points[i - 1]).norm();
    return l;
  }
};

inline double h_at_point(const Mesh_arrays& A, const Natural_coordinates& N, int f, const Vec3& p) {
  return N.h_at(f, 0) + A.gradient(f, N.h_face(f)).dot(p - A.position[A.corner[f][0]]);
}

/// Largest distance from the points (and segment midpoints) of a to the polyline b,
/// capped at `cap` (anything farther reports `cap`).
/// Distances to one lane's polyline, capped at `cap` (anything farther reports
/// `cap`). The grid is built once, so the lane can be compared with many candidates
/// (the spacing search compares the previous lane with every trial).
class Lane_distance {
public:
  Lane_distance() = default;
  Lane_distance(const Lane& b, double cap) : cap_(cap) {
    if (b.points.size() < 2) return;
    std::array<double, 6> box = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
    for (std::size_t i = 0; i + 1 < b.points.size(); ++i) {
      const Vec3& p = b.points[i];
      const Vec3& q = b.points[i + 1];
      segs_.push_back({{p.x(), p.y(), p.z()}, {q.x(), q.y(), q.z()}});
    }
    for (const Vec3& p : b.points)
      for (int k = 0; k < 3; ++k) { box[k] = std::min(box[k], p[k]); box[k + 3] = std::max(box[k + 3], p[k]); }
    // points outside the lane's box grown by cap are farther than cap: not registered
    grid_ = Segment_grid(segs_, cap, cap, box);
  }
  double operator()(const Vec3& p) const {
    double best = cap_ * cap_;
    const Vec3d q = {p.x(), p.y(), p.z()};
    grid_.for_each_candidate(q, [&](std::uint32_t id) { best = std::min(best, sq_dist_point_segment(q, segs_[id])); });
    return std::sqrt(best);
  }
  /// Largest distance from the points (and segment midpoints) of a to this lane; only
  /// a's points that keep the clearance count when `a.clear` says which do, and not
  /// those whose neighbour towards this lane (on the side `toward` of increasing, +1,
  /// or decreasing, -1, Im xi) is the perimeter pass.
  double farthest(const Lane& a, int toward = 0) const {
    if (segs_.empty() || a.points.empty()) return cap_;
    const bool sides = toward != 0 && a.boundary_side.size() == a.points.size();
    auto counts = [&](std::size_t i) {
      return (a.clear.empty() || a.clear[i]) && !(sides && (a.boundary_side[i] & (toward > 0 ? 1 : 2)));
    };
    double worst = 0;
    for (std::size_t i = 0; i < a.points.size(); ++i) {
      if (!counts(i)) continue;
      worst = std::max(worst, (*this)(a.points[i]));
      if (i + 1 < a.points.size() && counts(i + 1))
        worst = std::max(worst, (*this)(0.5 * (a.points[i] + a.points[i + 1])));
      if (worst >= cap_) break;
    }
    return worst;
  }

private:
  double cap_ = 0;
  std::vector<Seg3d> segs_;
  Segment_grid grid_;
};

/// The gap between two lanes: the largest distance from a point of either to the
/// other, capped at `cap`. `db` and `da` are the lanes' distances (same cap).
inline double lane_gap(const Lane& a, const Lane_distance& da, const Lane& b, const Lane_distance& db) {
  const int a_to_b = b.level > a.level ? 1 : b.level < a.level ? -1 : 0;
  return std::max(db.farthest(a, a_to_b), da.farthest(b, -a_to_b));
}

/// Gradient line of h across one cell: the polyline, the face of each segment, and
/// which zero bounds each end (-1: a boundary loop or nothing).
struct Transversal {
  std::vector<Vec3> points;
  std::vector<int> faces; ///< faces[i] holds the segment points[i] -> points[i+1]
  std::vector<double> s;  ///< arc length at each point
  bool closed = false;
  int zero_at_start = -1, zero_at_end = -1;

  double length() const { return s.empty() ? 0 : s.back(); }
  Surface_point at(double t) const {
    std::size_t i = std::upper_bound(s.begin(), s.end(), t) - s.begin();
    i = std::min(std::max<std::size_t>(i, 1), s.size() - 1) - 1;
    const double w = s[i + 1] > s[i] ? (t - s[i]) / (s[i + 1] - s[i]) : 0;
    return {faces[i], points[i] + std::clamp(w, 0.0, 1.0) * (points[i + 1] - points[i])};
  }
};

class Lane_builder {
public:
  template <class Mesh>
  explicit Lane_builder(const Surface_decomposition<Mesh>& S)
      : A_(S.arrays()), N_(S.coordinates), D_(S.cells), G_(S.critical),
        no_zero_(A_.num_vertices(), 0), tracer_(A_, N_, no_zero_) {
    tracer_.snap_to_zeros = false;
  }

  const Mesh_arrays& arrays() const { return A_; }

  /// Re xi along an open lane (a leaf), continued along the lane from the point
  /// nearest to `origin`, where it is 0, in the sheet of the coordinates there; empty
  /// when the lane is not monotone in Re xi (not a leaf) or leaves the mesh.
  ///
  /// Across a cut the coordinates jump, xi -> +-xi + c. The constant does not matter
  /// (only increments are summed), the sign does: where the gradients of Re xi on the
  /// two sides are opposite, the increments beyond the cut change sign. So a lane that
  /// crosses cuts gets the abscissa of the analytic continuation, which is what the
  /// sub-strips compare across the lanes of a strip (before, such lanes had none, and
  /// a strip with one of them was never split: every big strip of a holed domain).
  std::vector<double> abscissa(const Lane& lane, const Vec3& origin) const {
    const std::size_t n = lane.points.size();
    if (n < 2 || lane.closed) return {};
    std::vector<double> r(n, 0.0);
    std::vector<double> sheet(n, 1.0);  // the sign of Re xi at point i against the first point's sheet
    double forward = 0, backward = 0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const int f = lane.faces[i], g = lane.faces[i + 1];
      if (f < 0 || g < 0) return {};
      const Vec3 gf = A_.gradient(f, r_face(f)), gg = A_.gradient(g, r_face(g));
      const double flip = f != g && cut_between(f, g) && gf.dot(gg) < 0 ? -1.0 : 1.0;
      const double d = sheet[i] * 0.5 * (gf + flip * gg).dot(lane.points[i + 1] - lane.points[i]);
      r[i + 1] = r[i] + d;
      sheet[i + 1] = sheet[i] * flip;
      (d < 0 ? backward : forward) += std::abs(d);
    }
    if (std::min(forward, backward) > 1e-3 * (forward + backward)) return {};
    std::size_t best = 0;
    double best_d2 = 1e300, best_t = 0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const Vec3 e = lane.points[i + 1] - lane.points[i];
      const double t = e.squaredNorm() > 0 ? std::clamp(e.dot(origin - lane.points[i]) / e.squaredNorm(), 0.0, 1.0) : 0;
      const double d2 = (lane.points[i] + t * e - origin).squaredNorm();
      if (d2 < best_d2) { best_d2 = d2; best = i; best_t = t; }
    }
    const double r0 = r[best] + best_t * (r[best + 1] - r[best]);
    for (double& x : r) x = sheet[best] * (x - r0);
    return r;
  }

  /// The leaf through p (in face f), traced both ways.
  Lane leaf_through(const Surface_point& sp) const {
    Lane lane;
    const double L = h_at_point(A_, N_, sp.face, sp.p);
    std::vector<int> exits;
    for (int j = 0; j < 3; ++j)
      if (Level_set_tracer::above(N_.h_at(sp.face, j), L) != Level_set_tracer::above(N_.h_at(sp.face, (j + 1) % 3), L))
        exits.push_back(j);
    if (exits.size() != 2) return lane;
    Leaf fwd, bwd;
    for (int k = 0; k < 2; ++k) {
      Leaf& leaf = k == 0 ? fwd : bwd;
      const int j = exits[k];
      const double t = tracer_.crossing(sp.face, j, L);
      leaf.points.push_back(tracer_.point_on_edge(sp.face, j, t));
      tracer_.continue_leaf(leaf, sp.face, j, t, L);
      if (k == 0 && leaf.end == Leaf_end::closed) break;
    }
    auto faces_of = [](const Leaf& leaf, int first) {
      std::vector<int> f{first};
      for (const auto& s : leaf.segments) f.push_back(s.face);
      f.resize(leaf.points.size(), f.back());
      return f;
    };
    if (fwd.end == Leaf_end::closed) {
      lane.points = fwd.points;
      lane.faces = faces_of(fwd, sp.face);
      lane.closed = true;
      return lane;
    }
    std::vector<int> ff = faces_of(fwd, sp.face), fb = faces_of(bwd, sp.face);
    for (std::size_t i = bwd.points.size(); i-- > 0;) { lane.points.push_back(bwd.points[i]); lane.faces.push_back(fb[i]); }
    lane.points.insert(lane.points.end(), fwd.points.begin(), fwd.points.end());
    lane.faces.insert(lane.faces.end(), ff.begin(), ff.end());
    return lane;
  }

  /// A transversal of `cell`: the gradient line through the centroid of one of its
  /// larger pieces, preferring a closed one or one that joins two different zeros
  /// (the two sides of a strip), then one with a zero at one end only, then the
  /// longest. A few starts are tried because a line started near a cut can fold back.
  /// A line with one end on the boundary stops short of that side: the leaf through
  /// its end is not the side, and the band between them got no lanes but the safety
  /// net's (the three-hole donut on a slightly coarser mesh: 1.66 -> 2.14 times the
  /// lower bound, when the longest such line was taken over one joining the zeros).
  Transversal transversal(int cell) const {
    const Cell& c = D_.cells[cell];
    std::vector<int> order = c.pieces;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return D_.pieces[a].area > D_.pieces[b].area; });
    Transversal best;
    int best_rank = -1;
    const std::size_t tries = std::min<std::size_t>(order.size(), 6);
    for (std::size_t i = 0; i < tries; ++i) {
      const Face_piece& piece = D_.pieces[order[i * (order.size() / tries)]];
      Transversal T = transversal_through(cell, piece.face, piece.centroid());
      const bool differ = T.zero_at_start != T.zero_at_end;
      const int rank = T.closed || (differ && T.zero_at_start >= 0 && T.zero_at_end >= 0) ? 2 : differ ? 1 : 0;
      if (rank > best_rank || (rank == best_rank && T.length() > best.length())) { best = std::move(T); best_rank = rank; }
    }
    return best;
  }

  /// The gradient line of h through `start` (in `face`), both ways, while in `cell`.
  Transversal transversal_through(int cell, int face, const Vec3& start) const {
    Transversal up = walk(cell, face, start, +1);
    Transversal T;
    if (up.closed) {
      T = up;
    } else {
      Transversal down = walk(cell, face, start, -1);
      for (std::size_t i = down.points.size(); i-- > 1;) {
        T.points.push_back(down.points[i]);
        T.faces.push_back(down.faces[i - 1]);
      }
      T.points.insert(T.points.end(), up.points.begin(), up.points.end());
      T.faces.insert(T.faces.end(), up.faces.begin(), up.faces.end());
      T.zero_at_start = down.zero_at_end;
      T.zero_at_end = up.zero_at_end;
    }
    T.s.assign(1, 0.0);
    for (std::size_t i = 1; i < T.points.size(); ++i) T.s.push_back(T.s.back() + (T.points[i] - T.points[i - 1]).norm());
    return T;
  }

private:
  std::array<double, 3> r_face(int f) const { return {N_.r_at(f, 0), N_.r_at(f, 1), N_.r_at(f, 2)}; }

public:
  /// Im xi at p in face f, and its gradient there.
  double level_at(int f, const Vec3& p) const { return h_at_point(A_, N_, f, p); }
  Vec3 level_gradient(int f) const { return A_.gradient(f, N_.h_face(f)); }

private:

  /// Whether faces f and g meet across a cut of the coordinates: a shared vertex has
  /// different wedges in them.
  bool cut_between(int f, int g) const {
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        if (A_.corner[f][a] == A_.corner[g][b] && N_.wedge[f][a] != N_.wedge[g][b]) return true;
    return false;
  }

  /// Which zero owns the chord of face f nearest to level L.
  int chord_zero(int f, double L) const {
    int best = -1;
    double bd = 1e300;
    for (const auto& [level, traj] : D_.chord_owner[f])
      if (std::abs(level - L) < bd) { bd = std::abs(level - L); best = G_.trajectories[traj].zero; }
    return best;
  }

  /// Follows sign * grad h from p while it stays in `cell`.
  Transversal walk(int cell, int f, Vec3 p, int sign) const {
    Transversal T;
    T.points.push_back(p);
    const int f0 = f;
    int prev_edge = -1;
    double travelled = 0;
    const std::size_t bound = 4 * std::size_t(A_.num_faces()) + 100;
    for (std::size_t step = 0; step < bound; ++step) {
      const Vec3 g = A_.gradient(f, N_.h_face(f));
      if (!(g.norm() > 0)) { DBGW("zero grad"); break; }
      const Vec3 d = sign * g / g.norm();
      // exit of the ray p + s d from the triangle, in the face frame
      const Complex P = A_.in_frame(f, p - A_.position[A_.corner[f][0]]), Dd = A_.in_frame(f, d);
      auto cross = [](Complex a, Complex b) { return a.real() * b.imag() - a.imag() * b.real(); };
      double best_s = 1e300;
      int best_j = -1;
      for (int j = 0; j < 3; ++j) {
        if (j == prev_edge) continue;
        const Complex a = A_.in_frame(f, A_.position[A_.corner[f][j]] - A_.position[A_.corner[f][0]]);
        const Complex e = A_.in_frame(f, A_.edge_vector(f, j));
        const double den = cross(Dd, e);
        if (std::abs(den) < 1e-300) continue;
        const double s = cross(a - P, e) / den, u = cross(a - P, Dd) / den;
        if (s > 1e-14 && u >= -1e-9 && u <= 1 + 1e-9 && s < best_s) { best_s = s; best_j = j; }
      }
      if (best_j < 0) { DBGW("no exit"); break; }
      // stop inside the face where the level leaves the current piece
      const double hp = h_at_point(A_, N_, f, p);
      const int pc = D_.piece_at(f, hp);
      if (pc < 0 || D_.pieces[pc].cell != cell) { DBGW("piece " << pc); break; }
      const double hq = hp + sign * g.norm() * best_s;
      const double bound_level = sign > 0 ? D_.pieces[pc].hi : D_.pieces[pc].lo;
      if ((sign > 0 && hq > bound_level) || (sign < 0 && hq < bound_level)) {
        const double s_stop = std::abs(bound_level - hp) / g.norm();
        T.points.push_back(p + s_stop * d);
        T.faces.push_back(f);
        T.zero_at_end = chord_zero(f, bound_level);
        return T;
      }
      const Vec3 q = p + best_s * d;
      T.points.push_back(q);
      T.faces.push_back(f);
      const int nb = A_.neighbor[f][best_j];
      if (nb < 0) { DBGW("boundary"); return T; } // reached the boundary
      const int jj = A_.neighbor_edge[f][best_j];
      // the piece on the other side must still be this cell
      const double hn = h_at_point(A_, N_, nb, q);
      const int pn = D_.piece_at(nb, hn);
      if (pn < 0 || D_.pieces[pn].cell != cell) {
        T.zero_at_end = chord_zero(nb, hn);
        return T;
      }
      // keep moving away from the crossed edge (the sign of grad h flips across a cut)
      const Vec3 gn = A_.gradient(nb, N_.h_face(nb));
      const Vec3 inward = A_.normal[nb].cross(A_.edge_vector(nb, jj)); // faces are CCW: interior on the left
      sign = gn.dot(inward) >= 0 ? +1 : -1;
      f = nb;
      prev_edge = jj;
      p = q;
      travelled += best_s;
      // back in the start face after a long way: once round a cylinder
      if (f == f0 && travelled > 20 * A_.mean_edge_length) { T.closed = true; return T; }
    }
    return T;
  }

  const Mesh_arrays& A_;
  const Natural_coordinates& N_;
  const Cell_decomposition& D_;
  const Critical_graph& G_;
  std::vector<char> no_zero_;
  Level_set_tracer tracer_;
};

/// A gradient line of h used as a lane (vertical lanes, along Re xi = const). Where
/// the line folds back on itself (at a cut of the natural coordinates, where the sign
/// of grad h flips) it is split, and the longest fold-free part is kept, so that no
/// lane runs over itself.
inline Lane as_lane(const Transversal& T) {
  Lane l;
  if (T.points.size() < 2 || T.faces.empty()) return l;
  std::size_t best_a = 0, best_b = 0, a = 0;
  double best_len = -1, len = 0;
  for (std::size_t i = 1; i < T.points.size(); ++i) {
    len += (T.points[i] - T.points[i - 1]).norm();
    const bool last = i + 1 == T.points.size();
    const bool fold = !last && (T.points[i] - T.points[i - 1]).dot(T.points[i + 1] - T.points[i]) <
                                   -0.5 * (T.points[i] - T.points[i - 1]).norm() * (T.points[i + 1] - T.points[i]).norm();
    if (fold || last) {
      if (len > best_len) { best_len = len; best_a = a; best_b = i; }
      a = i;
      len = 0;
    }
  }
  for (std::size_t i = best_a; i <= best_b; ++i) {
    l.points.push_back(T.points[i]);
    l.faces.push_back(T.faces[std::min(i, T.faces.size() - 1)]);
  }
  l.closed = T.closed && best_a == 0 && best_b + 1 == T.points.size();
  return l;
}

/// A leaf used as the guide of vertical lanes: the face of each of its segments (the
/// one of the two end faces that holds the segment's midpoint).
inline Transversal as_guide(const Mesh_arrays& A, const Lane& leaf) {
  Transversal T;
  T.points = leaf.points;
  T.closed = leaf.closed;
  T.s.assign(1, 0.0);
  for (std::size_t i = 0; i + 1 < leaf.points.size(); ++i) {
    const Vec3 mid = 0.5 * (leaf.points[i] + leaf.points[i + 1]);
    T.faces.push_back(point_in_face(A, leaf.faces[i], mid) ? leaf.faces[i] : leaf.faces[i + 1]);
    T.s.push_back(T.s.back() + (leaf.points[i + 1] - leaf.points[i]).norm());
  }
  return T;
}

/// The runs of a lane that keep the clearance `c` from the boundary, in order along
/// the lane, each cut where the lane crosses the clearance (so it ends on a clearance
/// curve). A closed lane that keeps it everywhere stays one closed run; one that dips
/// below it is opened at a dip and cut like an open lane.
///
/// With islands (`free_face` maps the lane's faces into the free space, -1 inside an
/// island) the distance counts as negative inside an island, so the lane is cut where
/// it comes within c of the island from outside, and the runs' faces are those of the
/// free space.
inline std::vector<Lane> trim_to_clearance(const Lane& lane, const Boundary_distance& dist, double c,
                                           const std::vector<int>* free_face = nullptr) {
  if (lane.points.empty()) return {};
  if (dist.empty()) return {lane};
  Lane L = lane;
  std::vector<double> d(L.points.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    d[i] = dist(L.points[i]);
    if (free_face && (*free_face)[L.faces[i]] < 0) d[i] = -d[i];
  }
  const std::size_t lowest = std::min_element(d.begin(), d.end()) - d.begin();
  if (L.closed) {
    if (d[lowest] >= c) return {L};
    std::rotate(L.points.begin(), L.points.begin() + lowest, L.points.end());
    std::rotate(L.faces.begin(), L.faces.begin() + lowest, L.faces.end());
    std::rotate(d.begin(), d.begin() + lowest, d.end());
    L.points.push_back(L.points.front());
    L.faces.push_back(L.faces.front());
    d.push_back(d.front());
    L.closed = false;
  }
  auto crossing = [&](std::size_t in, std::size_t outside) {
    const double w = (c - d[outside]) / (d[in] - d[outside]);
    return Vec3(L.points[outside] + std::clamp(w, 0.0, 1.0) * (L.points[in] - L.points[outside]));
  };
  std::vector<Lane> runs;
  for (std::size_t a = 0; a < d.size();) {
    while (a < d.size() && d[a] < c) ++a;
    std::size_t b = a;
    while (b < d.size() && d[b] >= c) ++b;
    if (b > a) {
      Lane run;
      if (a > 0) { run.points.push_back(crossing(a, a - 1)); run.faces.push_back(L.faces[a - 1]); }
      for (std::size_t i = a; i < b; ++i) { run.points.push_back(L.points[i]); run.faces.push_back(L.faces[i]); }
      if (b < d.size()) { run.points.push_back(crossing(b - 1, b)); run.faces.push_back(L.faces[b - 1]); }
      if (run.points.size() >= 2 && run.length() > 0) runs.push_back(std::move(run));
    }
    a = b;
  }
  if (free_face)
    for (Lane& run : runs) {
      // the inner points keep the clearance, so they lie in free faces; a cut point
      // may carry the island face of its outer neighbour: take its inner neighbour's
      const std::size_t n = run.faces.size();
      for (std::size_t i = 0; i < n; ++i) {
        int g = (*free_face)[run.faces[i]];
        if (g < 0) g = (*free_face)[run.faces[i == 0 ? std::min<std::size_t>(1, n - 1) : i - 1]];
        run.faces[i] = g;
      }
    }
  return runs;
}

/// What shorten_run_ends() cut off: per end (0: the first, 1: the last), the
/// polyline dropped (empty: that end was kept).
struct Run_end_cuts {
  std::array<std::vector<Vec3>, 2> dropped;
  bool any() const { return !dropped[0].empty() || !dropped[1].empty(); }
};

/// Cuts the ends of an open run back to where it comes within `level` of the
/// boundary (a run of trim_to_clearance() ends at the clearance), each end (those of
/// `ends` that are true) only if the part cut off is at most `max_cut` long: a run
/// that meets the boundary at a shallow angle, or runs along it, keeps its end.
inline Run_end_cuts shorten_run_ends(Lane& run, const Boundary_distance& dist, double level, double max_cut,
                                     std::array<bool, 2> ends = {true, true}) {
  Run_end_cuts cuts;
  if (run.closed || run.points.size() < 2 || dist.empty()) return cuts;
  auto cut_front = [&](std::vector<Vec3>& dropped) {
    double d_prev = dist(run.points[0]), s = 0;
    if (d_prev >= level) return;
    for (std::size_t i = 1; i < run.points.size() && s <= max_cut; ++i) {
      const double di = dist(run.points[i]), seg = (run.points[i] - run.points[i - 1]).norm();
      if (di >= level) {
        const double w = std::clamp((level - d_prev) / (di - d_prev), 0.0, 1.0);
        if (s + w * seg > max_cut) return;
        const Vec3 x = run.points[i - 1] + w * (run.points[i] - run.points[i - 1]);
        dropped.assign(run.points.begin(), run.points.begin() + std::ptrdiff_t(i));
        dropped.push_back(x);
        run.points.erase(run.points.begin(), run.points.begin() + std::ptrdiff_t(i - 1));
        run.faces.erase(run.faces.begin(), run.faces.begin() + std::ptrdiff_t(i - 1));
        run.points[0] = x; // on the segment whose first point's face it keeps
        return;
      }
      s += seg;
      d_prev = di;
    }
  };
  auto flip = [&]() {
    std::reverse(run.points.begin(), run.points.end());
    std::reverse(run.faces.begin(), run.faces.end());
  };
  if (ends[0]) cut_front(cuts.dropped[0]);
  flip();
  if (ends[1]) cut_front(cuts.dropped[1]);
  flip();
  return cuts;
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_LANES_H
