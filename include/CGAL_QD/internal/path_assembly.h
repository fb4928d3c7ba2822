// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_PATH_ASSEMBLY_H
#define CGAL_QD_INTERNAL_PATH_ASSEMBLY_H

// One continuous path from the cells' lanes: the cells in the order of the tour, the
// lanes of each visit joined by turns, the visits by transfers, and a perimeter pass
// round every clearance curve the first time the path reaches it.
//
// Turns and transfers go along the clearance curve when both ends are on the same one
// and that is not a long way round; otherwise straight when a straight move keeps the
// clearance (on a curved surface: walked face by face, aimed at its end), or along the
// shortest mesh route through vertices that keep it, pulled straight; where no such route exists (a neck narrower than twice the
// clearance) through the neck along its middle, tagged as a passage. Every point of
// the path shares a face with the next one.

#include <CGAL_QD/cells.h>
#include <CGAL_QD/euler_tour.h>
#include <CGAL_QD/internal/lanes.h>
#include <CGAL_QD/internal/path_space.h>
#include <CGAL_QD/path.h>

#include <algorithm>
#include <string>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// One visit of a cell: which of its lanes, in which order, and which interlaced pass
/// (0 or 1 for strips, -1 for cells swept once).
struct Cell_visit {
  int cell;
  int pass;
  std::vector<int> lanes;
};

/// The visits along the Euler tours of the doubled dual graph (a strip's first
/// crossing takes the lanes of its pass 0, the second those of pass 1, ordered from the
/// zero the tour comes from), then the cells off the graph, each swept once. The tour
/// steps go to `tour`. `lane_pass[c][k]`: the pass of lane k of cell c.
inline std::vector<Cell_visit> cell_visits(const Cell_decomposition& D, const std::vector<std::vector<int>>& lane_pass,
                                           const std::vector<Transversal>& transversals, std::vector<Tour_step>& tour) {
  std::vector<Cell_visit> visits;
  std::vector<char> on_graph(D.cells.size(), 0);
  for (const auto& t : euler_tours_of_doubled_dual(D.dual))
    for (const Tour_step& st : t) {
      tour.push_back(st);
      on_graph[st.cell] = 1;
      const bool strip = D.cells[st.cell].kind == Cell_kind::strip;
      Cell_visit v{st.cell, strip ? st.pass : -1, {}};
      for (int k = 0; k < int(lane_pass[st.cell].size()); ++k)
        if (strip ? (lane_pass[st.cell][k] == st.pass) : st.pass == 0) v.lanes.push_back(k);
      const Transversal& T = transversals[st.cell];
      const bool reverse = (T.zero_at_end == st.from && T.zero_at_start != st.from) ||
                           (T.zero_at_start == st.to && T.zero_at_end != st.to);
      if (reverse) std::reverse(v.lanes.begin(), v.lanes.end());
      visits.push_back(std::move(v));
    }
  for (std::size_t ci = 0; ci < D.cells.size(); ++ci) {
    if (on_graph[ci]) continue;
    Cell_visit v{int(ci), -1, {}};
    for (int k = 0; k < int(lane_pass[ci].size()); ++k) v.lanes.push_back(k);
    visits.push_back(std::move(v));
  }
  return visits;
}

/// What the assembly produces besides the path.
struct Assembled_path {
  Coverage_path path;
  std::vector<int> segment_pass; ///< per point: the interlaced pass of the lane segment starting there, or -1
  std::size_t narrow_passages = 0;
  double narrow_passage_length = 0;
};

class Path_assembler {
public:
  /// `space`: where the path runs (the free space, its clearance curves and routers).
  /// lane_end_clearance > the clearance: the lanes end that far from the boundary
  /// (Cell_lane_options).
  Path_assembler(Path_space& space, bool planar, std::vector<std::string>& warnings, double lane_end_clearance = 0)
      : P_(space.mesh()), dist_(space.distance()), c_(space.clearance()), planar_(planar), warnings_(warnings),
        space_(space), router_(space.router()), curves_(space.clearance_curves()),
        on_curve_(std::min(0.05 * c_, 0.25 * P_.mean_edge_length)),
        lane_end_reach_(std::max(0.0, lane_end_clearance - c_)), swept_(curves_.size(), 0) {}

