// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_COVERAGE_PATH_H
#define CGAL_QD_COVERAGE_PATH_H

/// \file coverage_path.h
/// Last stages: lanes in every cell and one continuous path (paper §IV-E, DESIGN.md
/// §1-3).
///
/// * Lanes are regular horizontal leaves (level sets of h = Im xi). In each cell they
///   start from points of a *transversal*, a gradient line of h across the cell from
///   one side to the other (or once around a cylinder), so they are ordered from side
///   to side and never cross.
/// * Spacing, guaranteed mode (default): each next lane is the farthest one along the
///   transversal whose largest distance to the previous lane is <= 2 delta (1 - margin);
///   the first and last lanes are within delta (1 - margin) of the cell's sides, which
///   the neighbouring cells cover from their side. Step mode (`step` > 0): lanes every
///   `step` of transversal length, for comparison with the paper's density step.
/// * Clearance: lanes are cut where they come closer than the clearance c to the
///   boundary and every part that keeps it is kept, so lanes end on the clearance
///   curves {d = c} (internal/clearance_curves.h). Distances are Euclidean (3D
///   chordal on surfaces).
/// * Tour: an Euler circuit of the doubled dual graph (euler_tour.h). A strip is crossed
///   twice: the first crossing takes lanes 1, 3, 5, ..., the second 2, 4, 6, ... from the
///   other side, so the union has the full density. Rings and cylinders are swept once,
///   as a spiral of closed lanes joined by short steps.
/// * Perimeter passes: the first time the path reaches a clearance curve it goes once
///   round it. With c = delta the disk then sweeps every point of the band between the
///   boundary and the curve that a disk inside the domain can reach, which the lanes'
///   ends and the turns (taking every other gap) do not.
/// * Turns and transfers: along the clearance curve when both ends are on the same one,
///   otherwise (or when that is the long way round) shortest routes along mesh edges
///   through vertices that keep the clearance. Every point of the path then shares a
///   face with the next one.

#include <CGAL_QD/cells.h>
#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/default_types.h>
#include <CGAL_QD/euler_tour.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/internal/clearance_curves.h>
#include <CGAL_QD/internal/free_space.h>
#include <CGAL_QD/internal/lane_density.h>
#include <CGAL_QD/internal/level_set_tracer.h>
#include <CGAL_QD/internal/path_routing.h>
#include <CGAL_QD/internal/segment_proximity.h>
#include <CGAL_QD/path.h>
#include <CGAL_QD/point_coverage.h>

#include <algorithm>
#include <iostream>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace CGAL_QD {

/// \brief Which trajectories the lanes of a strip follow.
enum class Lane_direction {
  automatic,  ///< per strip, whichever needs fewer lanes (so fewer turns) for the same spacing rule
  horizontal, ///< level sets of Im xi: boundary to boundary (the paper's)
  vertical    ///< level sets of Re xi: from one critical side to the other, along the boundary arcs
};

/// \brief How many lanes a strip gets where its leaves converge.
enum class Lane_density {
  need, ///< partial lanes: a lane is kept only where its neighbours leave a gap above the target (internal/lane_density.h)
  full  ///< whole leaves, boundary to boundary, at the largest gap (dense where leaves converge)
};

struct Coverage_options {
  double radius = 0;        ///< tool radius delta (required, > 0)
  double clearance = -1;    ///< distance kept from the boundary; negative: = radius
  double step = 0;          ///< > 0: lanes every `step` along the transversal (paper's epsilon mode)
  double margin = 0.05;     ///< guaranteed mode: lane gaps are <= 2 delta (1 - margin)
  std::size_t robots = 1;   ///< split the path into this many contiguous parts of nearly equal length
  std::size_t max_lanes = 200000; ///< bound on the total number of lanes
  Lane_direction lane_direction = Lane_direction::automatic; ///< strips only; rings and cylinders keep closed leaves
  Lane_density lane_density = Lane_density::need; ///< guaranteed mode, open lanes of planar domains; step mode and surfaces keep whole leaves
  /// Planar domains: obstacles that were meshed through (see `split_islands()`),
  /// each a simple polygon in the xy plane. The decomposition ignores them; the
  /// path goes round them: lanes are cut at their clearance curves, turns and
  /// transfers keep the clearance from them, and each gets a perimeter pass.
  std::vector<std::vector<Point_2>> islands;
};

struct Cell_plan {
  Cell_kind kind = Cell_kind::strip;
  std::size_t lanes = 0;
  double transversal_length = 0;
  bool closed_transversal = false;
  int extra_transversals = 0; ///< transversals added for parts of the cell the first one's lanes miss
  std::size_t partial_lanes = 0;  ///< lanes shortened or split by the need-based density
  double lane_length_kept = 1;    ///< kept / traced lane length (need-based density)
  bool vertical_lanes = false; ///< lanes along Re xi = const (else Im xi = const)
  int visits = 0;
};

