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
/// * Clearance: lane parts closer than the clearance to the boundary are cut off, so
///   the tool disk stays on the domain; distances are Euclidean (3D chordal on surfaces).
/// * Tour: an Euler circuit of the doubled dual graph (euler_tour.h). A strip is crossed
///   twice: the first crossing takes lanes 1, 3, 5, ..., the second 2, 4, 6, ... from the
///   other side, so the union has the full density. Rings and cylinders are swept once,
///   as a spiral of closed lanes joined by short steps.
/// * Turns and transfers: straight on planar domains where that keeps the clearance;
///   otherwise shortest routes along mesh edges through vertices that keep it.

#include <CGAL_QD/cells.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/default_types.h>
#include <CGAL_QD/euler_tour.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/internal/level_set_tracer.h>
#include <CGAL_QD/internal/path_routing.h>
#include <CGAL_QD/internal/segment_proximity.h>
#include <CGAL_QD/path.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL_QD {

struct Coverage_options {
  double radius = 0;        ///< tool radius delta (required, > 0)
  double clearance = -1;    ///< distance kept from the boundary; negative: = radius
  double step = 0;          ///< > 0: lanes every `step` along the transversal (paper's epsilon mode)
  double margin = 0.05;     ///< guaranteed mode: lane gaps are <= 2 delta (1 - margin)
  std::size_t robots = 1;   ///< split the path into this many contiguous parts of nearly equal length
  std::size_t max_lanes = 200000; ///< bound on the total number of lanes
};

struct Cell_plan {
  Cell_kind kind = Cell_kind::strip;
  std::size_t lanes = 0;
  double transversal_length = 0;
  bool closed_transversal = false;
  int visits = 0;
};

struct Coverage_plan {
  Coverage_path path;
  std::vector<Cell_plan> cells;
  std::vector<Tour_step> tour;
  std::size_t lanes = 0;
  std::vector<std::string> warnings;
  std::string lane_direction = "horizontal leaves (level sets of Im xi)";
  std::string spacing = "guaranteed";
  /// Per path point: which traversal of its strip the segment starting there belongs
  /// to (0 or 1, the two interlaced passes), or -1 for turns, transfers, perimeter
  /// passes and cells swept once. Same length as `path.points`.
  std::vector<int> segment_pass;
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
      Vec3 start = Vec3::Zero();
      for (const Vec3& q : piece.polygon) start += q;
      start /= double(piece.polygon.size());
      Transversal T = transversal_from(cell, piece.face, start);
      const int rank = (T.closed || T.zero_at_start != T.zero_at_end) ? 1 : 0;
      if (rank > best_rank || (rank == best_rank && T.length() > best.length())) { best = std::move(T); best_rank = rank; }
    }
    return best;
  }