  /// Drives one visit: its lanes (each as its runs that keep the clearance) in order,
  /// each from the end nearer to where the path is (`oriented`: as given, the runs
  /// ordered by the moves as driven, run_order.h).
  void drive(Cell_visit v, const std::vector<std::vector<Lane>>& lanes, bool vertical_lanes, bool oriented = false) {
    pass_now_ = v.pass;
    if (vertical_lanes && !oriented && v.lanes.size() > 1 && here_face_ >= 0) {
      // vertical lanes are ordered along the boundary arcs, not from zero to zero:
      // start from the end nearer to where the path is
      auto end_distance = [&](int k) {
        return std::min((lanes[k].front().points.front() - here_).norm(), (lanes[k].back().points.back() - here_).norm());
      };
      if (end_distance(v.lanes.back()) < end_distance(v.lanes.front())) std::reverse(v.lanes.begin(), v.lanes.end());
    }
    // runs ordered as driven are an open tour with free ends, as short either way:
    // driven from the end nearer to where the path is
    const bool backwards = oriented && here_face_ >= 0 && !v.lanes.empty() && !lanes[v.lanes.front()].front().closed &&
                           (lanes[v.lanes.back()].back().points.back() - here_).squaredNorm() <
                               (lanes[v.lanes.front()].front().points.front() - here_).squaredNorm();
    if (backwards) std::reverse(v.lanes.begin(), v.lanes.end());
    for (int k : v.lanes) {
      std::vector<Lane> runs = lanes[k];
      if (!oriented || runs.front().closed) orient_towards_here(runs);
      else if (backwards) reverse_runs(runs);
      for (std::size_t r = 0; r < runs.size(); ++r) {
        const bool first_of_visit = k == v.lanes.front() && r == 0;
        connect(runs[r].points.front(), runs[r].faces.front(), first_of_visit ? Path_tag::transfer : Path_tag::turn);
        if (here_face_ < 0) {
          // the path starts here; a lane end short of the clearance curve goes to the
          // curve for its pass and comes back
          here_ = runs[r].points.front();
          here_face_ = runs[r].faces.front();
          emit(here_, Path_tag::lane);
          const Vec3 start = here_;
          const int start_face = here_face_;
          sweep_if_new();
          if (here_ != start) {
            connect(start, start_face, Path_tag::perimeter);
            here_ = start;
            here_face_ = start_face;
          }
        }
        for (const Vec3& q : runs[r].points) emit(q, Path_tag::lane);
        here_ = runs[r].points.back();
        here_face_ = runs[r].faces.back();
        sweep_if_new();
      }
    }
  }

  /// The length of the move from `from` to `to` (points of the faces given) as
  /// `drive` makes it between two runs: along the clearance curve, straight, or routed
  /// round what is in the way (then the route along the mesh edges, not pulled
  /// straight: a few percent longer, and the pulling was most of the run orders'
  /// time). The path and the warnings are left as they were.
  double move_length(const Vec3& from, int from_face, const Vec3& to, int to_face) {
    Assembled_path kept;
    std::swap(kept, out_);
    const Vec3 here = here_;
    const int here_face = here_face_;
    const std::size_t warned = warnings_.size();
    here_ = from;
    here_face_ = from_face;
    emit(from, Path_tag::turn);
    estimating_ = true;
    connect(to, to_face, Path_tag::turn);
    estimating_ = false;
    emit(to, Path_tag::turn);
    const double length = out_.path.length();
    std::swap(kept, out_);
    here_ = here;
    here_face_ = here_face;
    warnings_.resize(warned);
    return length;
  }

  /// Sweeps the clearance curves that no lane ends on (round a boundary loop bordered
  /// by rings only) and hands over the path.
  Assembled_path finish() {
    for (std::size_t ci = 0; ci < curves_.size(); ++ci) {
      if (swept_[ci]) continue;
      const Curve_location a = here_face_ < 0 ? curves_.start_of(int(ci)) : curves_.nearest_on(int(ci), here_);
      connect(a.point, a.face, Path_tag::transfer);
      if (here_face_ < 0) emit(a.point, Path_tag::perimeter);
      here_ = a.point;
      here_face_ = a.face;
      sweep_perimeter(a);
    }
    return std::move(out_);
  }

private:
  void emit(const Vec3& p, Path_tag tag) {
    Coverage_path& path = out_.path;
    if (!path.points.empty()) {
      const Point_3& b = path.points.back();
      if (b.x() == p.x() && b.y() == p.y() && b.z() == p.z()) return;
    }
    path.points.push_back(Point_3(p.x(), p.y(), p.z()));
    path.tags.push_back(tag);
    out_.segment_pass.push_back(tag == Path_tag::lane ? pass_now_ : -1);
  }