struct Coverage_plan {
  Coverage_path path;
  std::vector<Cell_plan> cells;
  std::vector<Tour_step> tour;
  std::size_t lanes = 0;
  std::vector<std::string> warnings;
  std::string lane_direction; ///< "horizontal", "vertical" or "mixed" (per cell in `cells`)
  std::string spacing = "guaranteed";
  /// Per path point: which traversal of its strip the segment starting there belongs
  /// to (0 or 1, the two interlaced passes), or -1 for turns, transfers, perimeter
  /// passes and cells swept once. Same length as `path.points`.
  std::vector<int> segment_pass;
  /// Moves between parts of the free space that no route keeping the clearance joins
  /// (necks narrower than twice the clearance), and their total length: they go
  /// through the neck along its middle, inside the domain but closer than the
  /// clearance, tagged `Path_tag::passage`.
  std::size_t narrow_passages = 0;
  double narrow_passage_length = 0;
  /// The mesh the path runs in: the decomposed mesh without the faces inside the
  /// islands (the decomposed mesh itself when there are none). Pictures draw it.
  std::shared_ptr<const internal::Mesh_arrays> free_space;
};

#ifndef DBGW
#define DBGW(x)
#endif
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
inline double one_sided_gap(const Lane& a, const Lane& b, double cap) {
  if (b.points.size() < 2 || a.points.empty()) return cap;
  std::vector<Seg3d> segs;
  std::array<double, 6> box = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
  for (std::size_t i = 0; i + 1 < b.points.size(); ++i) {
    const Vec3& p = b.points[i];
    const Vec3& q = b.points[i + 1];
    segs.push_back({{p.x(), p.y(), p.z()}, {q.x(), q.y(), q.z()}});
  }
  for (const Vec3& p : a.points)
    for (int k = 0; k < 3; ++k) { box[k] = std::min(box[k], p[k]); box[k + 3] = std::max(box[k + 3], p[k]); }
  Segment_grid grid(segs, cap, cap, box);
  double worst = 0;
  auto probe = [&](const Vec3& p) {
    double best = cap * cap;
    const Vec3d q = {p.x(), p.y(), p.z()};
    grid.for_each_candidate(q, [&](std::uint32_t id) { best = std::min(best, sq_dist_point_segment(q, segs[id])); });
    worst = std::max(worst, std::sqrt(best));
  };
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    probe(a.points[i]);
    if (i + 1 < a.points.size()) probe(0.5 * (a.points[i] + a.points[i + 1]));
  }
  return worst;
}

inline double lane_gap(const Lane& a, const Lane& b, double cap) {
  return std::max(one_sided_gap(a, b, cap), one_sided_gap(b, a, cap));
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
  /// larger pieces, preferring one that joins two different sides (zeros), then the
  /// longest. A few starts are tried because a line started near a cut can fold back.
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
      const int rank = (T.closed || T.zero_at_start != T.zero_at_end) ? 1 : 0;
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

/// Heading changes of more than 45 degrees along the whole path (all robots).
inline std::size_t path_turns(const Coverage_path& path) {
  std::size_t turns = 0;
  for (std::size_t r = 0; r < path.robot_count(); ++r) {
    const auto [b, e] = path.robot_range(r);
    std::vector<Vec3d> pts;
    for (std::size_t i = b; i < e; ++i) pts.push_back({path.points[i].x(), path.points[i].y(), path.points[i].z()});
    turns += count_turns(pts, 45, 0, 1e-12);
  }
  return turns;
}

template <class TriangleMesh>
Coverage_plan plan_coverage_path_with(const Surface_decomposition<TriangleMesh>& S, const Coverage_options& opt,
                                      bool per_strip_choice);
} // namespace internal

/// \brief Plans one continuous coverage path (or `robots` paths) on a decomposed surface.
///
/// With `Lane_direction::automatic` each strip takes vertical lanes where they need
/// clearly fewer lanes (below 0.8 times the horizontal count); the result is kept only
/// if the whole path then has fewer turns than with horizontal lanes everywhere, so
/// planning costs about twice as much. `Coverage_plan::lane_direction` says which won.
template <class TriangleMesh>
Coverage_plan plan_coverage_path(const Surface_decomposition<TriangleMesh>& S, const Coverage_options& opt) {
  // the step mode reproduces the paper, whose lanes are horizontal
  if (opt.lane_direction != Lane_direction::automatic || opt.step > 0) {
    Coverage_options o = opt;
    if (opt.step > 0 && opt.lane_direction == Lane_direction::automatic) o.lane_direction = Lane_direction::horizontal;
    return internal::plan_coverage_path_with(S, o, false);
  }
  Coverage_options horizontal = opt;
  horizontal.lane_direction = Lane_direction::horizontal;
  Coverage_plan H = internal::plan_coverage_path_with(S, horizontal, false);
  Coverage_plan M = internal::plan_coverage_path_with(S, opt, true);
  if (M.lane_direction == "horizontal" || internal::path_turns(M.path) >= internal::path_turns(H.path)) return H;
  return M;
}