private:
  Transversal transversal_from(int cell, int face, const Vec3& start) const {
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

/// Cuts the parts of a lane closer than `c` to the boundary; an open lane keeps its
/// longest run that keeps the clearance, a closed lane is kept whole or dropped.
inline Lane trim_to_clearance(const Lane& lane, const Boundary_distance& dist, double c) {
  if (dist.empty() || lane.points.empty()) return lane;
  std::vector<double> d(lane.points.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = dist(lane.points[i]);
  if (lane.closed) return *std::min_element(d.begin(), d.end()) >= c ? lane : Lane{};
  std::size_t best_a = 0, best_b = 0, a = 0;
  double best_len = 0;
  while (a < d.size()) {
    while (a < d.size() && d[a] < c) ++a;
    std::size_t b = a;
    while (b < d.size() && d[b] >= c) ++b;
    double len = 0;
    for (std::size_t i = a + 1; i < b; ++i) len += (lane.points[i] - lane.points[i - 1]).norm();
    if (b > a && len >= best_len) { best_len = len; best_a = a; best_b = b; }
    a = b;
  }
  Lane out;
  if (best_b <= best_a) return out;
  auto crossing = [&](std::size_t in, std::size_t outside) {
    const double w = (c - d[outside]) / (d[in] - d[outside]);
    return Vec3(lane.points[outside] + std::clamp(w, 0.0, 1.0) * (lane.points[in] - lane.points[outside]));
  };
  if (best_a > 0) { out.points.push_back(crossing(best_a, best_a - 1)); out.faces.push_back(lane.faces[best_a]); }
  for (std::size_t i = best_a; i < best_b; ++i) { out.points.push_back(lane.points[i]); out.faces.push_back(lane.faces[i]); }
  if (best_b < d.size()) { out.points.push_back(crossing(best_b - 1, best_b)); out.faces.push_back(lane.faces[best_b - 1]); }
  return out;
}

} // namespace internal

/// \brief Plans one continuous coverage path (or `robots` paths) on a decomposed surface.
template <class TriangleMesh>
Coverage_plan plan_coverage_path(const Surface_decomposition<TriangleMesh>& S, const Coverage_options& opt) {
  using namespace internal;
  if (!(opt.radius > 0) || !std::isfinite(opt.radius))
    throw invalid_argument("the tool radius must be a positive number (got " + std::to_string(opt.radius) + ")");
  if (opt.step < 0 || !std::isfinite(opt.step)) throw invalid_argument("the lane step must be >= 0");
  if (opt.robots < 1) throw invalid_argument("the number of robots must be at least 1");
  const Mesh_arrays& A = S.arrays();
  const double delta = opt.radius, c = opt.clearance < 0 ? delta : opt.clearance;
  double diag = 0;
  {
    Vec3 lo = A.position[0], hi = A.position[0];
    for (const Vec3& p : A.position) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
    diag = (hi - lo).norm();
  }
  if (delta > 0.5 * diag) throw invalid_argument("the tool radius is larger than the domain");
  Coverage_plan plan;
  plan.spacing = opt.step > 0 ? "step" : "guaranteed";
  const bool planar = S.topology.planar;
  Boundary_distance dist(A, std::max(c, delta) * 2 + A.mean_edge_length);
  Mesh_router router(A, dist, c * (1 - 1e-9));
  Lane_builder builder(S);

  // ---- lanes per cell, ordered along the cell's transversal
  const std::size_t nc = S.cells.cells.size();
  plan.cells.resize(nc);
  std::vector<std::vector<Lane>> lanes(nc);
  std::vector<Transversal> transversals(nc);
  std::size_t total_lanes = 0;
  const double target = 2 * delta * (1 - opt.margin), side_target = delta * (1 - opt.margin);
  for (std::size_t ci = 0; ci < nc; ++ci) {
    Transversal T = builder.transversal(int(ci));
    plan.cells[ci].kind = S.cells.cells[ci].kind;
    plan.cells[ci].transversal_length = T.length();
    plan.cells[ci].closed_transversal = T.closed;
    const double Lt = T.length();
    std::vector<Lane> raw;
    if (Lt <= 0) { plan.warnings.push_back("cell " + std::to_string(ci) + ": no transversal (too thin)"); continue; }
    auto lane_at = [&](double s) { return builder.leaf_through(T.at(std::clamp(s, 1e-9 * Lt, Lt * (1 - 1e-9)))); };
    if (opt.step > 0) {
      for (double s = 0.5 * opt.step; s < Lt && raw.size() < opt.max_lanes; s += opt.step) raw.push_back(lane_at(s));
    } else {
      // A side that is a critical leaf is covered from the neighbouring cell too: the
      // first lane comes within delta of it. A side on the boundary is covered only by
      // this cell's lane that runs along it at the clearance, whose disk reaches it.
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
    for (const Lane& l : raw) {
      Lane t = trim_to_clearance(l, dist, c * (1 + 1e-4)); // the interpolated cut point may sit a hair inside
      if (t.points.size() >= 2) lanes[ci].push_back(std::move(t));
    }
    plan.cells[ci].lanes = lanes[ci].size();
    total_lanes += lanes[ci].size();
    transversals[ci] = std::move(T);
    if (total_lanes > opt.max_lanes) throw invalid_argument("more than max_lanes lanes: the radius is too small for this domain");
  }
  plan.lanes = total_lanes;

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
    Visit v{int(ci), -1, {}};
    for (int k = 0; k < int(lanes[ci].size()); ++k) v.lanes.push_back(k);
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
  // Planar turns: the straight segment, with the points that come closer than the
  // clearance pushed straight away from the boundary onto the clearance curve (the
  // turn then follows the offset of the boundary arc). Accepted if the result keeps
  // the clearance everywhere; otherwise the mesh router finds a way round.
  const double c_safe = c * (1 + 5e-4); // chords between pushed points sag a little
  auto offset_connection = [&](const Vec3& a, const Vec3& b, std::vector<Vec3>& out) {
    const double spacing = 0.25 * std::min(A.mean_edge_length, delta);
    const int n = std::max(2, int((b - a).norm() / spacing));
    out.clear();
    for (int i = 1; i < n; ++i) {
      Vec3 p = a + (double(i) / n) * (b - a), foot = Vec3::Zero();
      const double d = dist.nearest(p, foot);
      if (d < c_safe) {
        if (!(d > 0)) return false;
        p = foot + (c_safe / d) * (p - foot);
      }
      out.push_back(p);
    }
    Vec3 prev = a;
    out.push_back(b);
    for (const Vec3& q : out) {
      const int m = std::max(1, int((q - prev).norm() / spacing));
      for (int k = 1; k <= m; ++k)
        if (dist(prev + (double(k) / m) * (q - prev)) < c * (1 - 1e-6)) return false;
      prev = q;
    }
    out.pop_back();
    return true;
  };
  std::vector<Vec3> bend;
  auto connect = [&](const Vec3& to, int to_face, Path_tag tag) {
    if (here_face < 0) return;
    if (!path.tags.empty()) { path.tags.back() = tag; plan.segment_pass.back() = -1; }
    if (planar && offset_connection(here, to, bend)) {
      for (const Vec3& q : bend) emit(q, tag);
      return;
    }
    std::vector<int> r = router.route(router.nearest_corner(here_face, here), router.nearest_corner(to_face, to));
    if (r.empty()) { plan.warnings.push_back("no route keeping the clearance; joined straight"); return; }
    for (int v : r) emit(A.position[v], tag);
  };
  for (const Visit& v : visits) {
    pass_now = v.pass;
    for (int k : v.lanes) {
      Lane lane = lanes[v.cell][k];
      if (lane.closed) {
        // start the loop at its point nearest to where we are
        std::size_t best = 0;
        for (std::size_t i = 0; i < lane.points.size(); ++i)
          if ((lane.points[i] - here).squaredNorm() < (lane.points[best] - here).squaredNorm()) best = i;
        std::rotate(lane.points.begin(), lane.points.begin() + best, lane.points.end());
        std::rotate(lane.faces.begin(), lane.faces.begin() + best, lane.faces.end());
        lane.points.push_back(lane.points.front());
        lane.faces.push_back(lane.faces.front());
      } else if (here_face >= 0 && (lane.points.back() - here).squaredNorm() < (lane.points.front() - here).squaredNorm()) {
        std::reverse(lane.points.begin(), lane.points.end());
        std::reverse(lane.faces.begin(), lane.faces.end());
      }
      const bool first_of_visit = k == v.lanes.front();
      connect(lane.points.front(), lane.faces.front(), first_of_visit ? Path_tag::transfer : Path_tag::turn);
      for (std::size_t i = 0; i < lane.points.size(); ++i) emit(lane.points[i], Path_tag::lane);
      here = lane.points.back();
      here_face = lane.faces.back();
    }
  }
  if (path.points.size() < 2) throw invalid_argument("no lane fits in the domain with this radius and clearance");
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

} // namespace CGAL_QD

#endif // CGAL_QD_COVERAGE_PATH_H