  void retag_last(Path_tag tag) {
    if (out_.path.tags.empty()) return;
    out_.path.tags.back() = tag;
    out_.segment_pass.back() = -1;
  }

  // A closed lane starts at its point nearest to where we are; an open lane (all its
  // runs) is driven from its end nearer to here.
  void orient_towards_here(std::vector<Lane>& runs) const {
    Lane& first = runs.front();
    if (first.closed) {
      std::size_t best = 0;
      for (std::size_t i = 0; i < first.points.size(); ++i)
        if ((first.points[i] - here_).squaredNorm() < (first.points[best] - here_).squaredNorm()) best = i;
      std::rotate(first.points.begin(), first.points.begin() + best, first.points.end());
      std::rotate(first.faces.begin(), first.faces.begin() + best, first.faces.end());
      first.points.push_back(first.points.front());
      first.faces.push_back(first.faces.front());
    } else if (here_face_ >= 0 &&
               (runs.back().points.back() - here_).squaredNorm() < (runs.front().points.front() - here_).squaredNorm()) {
      reverse_runs(runs);
    }
  }

  // The runs of an open lane driven from its other end.
  static void reverse_runs(std::vector<Lane>& runs) {
    std::reverse(runs.begin(), runs.end());
    for (Lane& run : runs) {
      std::reverse(run.points.begin(), run.points.end());
      std::reverse(run.faces.begin(), run.faces.end());
    }
  }

  void follow_curve(const Curve_location& a, const Curve_location& b, Path_tag tag) {
    emit(a.point, tag);
    curves_.arc(a, b, way_);
    for (const Vec3& q : way_) emit(q, tag);
    emit(b.point, tag);
  }

  bool piece_keeps_clearance(const Vec3& x, const Vec3& y) const { return dist_.keeps_along(x, y, c_ * (1 - 1e-4)); }

  // The straight move p -> q (q in face q_face), walked through the mesh (its edge
  // crossings into `out`; on a curved surface aimed at q face by face), keeps the
  // clearance; the walk stops at the first piece that does not.
  bool straight_move(int f, const Vec3& p, const Vec3& q, int q_face, std::vector<Vec3>& out) const {
    out.clear();
    const auto keeps = [&](const Vec3& x, const Vec3& y) { return piece_keeps_clearance(x, y); };
    return planar_ ? walk_segment(P_, f, p, q, out, keeps) : walk_on_surface(P_, f, p, q, q_face, out, keeps);
  }

  // The face that holds p: f or one around its corners. A lane's cut point at the
  // clearance carries the face of its outer neighbour, which need not hold it; routes
  // start and end at corners of the holding face so that every step stays in a face.
  int holding_face(int f, const Vec3& p) const {
    if (point_in_face(P_, f, p)) return f;
    for (int k = 0; k < 3; ++k)
      for (int g : P_.vertex_faces[P_.corner[f][k]])
        if (point_in_face(P_, g, p)) return g;
    return f;
  }

  double route_length(const std::vector<int>& r, const Vec3& to) const {
    if (r.empty()) return 1e300;
    double l = (P_.position[r.front()] - here_).norm() + (P_.position[r.back()] - to).norm();
    for (std::size_t i = 1; i < r.size(); ++i) l += (P_.position[r[i]] - P_.position[r[i - 1]]).norm();
    return l;
  }

  void connect(const Vec3& to, int to_face, Path_tag tag) {
    if (here_face_ < 0) return;
    here_face_ = holding_face(here_face_, here_);
    to_face = holding_face(to_face, to);
    retag_last(tag);
    const Curve_location a = curves_.locate(here_face_, here_), b = curves_.locate(to_face, to);
    double along = 1e300;
    if (a.distance <= on_curve_ && b.distance <= on_curve_ && a.curve == b.curve) {
      along = curves_.arc_length(a, b);
      if (along <= 2 * (to - here_).norm() + 2 * c_) return follow_curve(a, b, tag);
    }
    // a straight move that keeps the clearance is the shortest route there is (and
    // saves a mesh search: partial lanes end inside the cell, away from the curves)
    if (straight_move(here_face_, here_, to, to_face, way_)) {
      for (const Vec3& x : way_) emit(x, tag);
      return;
    }
    const int r_from = router_.nearest_allowed_corner(here_face_, here_);
    const int r_to = router_.nearest_allowed_corner(to_face, to);
    const std::vector<int> r = router_.route(r_from, r_to);
    if (along < route_length(r, to)) return follow_curve(a, b, tag);
    if (r.empty()) return pass_neck(r_from, r_to, to);
    if (estimating_) {
      for (int v : r) emit(P_.position[v], tag);
      return;
    }
    pull_straight(r, to, to_face, tag);
  }