namespace internal {
template <class TriangleMesh>
Coverage_plan plan_coverage_path_with(const Surface_decomposition<TriangleMesh>& S, const Coverage_options& opt,
                                      bool per_strip_choice) {
  using namespace internal;
  if (!(opt.radius > 0) || !std::isfinite(opt.radius))
    throw invalid_argument("the tool radius must be a positive number (got " + std::to_string(opt.radius) + ")");
  if (opt.step < 0 || !std::isfinite(opt.step)) throw invalid_argument("the lane step must be >= 0");
  if (opt.robots < 1) throw invalid_argument("the number of robots must be at least 1");
  const Mesh_arrays& A = S.arrays();
  const double delta = opt.radius, c = opt.clearance < 0 ? delta : opt.clearance;
  double diag = 0;
  std::array<double, 6> box;
  {
    Vec3 lo = A.position[0], hi = A.position[0];
    for (const Vec3& p : A.position) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
    diag = (hi - lo).norm();
    box = {lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z()};
  }
  if (delta > 0.5 * diag) throw invalid_argument("the tool radius is larger than the domain");
  Coverage_plan plan;
  plan.spacing = opt.step > 0 ? "step" : "guaranteed";
  // Lanes are traced on the decomposed mesh A; the path runs in the free space P,
  // which is A without its islands (the same mesh when there are none).
  const Free_space free_space = make_free_space(S.mesh.arrays, opt.islands);
  const Mesh_arrays& P = *free_space.arrays;
  if (free_space.has_islands() && !S.topology.planar)
    throw invalid_argument("islands are planar polygons: they apply to planar domains only");
  plan.free_space = free_space.arrays;
  Boundary_distance dist(P, std::max(c, delta) * 2 + P.mean_edge_length);
  {
    // The clearance curves and the lane ends need edges of about delta / 2 near the
    // boundary; a graded mesh (mesh_polygon_domain's tool_radius) may be coarser inside.
    double sum = 0;
    std::size_t count = 0;
    for (const auto& e : P.edge_vertices) {
      const Vec3 &a = P.position[e[0]], &b = P.position[e[1]];
      if (!dist.empty() && std::min(dist(a), dist(b)) > c + delta) continue;
      sum += (b - a).norm();
      ++count;
    }
    const double near_edge = count ? sum / double(count) : 0;
    if (near_edge > 0.5 * delta * (1 + 1e-3))
      plan.warnings.push_back("the mesh's mean edge length near the boundary (" + std::to_string(near_edge) +
                              ") is more than half the tool radius: the clearance curves and the lane spacing are "
                              "not resolved (measured on such meshes: points missed, the path within 0.73 radius of "
                              "the boundary); remesh to edges of about radius / 2 first "
                              "(CGAL::Polygon_mesh_processing::isotropic_remeshing; polygon domains: "
                              "Polygon_meshing_options::tool_radius)");
  }
  Mesh_router router(P, dist, c * (1 - 1e-9));
  std::optional<Mesh_router> narrow_router; // built when a move finds no route keeping the clearance
  const bool planar = S.topology.planar;
  Lane_builder builder(S);

  // ---- lanes per cell, ordered along the cell's transversal
  const std::size_t nc = S.cells.cells.size();
  plan.cells.resize(nc);
  // lanes[cell][k]: the runs of the k-th lane of the cell that keep the clearance
  std::vector<std::vector<std::vector<Lane>>> lanes(nc);
  std::vector<Transversal> transversals(nc);
  std::size_t total_lanes = 0;
  const double target = 2 * delta * (1 - opt.margin), side_target = delta * (1 - opt.margin);
  // Lanes across one transversal of cell ci, spaced by the mode's rule, appended to raw.
  // `T` is the guide the lanes start from; `vertical`: the lanes are gradient lines of
  // h through the guide (a leaf) instead of leaves through it (a transversal).
  auto space_lanes = [&](std::size_t ci, const Transversal& T, std::vector<Lane>& raw, bool vertical = false) {
    const double Lt = T.length();
    auto lane_at = [&](double s) {
      const Surface_point sp = T.at(std::clamp(s, 1e-9 * Lt, Lt * (1 - 1e-9)));
      return vertical ? as_lane(builder.transversal_through(int(ci), sp.face, sp.p)) : builder.leaf_through(sp);
    };
    if (opt.step > 0) {
      for (double s = 0.5 * opt.step; s < Lt && raw.size() < opt.max_lanes; s += opt.step) raw.push_back(lane_at(s));
    } else {
      // A side that is a critical leaf is covered from the neighbouring cell too: the
      // first lane comes within delta of it. A side on the boundary is covered only by
      // this cell's lane that runs along it at the clearance, whose disk reaches it.
      // (Relying on the perimeter pass instead, first lane within c + 2 delta (1 - m),
      // was measured worse at session 4: fewer lanes, but the automatic direction then
      // chose vertical lanes with long turns; donut 1.87 -> 2.43 times the bound.)
      const double start_target = T.zero_at_start < 0 ? c * 1.01 : side_target;
      const double end_target = T.zero_at_end < 0 ? c * 1.01 : side_target;
      Lane side = lane_at(0);
      const Lane far_side = T.closed ? Lane{} : lane_at(Lt);
      double s = 0, ds = delta;
      const Lane* prev = &side;
      double prev_target = T.closed ? target : start_target;
      bool left_first = false;
      for (std::size_t guard = 0; guard < opt.max_lanes; ++guard) {
        // farthest s' > s whose lane is within the target gap of the previous lane
        double ok = s, bad = -1, trial = s + ds;
        Lane ok_lane;
        for (int it = 0; it < 40; ++it) {
          if (trial >= Lt) trial = Lt;
          Lane cand = lane_at(trial);
          const bool good = !cand.points.empty() && lane_gap(cand, *prev, 2 * target) <= prev_target;
          if (good) { ok = trial; ok_lane = std::move(cand); if (trial >= Lt) break; }
          else bad = trial;
          if (bad < 0) trial = ok + 1.6 * (ok - s + 1e-12);
          else if (bad - ok < 0.02 * delta) break;
          else trial = 0.5 * (ok + bad);
        }
        if (ok <= s) { // even a tiny step fails: take a small one and move on
          ok = std::min(Lt, s + 0.25 * delta);
          ok_lane = lane_at(ok);
          plan.warnings.push_back("cell " + std::to_string(ci) + ": lane spacing could not be kept at s = " +
                                  std::to_string(s));
        }
        ds = std::max(ok - s, 0.05 * delta);
        s = ok;
        raw.push_back(std::move(ok_lane));
        prev = &raw.back();
        prev_target = target;
        if (s >= Lt) break;
        if (T.closed) {
          // once round: the lanes have moved away from the first one and come back to it
          const double g = lane_gap(raw.back(), raw.front(), 4 * target);
          if (g > 2 * target) left_first = true;
          if (left_first && g <= target) break;
        } else if (lane_gap(raw.back(), far_side, 2 * target) <= end_target) {
          break;
        }
      }
    }
  };
  // Points of the cell's pieces (centroids) that its lanes miss: farther than the side
  // target from all of them, or in step mode (sparse on purpose) farther than the step.
  const double miss_distance = opt.step > 0 ? std::max(opt.step, 1.05 * side_target) : 1.05 * side_target;
  const double reach_distance = opt.step > 0 ? 0.5 * miss_distance : side_target; // an extra lane kept must come this near
  // Points this near the boundary are not counted as missed by the lanes of a cell.
  const double perimeter_band = 0.5 * c;
  auto uncovered_points = [&](std::size_t ci, const std::vector<Lane>& raw) {
    std::vector<std::pair<double, int>> far;
    std::vector<Seg3d> segs;
    for (const Lane& l : raw)
      for (std::size_t i = 0; i + 1 < l.points.size(); ++i)
        segs.push_back({{l.points[i].x(), l.points[i].y(), l.points[i].z()},
                        {l.points[i + 1].x(), l.points[i + 1].y(), l.points[i + 1].z()}});
    const Segment_distance to_lanes(std::move(segs), 2 * target, box);
    for (int pi : S.cells.cells[ci].pieces) {
      const Vec3 p = S.cells.pieces[pi].centroid();
      const double d = to_lanes(p);
      if (d > miss_distance && dist(p) > perimeter_band && free_space.free_face[S.cells.pieces[pi].face] >= 0)
        far.push_back({d, pi});
    }
    std::sort(far.rbegin(), far.rend());
    return far;
  };
  // Which parts of each lane are kept: all of it, or (need-based density, open lanes of
  // the main transversal in guaranteed mode) the parts the neighbours do not cover.
  auto needed_lane_parts = [&](std::size_t ci, const std::vector<Lane>& raw, std::size_t main_lanes) {
    std::vector<Kept_spans> spans(raw.size());
    for (std::size_t k = 0; k < raw.size(); ++k)
      if (raw[k].points.size() >= 2) spans[k] = {{0, raw[k].points.size() - 1}};
    const bool open = std::none_of(raw.begin(), raw.begin() + main_lanes, [](const Lane& l) { return l.closed; });
    // Planar domains only for now: on curved surfaces the routed hop from a lane end
    // inside the cell to a mesh vertex came within 0.989 of the clearance (shark),
    // where straight planar moves keep it.
    if (opt.lane_density != Lane_density::need || opt.step > 0 || !open || main_lanes < 3 || !planar) return spans;
    std::vector<std::vector<Vec3>> pts;
    for (std::size_t k = 0; k < main_lanes; ++k) pts.push_back(raw[k].points);
    std::vector<Vec3> checks;
    for (int pi : S.cells.cells[ci].pieces) {
      const Vec3 p = S.cells.pieces[pi].centroid();
      if (dist(p) > perimeter_band && free_space.free_face[S.cells.pieces[pi].face] >= 0) checks.push_back(p);
    }
    Lane_thinning_options to;
    to.target = target;
    to.extension = delta;
    to.bridge = 4 * delta;
    to.miss_distance = 1.05 * side_target;
    const std::vector<Kept_spans> thinned = thin_lanes(pts, checks, to);
    std::copy(thinned.begin(), thinned.end(), spans.begin());
    return spans;
  };
  for (std::size_t ci = 0; ci < nc; ++ci) {
    Transversal T = builder.transversal(int(ci));
    plan.cells[ci].kind = S.cells.cells[ci].kind;
    plan.cells[ci].transversal_length = T.length();
    plan.cells[ci].closed_transversal = T.closed;
    std::vector<Lane> raw;
    if (T.length() <= 0) { plan.warnings.push_back("cell " + std::to_string(ci) + ": no transversal (too thin)"); continue; }
    const bool strip = S.cells.cells[ci].kind == Cell_kind::strip;
    if (opt.lane_direction != Lane_direction::vertical || !strip) space_lanes(ci, T, raw);
    if (opt.lane_direction != Lane_direction::horizontal && strip) {
      // vertical lanes start along the middle leaf of the strip, which runs from one
      // boundary arc to the other
      const Transversal guide = as_guide(A, builder.leaf_through(T.at(0.5 * T.length())));
      std::vector<Lane> vertical;
      if (guide.length() > 0) space_lanes(ci, guide, vertical, true);
      // automatic: only when clearly fewer, since the horizontal lanes' turns follow the boundary
      const bool take = !vertical.empty() && (opt.lane_direction == Lane_direction::vertical ||
                                              (per_strip_choice && double(vertical.size()) < 0.8 * double(raw.size())));
      if (take) { raw = std::move(vertical); plan.cells[ci].vertical_lanes = true; }
    }
    const std::size_t main_lanes = raw.size();
    // One gradient line may not cross the whole cell (it can run into the boundary
    // before reaching the far side); parts the lanes miss get lanes of their own from
    // a transversal through their farthest point, keeping those lanes that reach them.
    for (int round = 0; round < 8; ++round) {
      const auto far = uncovered_points(ci, raw);
      if (far.empty()) break;
      const Face_piece& piece = S.cells.pieces[far.front().second];
      const bool vertical = plan.cells[ci].vertical_lanes;
      const Transversal T2 = vertical ? as_guide(A, builder.leaf_through({piece.face, piece.centroid()}))
                                      : builder.transversal_through(int(ci), piece.face, piece.centroid());
      std::vector<Lane> extra;
      space_lanes(ci, T2, extra, vertical);
      std::size_t kept = 0;
      for (Lane& l : extra) {
        bool reaches = false;
        for (std::size_t k = 0; k < far.size() && !reaches; ++k)
          for (const Vec3& q : l.points)
            if ((q - S.cells.pieces[far[k].second].centroid()).norm() <= reach_distance) { reaches = true; break; }
        if (reaches) { raw.push_back(std::move(l)); ++kept; }
      }
      ++plan.cells[ci].extra_transversals;
      if (kept == 0) {
        plan.warnings.push_back("cell " + std::to_string(ci) + ": part of the cell is farther than delta from its lanes");
        break;
      }
    }
    const std::vector<Kept_spans> spans = needed_lane_parts(ci, raw, main_lanes);
    double traced = 0, kept_length = 0;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      const Lane& l = raw[k];
      traced += l.length();
      std::vector<Lane> runs;
      for (const auto& [a, b] : spans[k]) {
        Lane part;
        part.points.assign(l.points.begin() + a, l.points.begin() + b + 1);
        part.faces.assign(l.faces.begin() + a, l.faces.begin() + b + 1);
        part.closed = l.closed && a == 0 && b + 1 == l.points.size();
        kept_length += part.length();
        // the interpolated cut point may sit a hair inside
        for (Lane& run : trim_to_clearance(part, dist, c * (1 + 1e-4), &free_space.free_face))
          if (std::find(run.faces.begin(), run.faces.end(), -1) == run.faces.end()) runs.push_back(std::move(run));
      }
      if (spans[k].size() != 1 || spans[k].front().first != 0 || spans[k].front().second + 1 != l.points.size())
        ++plan.cells[ci].partial_lanes;
      if (!runs.empty()) lanes[ci].push_back(std::move(runs));
    }
    plan.cells[ci].lane_length_kept = traced > 0 ? kept_length / traced : 1;
    plan.cells[ci].lanes = lanes[ci].size();
    total_lanes += lanes[ci].size();
    transversals[ci] = std::move(T);
    if (total_lanes > opt.max_lanes) throw invalid_argument("more than max_lanes lanes: the radius is too small for this domain");
  }
  plan.lanes = total_lanes;
  {
    std::size_t vertical = 0, strips = 0;
    for (const Cell_plan& cp : plan.cells) { vertical += cp.vertical_lanes; strips += cp.kind == Cell_kind::strip; }
    plan.lane_direction = vertical == 0 ? "horizontal" : vertical == strips ? "vertical" : "mixed";
  }