  // The free space at the clearance is disconnected here (a neck narrower than twice
  // the clearance): go through the neck along its middle, never outside.
  void pass_neck(int r_from, int r_to, const Vec3& to) {
    const std::vector<int> n = space_.narrow_router().route(r_from, r_to);
    if (n.empty()) { warnings_.push_back("no route inside the domain; joined straight"); return; }
    ++out_.narrow_passages;
    out_.narrow_passage_length += route_length(n, to);
    retag_last(Path_tag::passage);
    for (int v : n) emit(P_.position[v], Path_tag::passage);
  }

  // Pull the route straight. From each point, the farthest later point of the
  // route that a straight segment reaches while keeping the clearance, with the
  // segment's edge crossings so that every point shares a face with the next.
  // Galloping then bisection over the later points: O(log n) straight walks per point
  // instead of one per candidate. Visibility is nearly monotone along a shortest
  // route, so this finds the farthest visible point or one close to it.
  void pull_straight(const std::vector<int>& r, const Vec3& to, int to_face, Path_tag tag) {
    std::vector<Vec3> pts{here_};
    std::vector<int> pf{here_face_};
    for (int v : r) { pts.push_back(P_.position[v]); pf.push_back(P_.vertex_faces[v].front()); }
    pts.push_back(to);
    pf.push_back(to_face);
    std::vector<Vec3> crossings, trial;
    auto visible = [&](std::size_t i, std::size_t j) { return straight_move(pf[i], pts[i], pts[j], pf[j], trial); };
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
  }

  // Perimeter pass: the first time the path reaches a clearance curve it goes once
  // round it, so the disk sweeps the band along the boundary that the lanes' ends and
  // the turns (which take every other gap) leave.
  void sweep_perimeter(const Curve_location& a) {
    swept_[a.curve] = 1;
    retag_last(Path_tag::perimeter);
    emit(a.point, Path_tag::perimeter);
    curves_.loop(a, way_);
    for (const Vec3& q : way_) emit(q, Path_tag::perimeter);
    emit(a.point, Path_tag::perimeter);
    here_ = a.point;
    here_face_ = a.face;
  }

  void sweep_if_new() {
    if (curves_.empty() || here_face_ < 0) return;
    const Curve_location a = curves_.locate(here_face_, here_);
    if (a.distance <= on_curve_) {
      if (!swept_[a.curve]) sweep_perimeter(a);
      return;
    }
    // A lane end short of the clearance curve (lane_end_reach_): the nearest curve not
    // yet swept within that reach is reached straight, swept, and the path goes on
    // from there.
    if (!(lane_end_reach_ > 0) || !(dist_(here_) <= c_ + 1.05 * lane_end_reach_ + on_curve_)) return;
    Curve_location best;
    for (std::size_t ci = 0; ci < curves_.size(); ++ci)
      if (!swept_[ci]) {
        const Curve_location b = curves_.nearest_on(int(ci), here_);
        if (b.distance < best.distance) best = b;
      }
    if (!(best.distance <= 1.05 * lane_end_reach_ + on_curve_)) return;
    connect(best.point, best.face, Path_tag::perimeter);
    here_ = best.point;
    here_face_ = best.face;
    sweep_perimeter(best);
  }

  const Mesh_arrays& P_;
  const Boundary_distance& dist_;
  double c_;
  bool planar_;
  std::vector<std::string>& warnings_;
  Path_space& space_;
  Mesh_router& router_;
  const Clearance_curves& curves_;
  double on_curve_;
  double lane_end_reach_; // how far short of the clearance curves the lanes end
  std::vector<char> swept_;
  std::vector<Vec3> way_;
  Assembled_path out_;
  bool estimating_ = false;  // (move_length: routes not pulled straight)
  Vec3 here_ = Vec3::Zero();
  int here_face_ = -1;
  int pass_now_ = -1;
};

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_PATH_ASSEMBLY_H