  // ---- visits: the Euler tour of the doubled dual graph, then the cells off the graph
  struct Visit { int cell; int pass; std::vector<int> lanes; };
  std::vector<Visit> visits;
  std::vector<char> on_graph(nc, 0);
  for (const auto& tour : euler_tours_of_doubled_dual(S.cells.dual))
    for (const Tour_step& st : tour) {
      plan.tour.push_back(st);
      on_graph[st.cell] = 1;
      const bool strip = S.cells.cells[st.cell].kind == Cell_kind::strip;
      Visit v{st.cell, strip ? st.pass : -1, {}};
      const int n = int(lanes[st.cell].size());
      for (int k = 0; k < n; ++k)
        if (strip ? (k % 2 == st.pass) : st.pass == 0) v.lanes.push_back(k);
      // order from the side of the zero we come from
      const Transversal& T = transversals[st.cell];
      const bool reverse = (T.zero_at_end == st.from && T.zero_at_start != st.from) ||
                           (T.zero_at_start == st.to && T.zero_at_end != st.to);
      if (reverse) std::reverse(v.lanes.begin(), v.lanes.end());
      visits.push_back(std::move(v));
    }
  for (std::size_t ci = 0; ci < nc; ++ci) {
    if (on_graph[ci]) continue;
    const int n = int(lanes[ci].size());
    Visit v{int(ci), -1, {}};
    for (int k = 0; k < n; ++k) v.lanes.push_back(k);
    visits.push_back(std::move(v));
  }
  for (const Visit& v : visits) ++plan.cells[v.cell].visits;

  // ---- assemble the path
  Coverage_path& path = plan.path;
  Vec3 here = Vec3::Zero();
  int here_face = -1;
  int pass_now = -1;
  auto emit = [&](const Vec3& p, Path_tag tag) {
    if (!path.points.empty()) {
      const Point_3& b = path.points.back();
      if (b.x() == p.x() && b.y() == p.y() && b.z() == p.z()) return;
    }
    path.points.push_back(Point_3(p.x(), p.y(), p.z()));
    path.tags.push_back(tag);
    plan.segment_pass.push_back(tag == Path_tag::lane ? pass_now : -1);
  };
  auto retag_last = [&](Path_tag tag) {
    if (path.tags.empty()) return;
    path.tags.back() = tag;
    plan.segment_pass.back() = -1;
  };
  // Lane ends lie on the clearance curves (up to the linear cut of trim_to_clearance);
  // a point this close to one is on it.
  const Clearance_curves curves(P, dist, c);
  const double on_curve = std::min(0.05 * c, 0.25 * P.mean_edge_length);
  std::vector<char> swept(curves.size(), 0);
  std::vector<Vec3> way;
  // Turns and transfers: along the clearance curve when both ends are on the same
  // one and that is not a long way round; otherwise the shortest route along mesh
  // edges through vertices that keep the clearance, entered and left through a corner
  // of the end faces on the free side.
  auto follow_curve = [&](const Curve_location& a, const Curve_location& b, Path_tag tag) {
    emit(a.point, tag);
    curves.arc(a, b, way);
    for (const Vec3& q : way) emit(q, tag);
    emit(b.point, tag);
  };
  // The straight move p -> mid... -> q (its edge crossings) keeps the clearance.
  auto keeps_clearance = [&](const Vec3& p, const std::vector<Vec3>& mid, const Vec3& q) {
    Vec3 prev = p;
    auto segment_ok = [&](const Vec3& x, const Vec3& y) {
      for (double t : {0.25, 0.5, 0.75, 1.0})
        if (dist(x + t * (y - x)) < c * (1 - 1e-4)) return false;
      return true;
    };
    for (const Vec3& m : mid) { if (!segment_ok(prev, m)) return false; prev = m; }
    return segment_ok(prev, q);
  };
  // The face that holds p: f or one around its corners. A lane's cut point at the
  // clearance carries the face of its outer neighbour, which need not hold it; routes
  // start and end at corners of the holding face so that every step stays in a face.
  auto holding_face = [&](int f, const Vec3& p) {
    if (point_in_face(P, f, p)) return f;
    for (int k = 0; k < 3; ++k)
      for (int g : P.vertex_faces[P.corner[f][k]])
        if (point_in_face(P, g, p)) return g;
    return f;
  };
  auto connect = [&](const Vec3& to, int to_face, Path_tag tag) {
    if (here_face < 0) return;
    here_face = holding_face(here_face, here);
    to_face = holding_face(to_face, to);
    retag_last(tag);
    const Curve_location a = curves.locate(here_face, here), b = curves.locate(to_face, to);
    double along = 1e300;
    if (a.distance <= on_curve && b.distance <= on_curve && a.curve == b.curve) {
      along = curves.arc_length(a, b);
      if (along <= 2 * (to - here).norm() + 2 * c) {
        follow_curve(a, b, tag);
        return;
      }
    }
    if (planar) {
      // a straight move that keeps the clearance is the shortest route there is (and
      // saves a mesh search: partial lanes end inside the cell, away from the curves)
      way.clear();
      if (walk_segment(P, here_face, here, to, way) && keeps_clearance(here, way, to)) {
        for (const Vec3& x : way) emit(x, tag);
        return;
      }
    }
    const int r_from = router.nearest_allowed_corner(here_face, here), r_to = router.nearest_allowed_corner(to_face, to);
    const std::vector<int> r = router.route(r_from, r_to);
    double routed = r.empty() ? 1e300 : (P.position[r.front()] - here).norm() + (P.position[r.back()] - to).norm();
    for (std::size_t i = 1; i < r.size(); ++i) routed += (P.position[r[i]] - P.position[r[i - 1]]).norm();
    if (along < routed) {
      follow_curve(a, b, tag);
      return;
    }
    if (r.empty()) {
      // The free space at the clearance is disconnected here (a neck narrower than
      // twice the clearance): go through the neck along its middle, never outside.
      if (!narrow_router) narrow_router.emplace(P, dist, c, true);
      const std::vector<int> n = narrow_router->route(r_from, r_to);
      if (n.empty()) { plan.warnings.push_back("no route inside the domain; joined straight"); return; }
      double length = (P.position[n.front()] - here).norm() + (P.position[n.back()] - to).norm();
      for (std::size_t i = 1; i < n.size(); ++i) length += (P.position[n[i]] - P.position[n[i - 1]]).norm();
      ++plan.narrow_passages;
      plan.narrow_passage_length += length;
      retag_last(Path_tag::passage);
      for (int v : n) emit(P.position[v], Path_tag::passage);
      return;
    }
    if (!planar) {
      for (int v : r) emit(P.position[v], tag);
      return;
    }
    // Planar: pull the route straight. From each point, the farthest later point of the
    // route that a straight segment reaches while keeping the clearance, with the
    // segment's edge crossings so that every point shares a face with the next.
    std::vector<Vec3> pts{here};
    std::vector<int> pf{here_face};
    for (int v : r) { pts.push_back(P.position[v]); pf.push_back(P.vertex_faces[v].front()); }
    pts.push_back(to);
    pf.push_back(to_face);
    std::vector<Vec3> crossings;
    // Galloping then bisection over the later points: O(log n) straight walks per
    // point instead of one per candidate (the straightening was half the planning
    // time on a field). Visibility is nearly monotone along a shortest route, so this
    // finds the farthest visible point or one close to it.
    std::vector<Vec3> trial;
    auto visible = [&](std::size_t i, std::size_t j) {
      trial.clear();
      return walk_segment(P, pf[i], pts[i], pts[j], trial) && keeps_clearance(pts[i], trial, pts[j]);
    };
    const std::size_t last = pts.size() - 1;
    for (std::size_t i = 0; i < last;) {
      std::size_t good = i, bad = last + 1;
      crossings.clear();
      for (std::size_t step = 1;; step *= 2) {
        const std::size_t j = std::min(last, i + step);
        if (!visible(i, j)) { bad = j; break; }
        good = j;
        crossings = trial;
        if (j == last) break;
      }
      while (bad <= last && bad - good > 1) {
        const std::size_t m = good + (bad - good) / 2;
        if (visible(i, m)) { good = m; crossings = trial; }
        else bad = m;
      }
      // Not even the next point is visible (a start off the route's first vertex, on
      // the clearance curve): look farther, as far as 64 points, nearest last.
      for (std::size_t j = std::min(last, i + 64); good == i && j > i + 1; --j)
        if (visible(i, j)) { good = j; crossings = trial; }
      const std::size_t next = good > i ? good : i + 1; // neighbours on the route share a face
      if (good > i)
        for (const Vec3& x : crossings) emit(x, tag);
      if (next < last) emit(pts[next], tag);
      i = next;
    }
  };
  // Perimeter pass: the first time the path reaches a clearance curve it goes once
  // round it, so the disk sweeps the band along the boundary that the lanes' ends and
  // the turns (which take every other gap) leave.
  auto sweep_perimeter = [&](const Curve_location& a) {
    swept[a.curve] = 1;
    retag_last(Path_tag::perimeter);
    emit(a.point, Path_tag::perimeter);
    curves.loop(a, way);
    for (const Vec3& q : way) emit(q, Path_tag::perimeter);
    emit(a.point, Path_tag::perimeter);
    here = a.point;
    here_face = a.face;
  };
  auto sweep_if_new = [&]() {
    if (curves.empty() || here_face < 0) return;
    const Curve_location a = curves.locate(here_face, here);
    if (a.distance <= on_curve && !swept[a.curve]) sweep_perimeter(a);
  };
  for (Visit& v : visits) {
    pass_now = v.pass;
    if (plan.cells[v.cell].vertical_lanes && v.lanes.size() > 1) {
      // vertical lanes are ordered along the boundary arcs, not from zero to zero:
      // start from the end nearer to where the path is
      auto end_distance = [&](int k) {
        const Lane& a = lanes[v.cell][k].front();
        const Lane& b = lanes[v.cell][k].back();
        return std::min((a.points.front() - here).norm(), (b.points.back() - here).norm());
      };
      if (here_face >= 0 && end_distance(v.lanes.back()) < end_distance(v.lanes.front()))
        std::reverse(v.lanes.begin(), v.lanes.end());
    }
    for (int k : v.lanes) {
      std::vector<Lane> runs = lanes[v.cell][k];
      Lane& first = runs.front();
      if (first.closed) {
        // start the loop at its point nearest to where we are
        std::size_t best = 0;
        for (std::size_t i = 0; i < first.points.size(); ++i)
          if ((first.points[i] - here).squaredNorm() < (first.points[best] - here).squaredNorm()) best = i;
        std::rotate(first.points.begin(), first.points.begin() + best, first.points.end());
        std::rotate(first.faces.begin(), first.faces.begin() + best, first.faces.end());
        first.points.push_back(first.points.front());
        first.faces.push_back(first.faces.front());
      } else if (here_face >= 0 &&
                 (runs.back().points.back() - here).squaredNorm() < (runs.front().points.front() - here).squaredNorm()) {
        std::reverse(runs.begin(), runs.end());
        for (Lane& run : runs) {
          std::reverse(run.points.begin(), run.points.end());
          std::reverse(run.faces.begin(), run.faces.end());
        }
      }
      for (std::size_t r = 0; r < runs.size(); ++r) {
        const bool first_of_visit = k == v.lanes.front() && r == 0;
        connect(runs[r].points.front(), runs[r].faces.front(), first_of_visit ? Path_tag::transfer : Path_tag::turn);
        if (here_face < 0) { here = runs[r].points.front(); here_face = runs[r].faces.front(); sweep_if_new(); }
        for (const Vec3& q : runs[r].points) emit(q, Path_tag::lane);
        here = runs[r].points.back();
        here_face = runs[r].faces.back();
        sweep_if_new();
      }
    }
  }
  // clearance curves no lane ends on (around a boundary loop bordered by rings only)
  for (std::size_t ci = 0; ci < curves.size(); ++ci) {
    if (swept[ci]) continue;
    const Curve_location a = here_face < 0 ? curves.start_of(int(ci)) : curves.nearest_on(int(ci), here);
    connect(a.point, a.face, Path_tag::transfer);
    if (here_face < 0) emit(a.point, Path_tag::perimeter);
    here = a.point;
    here_face = a.face;
    sweep_perimeter(a);
  }
  if (path.points.size() < 2) throw invalid_argument("no lane fits in the domain with this radius and clearance");
  if (plan.narrow_passages > 0)
    plan.warnings.push_back(std::to_string(plan.narrow_passages) + " moves pass necks narrower than twice the "
                            "clearance (" + std::to_string(plan.narrow_passage_length) + " long in all): the path "
                            "comes closer than the clearance to the boundary there (tagged as passages)");
  // the tag of the last point has no segment; keep it a lane

  // ---- robots: contiguous parts of nearly equal length
  if (opt.robots > 1) {
    std::vector<double> cum(path.points.size(), 0.0);
    for (std::size_t i = 1; i < cum.size(); ++i)
      cum[i] = cum[i - 1] + std::sqrt(CGAL::to_double(CGAL::squared_distance(path.points[i - 1], path.points[i])));
    // robot r drives [cut_r, cut_{r+1}]; the shared point is repeated as its start
    Coverage_path split;
    std::vector<int> split_pass;
    std::size_t i = 0;
    for (std::size_t r = 0; r < opt.robots; ++r) {
      const double end = cum.back() * double(r + 1) / double(opt.robots);
      split.start_robot();
      split.push_back(path.points[i], path.tags[i]);
      split_pass.push_back(plan.segment_pass[i]);
      while (i + 1 < cum.size() && (cum[i + 1] <= end || r + 1 == opt.robots)) {
        ++i;
        split.push_back(path.points[i], path.tags[i]);
        split_pass.push_back(plan.segment_pass[i]);
      }
    }
    path = std::move(split);
    plan.segment_pass = std::move(split_pass);
  }
  return plan;
}
} // namespace internal

} // namespace CGAL_QD

#endif // CGAL_QD_COVERAGE_PATH_H
