// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_MISSED_POINT_SPURS_H
#define CGAL_QD_INTERNAL_MISSED_POINT_SPURS_H

// Spurs to the points near the boundary that the assembled path misses (planar
// domains, guaranteed mode).
//
// The perimeter pass drives the clearance curve as the mesh resolves it: a polyline
// through the edge crossings of d = c, d interpolated linearly on the edges. Where
// the free space is a tongue narrower than an edge or two (the end of a corridor
// about 2c wide: sample_2.dat), d rises above c between the vertices but not at
// them, the curve stops short of the tongue's tip by up to a tool radius, and the
// points beyond are missed although a disk inside the domain reaches them. So after
// the path is assembled, every vertex and face centroid within c + 2 delta of the
// boundary that lies farther than delta from the path gets a witness: a point q
// within delta of it whose exact distance to the boundary is at least c. The
// path goes from its point nearest to q straight to q, keeping the clearance, and
// back (a spur, tagged as a turn); where no straight move keeps it (a curved
// tongue), bent at points of the free space between them. Points that a spur of
// this round already covers get none. A point with no witness is one no disk inside
// the domain reaches. Where the witnesses are a sliver (a tongue's tip, a rounded
// corner: sample_2.dat's flat plan missed 5 points so), rings of candidates round
// the point miss them; the witness search also climbs the distance to the boundary
// from the point, within the disk round it, and for the points the point check
// takes it searches as far as that check's tolerance.
// The same curve cuts every convex corner of the exact offset (the corner lies
// inside a face), so the points within 0.98 delta of each offset corner, towards
// the domain's corner, are checked too, with the offset corner itself (a little
// farther in) as a witness: the rings of candidate witnesses round a point miss the
// small region of witnesses such a point has. When the coverage is measured on
// another mesh of the domain than the plan's (islands meshed through, the flat
// foliation's rectangle), that mesh's points are checked as well
// (`Spur_options::extra_points`).

#include <CGAL_QD/internal/boundary_loops.h>
#include <CGAL_QD/internal/mesh_arrays.h>
#include <CGAL_QD/internal/path_routing.h>
#include <CGAL_QD/internal/segment_proximity.h>
#include <CGAL_QD/path.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// The faces of a planar mesh by a uniform grid over their bounding boxes: which
/// face holds a point.
class Face_grid {
public:
  explicit Face_grid(const Mesh_arrays& A) : A_(A) {
    lo_ = {1e300, 1e300};
    std::array<double, 2> hi = {-1e300, -1e300};
    for (const Vec3& p : A.position) {
      lo_ = {std::min(lo_[0], p.x()), std::min(lo_[1], p.y())};
      hi = {std::max(hi[0], p.x()), std::max(hi[1], p.y())};
    }
    const double extent = std::max(hi[0] - lo_[0], hi[1] - lo_[1]);
    cell_ = std::max({2 * A.mean_edge_length, extent / 4096, 1e-300});
    nx_ = std::max<std::int64_t>(1, std::int64_t((hi[0] - lo_[0]) / cell_) + 1);
    ny_ = std::max<std::int64_t>(1, std::int64_t((hi[1] - lo_[1]) / cell_) + 1);
    std::vector<std::pair<std::int64_t, int>> entries;
    for (int f = 0; f < A.num_faces(); ++f) {
      double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
      for (int k = 0; k < 3; ++k) {
        const Vec3& p = A.position[A.corner[f][k]];
        x0 = std::min(x0, p.x()); y0 = std::min(y0, p.y());
        x1 = std::max(x1, p.x()); y1 = std::max(y1, p.y());
      }
      for (std::int64_t i = index(x0, 0); i <= index(x1, 0); ++i)
        for (std::int64_t j = index(y0, 1); j <= index(y1, 1); ++j) entries.push_back({i * ny_ + j, f});
    }
    std::sort(entries.begin(), entries.end());
    start_.assign(std::size_t(nx_ * ny_ + 1), 0);
    for (const auto& e : entries) ++start_[std::size_t(e.first + 1)];
    for (std::size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
    faces_.reserve(entries.size());
    for (const auto& e : entries) faces_.push_back(e.second);
  }

  /// A face that holds p, or -1.
  int face_of(const Vec3& p) const {
    const std::int64_t i = index(p.x(), 0), j = index(p.y(), 1);
    const std::size_t c = std::size_t(i * ny_ + j);
    for (std::size_t k = start_[c]; k < start_[c + 1]; ++k)
      if (point_in_face(A_, faces_[k], p)) return faces_[k];
    return -1;
  }

private:
  std::int64_t index(double v, int axis) const {
    const std::int64_t n = axis == 0 ? nx_ : ny_;
    return std::clamp<std::int64_t>(std::int64_t(std::floor((v - lo_[axis]) / cell_)), 0, n - 1);
  }

  const Mesh_arrays& A_;
  std::array<double, 2> lo_;
  double cell_ = 1;
  std::int64_t nx_ = 1, ny_ = 1;
  std::vector<std::size_t> start_;
  std::vector<int> faces_;
};

struct Spur_options {
  double delta = 0;       ///< tool radius
  double clearance = 0;   ///< c
  double reach = 0;       ///< a witness lies within this of its point: delta
  double missed_beyond = 0; ///< a point farther than this from the path is missed: delta (1 + 0.01)
  std::size_t max_spurs = 100000;
  /// More points to check where they lie in the free space: those of another mesh of
  /// the domain, on which the coverage is measured (its vertices and face centroids
  /// are not this mesh's when the plan ran on a mesh with islands meshed through).
  std::vector<Vec3> extra_points;
};

/// What `add_spurs_to_missed_points` did.
struct Spur_report {
  std::size_t spurs = 0;
  std::size_t missed = 0;        ///< points found missed (the spurs' targets, or not reached)
  std::size_t not_reached = 0;   ///< missed points whose witness no straight spur reaches
  double length = 0;
};

/// Adds spurs to `path` (and to `segment_pass`, -1 on them) towards the points of the
/// free-space mesh `P` near the boundary that it misses (see above). Planar meshes.
inline Spur_report add_spurs_to_missed_points(const Mesh_arrays& P, const Boundary_distance& dist,
                                              const Spur_options& opt, Coverage_path& path,
                                              std::vector<int>& segment_pass) {
  Spur_report R;
  // (before the path is split among robots: a spur stays with the point it leaves from)
  if (path.points.size() < 2 || dist.empty() || !(opt.delta > 0) || !path.robot_begin.empty()) return R;
  const std::array<double, 6> box = bounding_box(P);
  std::vector<Seg3d> segs;
  std::vector<std::size_t> seg_start; // the path point each segment starts at
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
    if (!path.has_segment(i)) continue;
    const Point_3 &a = path.points[i], &b = path.points[i + 1];
    segs.push_back({{a.x(), a.y(), a.z()}, {b.x(), b.y(), b.z()}});
    seg_start.push_back(i);
  }
  // (gaps beyond twice the radius are not needed: a witness is within the radius)
  const double cap = 2 * opt.delta;
  const Segment_distance to_path(segs, cap, box, opt.missed_beyond);
  const Segment_grid near_path(segs, cap, cap, box);
  const double band = opt.clearance + 2 * opt.delta;

  // the missed points with their witnesses, each with the path point it is reached from
  // (`way`: from the path point to the witness, every edge crossing and bend, the
  // witness last; `bends`: the bends and the witness)
  struct Target { std::size_t at; std::vector<Vec3> way, bends; };
  std::vector<Target> targets;
  std::vector<Seg3d> spur_segs; // the spurs so far (few): a point they cover needs none
  auto near_spur = [&](const Vec3& p) {
    const Vec3d q = {p.x(), p.y(), p.z()};
    for (const Seg3d& s : spur_segs)
      if (sq_dist_point_segment(q, s) <= opt.missed_beyond * opt.missed_beyond) return true;
    return false;
  };
  // The convex corners of the boundary: the offset's corner o (c from both edges),
  // and a witness for the points round it, the corner of the offset a little farther
  // in. The rings of witnesses tried below can miss the small region of witnesses
  // that a point near o has.
  struct Offset_corner { Vec3 o, witness; double towards_corner; };
  std::vector<Offset_corner> corners;
  for (const Array_loop& loop : boundary_loops(P, true)) {
    const std::size_t n = loop.vertices.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3& u = P.position[std::size_t(loop.vertices[(k + n - 1) % n])];
      const Vec3& v = P.position[std::size_t(loop.vertices[k])];
      const Vec3& w = P.position[std::size_t(loop.vertices[(k + 1) % n])];
      const Vec3 e1 = v - u, e2 = w - v;
      const double l1 = e1.norm(), l2 = e2.norm();
      if (!(l1 > 0) || !(l2 > 0)) continue;
      // the surface is on the left: a left turn of more than 10 degrees is a convex corner
      const double turn = (e1.x() * e2.y() - e1.y() * e2.x()) / (l1 * l2);
      if (!(turn > std::sin(10 * M_PI / 180))) continue;
      const Vec3 n1(-e1.y() / l1, e1.x() / l1, 0), n2(-e2.y() / l2, e2.x() / l2, 0);
      const Vec3 o = v + (opt.clearance / (1 + n1.dot(n2))) * (n1 + n2);
      const Vec3 to_v = v - o;
      if (!(to_v.norm() > 0)) continue;
      corners.push_back({o, v + (opt.clearance * (1 + 2e-3) / (1 + n1.dot(n2))) * (n1 + n2),
                         std::atan2(to_v.y(), to_v.x())});
    }
  }
  const Face_grid faces(P);
  const double c_kept = opt.clearance * (1 - 5e-3);
  auto piece_keeps_clearance = [&](const Vec3& x, const Vec3& y) { return dist.keeps_along(x, y, c_kept); };
  const double want = opt.clearance * (1 + 1e-3); // a witness's clearance
  // A point of the free space within reach of p, if there is one: p pushed away from
  // its nearest boundary point onto the level set just beyond c (a few steps round a
  // convex corner, where the nearest boundary point changes), then, if that is not
  // free or too far (a tongue narrower than 2c there), the distance climbed within
  // the disk of radius reach round p (its largest value lies along the tongue's axis)
  // from the better of that point and `start` (the best point of the rings round p).
  // Every step stays on the mesh: the distance grows outside the domain too. A point
  // on the boundary has no direction away from it: it starts from `start`.
  auto on_mesh = [&](const Vec3& q) { return faces.face_of(q) >= 0; };
  auto free_point_near = [&](const Vec3& p, double reach, const Vec3& start) {
    Vec3 q = dist(p) > 1e-3 * opt.clearance ? p : start, foot = Vec3::Zero();
    for (int step = 0; step < 12; ++step) {
      const double d = dist.nearest(q, foot);
      if (d >= want || !(d > 0)) break;
      const Vec3 t = foot + (opt.clearance * (1 + 2e-3) / d) * (q - foot);
      if (!on_mesh(t)) break;
      q = t;
    }
    if ((q - p).norm() > reach) q = p + (reach / (q - p).norm()) * (q - p);
    double d = dist(q);
    if (!on_mesh(q) || dist(start) > d) { q = start; d = dist(q); }
    // (a pattern search, not the gradient: on the tongue's axis the gradient flips
    // from side to side, and the distance grows along the axis; from within a ring
    // spacing of the rings' best, so a few steps)
    double h = 0.1 * reach;
    for (int it = 0; it < 24 && d < want && h > 2e-3 * reach; ++it) {
      Vec3 next = q;
      double next_d = d;
      for (int k = 0; k < 8; ++k) {
        const double th = 2 * M_PI * k / 8.0;
        Vec3 t = q + h * Vec3(std::cos(th), std::sin(th), 0);
        if ((t - p).norm() > reach) t = p + (reach / (t - p).norm()) * (t - p);
        const double dt = dist(t);
        if (dt > next_d && on_mesh(t)) { next = t; next_d = dt; }
      }
      if (next_d > d) { q = next; d = next_d; }
      else h *= 0.5;
    }
    return q;
  };
  std::vector<Vec3> crossings;
  // The way from a (in face f) to w that keeps the clearance, appended to t's:
  // straight, or else bent at the free space's point nearest the middle, up to
  // `depth` halvings (a spur into a curved tongue). False, and t as it was, if there
  // is none.
  std::function<bool(int, const Vec3&, const Vec3&, int, Target&)> spur_way =
      [&](int f, const Vec3& a, const Vec3& w, int depth, Target& t) {
        crossings.clear();
        if (walk_segment(P, f, a, w, crossings, piece_keeps_clearance)) {
          t.way.insert(t.way.end(), crossings.begin(), crossings.end());
          t.way.push_back(w);
          t.bends.push_back(w);
          return true;
        }
        if (depth == 0) return false;
        const Vec3 mid = 0.5 * (a + w);
        const Vec3 m = free_point_near(mid, 0.5 * (w - a).norm(), mid);
        const int fm = faces.face_of(m);
        if (fm < 0 || !(dist(m) >= want)) return false;
        const std::size_t mark = t.way.size(), bends = t.bends.size();
        if (spur_way(f, a, m, depth - 1, t) && spur_way(fm, m, w, depth - 1, t)) return true;
        t.way.resize(mark);
        t.bends.resize(bends);
        return false;
      };
  // The distance from p to the path (capped), and a spur to p if it is missed; a
  // negative value for a point outside the band.
  bool counted = true;
  // (`near_corner`: p is a point the corners' witnesses are for: a probe round a
  // corner, or another mesh's point)
  // (`face`: a face of P that holds p, or -1. Many points are beyond the band, settled
  // without a distance: Boundary_distance::surely_at_least)
  auto check = [&](const Vec3& p, int face, bool near_corner = false) -> double {
    if (R.spurs >= opt.max_spurs) return -1;
    if (dist.surely_at_least(p, face, band)) return -1;
    const double gap = to_path(p); // (then the path: most points are covered, and it is the cheaper query)
    if (gap <= opt.missed_beyond) return gap;
    if (!(dist(p) < band)) return -1;
    if (near_spur(p)) return gap;
    // the witness nearest to the path among: points on rings round p, the offset
    // corners, p's nearest point of the free space (where the witnesses are a
    // sliver, at a tongue's tip or a rounded corner, the rings miss it)
    Vec3 best = p;
    double best_gap = 1e300, ring_most = -1; // (the largest distance to the boundary on the rings)
    Vec3 ring_best = p;                         // (where, on the mesh)
    for (int r = 0; r <= 8; ++r) {
      const double radius = opt.reach * r / 8.0;
      for (int k = 0; k < (r == 0 ? 1 : 24); ++k) {
        const double th = 2 * M_PI * k / 24.0;
        const Vec3 q = p + radius * Vec3(std::cos(th), std::sin(th), 0);
        const double dq = dist(q);
        if (!(dq > ring_most || dq >= want) || !on_mesh(q)) continue;
        if (dq > ring_most) { ring_most = dq; ring_best = q; }
        if (!(dq >= want)) continue;
        const double g = to_path(q);
        if (g < best_gap) { best_gap = g; best = q; }
      }
    }
    for (const Offset_corner& k : corners) // (few, and only missed points get here)
      if (near_corner && ((k.witness - p).norm() <= opt.reach && dist(k.witness) >= opt.clearance * (1 + 1e-3))) {
        const double g = to_path(k.witness);
        if (g < best_gap) { best_gap = g; best = k.witness; }
      }
    // Every point of the disk (of radius 1.008 reach at most) is within 0.15 reach of
    // a ring point, and the distance is 1-Lipschitz: below this bound on the rings
    // there is no witness to climb to (most points that get here are in tongues no
    // disk enters).
    // Only for the points the point check takes (the measures' mesh's, or this one's
    // when the measures take it), and as far as its tolerance: the others are a
    // denser sample of the same places, and the climb costs up to 200 queries.
    const bool measured = near_corner || opt.extra_points.empty();
    if (measured && ring_most >= 0 && ring_most + 0.16 * opt.reach >= want) {
      const Vec3 q = free_point_near(p, std::min(opt.reach * (1 + 8e-3), 0.999 * opt.missed_beyond), ring_best);
      if (dist(q) >= want) {
        const double g = to_path(q);
        if (g < best_gap) { best_gap = g; best = q; }
      }
    }
    if (!(best_gap < 1e300)) return gap; // no disk inside the domain reaches p
    ++R.missed;
    // from the nearest path points, straight, keeping the clearance (up to 16 tries)
    std::vector<std::pair<double, std::size_t>> from;
    const Vec3d wq = {best.x(), best.y(), best.z()};
    near_path.for_each_candidate(wq, [&](std::uint32_t s) {
      const double d2 = sq_dist_point_segment(wq, segs[s]);
      if (d2 <= cap * cap) from.push_back({d2, s});
    });
    std::sort(from.begin(), from.end());
    from.erase(std::unique(from.begin(), from.end()), from.end());
    if (from.size() > 16) from.resize(16);
    // straight from the nearest, else bent from the 4 nearest
    for (const int depth : {0, 3})
      for (std::size_t k = 0; k < from.size() && (depth == 0 || k < 4); ++k)
        for (const std::size_t i : {seg_start[from[k].second], seg_start[from[k].second] + 1}) {
          const Vec3 a(path.points[i].x(), path.points[i].y(), path.points[i].z());
          const int f = faces.face_of(a);
          if (f < 0 || !(dist(a) >= c_kept)) continue;
          Target t{i, {}, {}};
          if (!spur_way(f, a, best, depth, t)) continue;
          Vec3 x = a;
          for (const Vec3& y : t.bends) {
            spur_segs.push_back({{x.x(), x.y(), x.z()}, {y.x(), y.y(), y.z()}});
            R.length += 2 * (y - x).norm();
            x = y;
          }
          targets.push_back(std::move(t));
          ++R.spurs;
          return gap;
        }
    if (counted) ++R.not_reached;
    return gap;
  };
  // the check points of check_point_coverage (vertices, centroids), and more of them
  // (edge midpoints, points near each corner), since the point check may run on
  // another mesh of the domain
  for (int v = 0; v < P.num_vertices(); ++v) // (the free space keeps the vertices inside islands, faceless)
    if (!P.vertex_faces[std::size_t(v)].empty()) check(P.position[std::size_t(v)], P.vertex_faces[std::size_t(v)].front());
  // (not counted in `not_reached`, nor the probes round the corners below: such a
  // point near a tongue's tip or a corner in a neck can lie where no straight spur
  // reaches, and the point check then counts it unreachable)
  counted = false;
  for (const Vec3& p : opt.extra_points) {
    if (dist.surely_at_least(p, -1, band)) continue;
    const int f = faces.face_of(p);
    if (f >= 0) check(p, f, true);
  }
  counted = true;
  for (int f = 0; f < P.num_faces(); ++f) {
    const Vec3 g = P.centroid(f);
    // the face's other points are within its centroid's gap plus its size of the path
    double size = 0;
    for (int k = 0; k < 3; ++k) size = std::max(size, (P.position[P.corner[f][k]] - g).norm());
    if (dist.surely_at_least(g, f, band + size)) continue; // (the whole face beyond the band)
    const double gap = check(g, f);
    const bool covered = gap >= 0 && gap + size <= opt.missed_beyond;
    if (covered || !(dist(g) < band + size)) continue;
    for (int k = 0; k < 3; ++k) {
      const Vec3& a = P.position[P.corner[f][k]];
      const Vec3& b = P.position[P.corner[f][(k + 1) % 3]];
      check(0.5 * (a + b), f);
      check(0.5 * (a + g), f);
    }
  }
  // and the reachable points nearest each convex corner: the clearance curve as the
  // mesh resolves it cuts the corner of the exact offset o, the perimeter pass with it
  counted = false;
  for (const Offset_corner& k : corners)
    for (double da : {0.0, -0.4, 0.4, -0.8, 0.8})
      check(k.o + 0.98 * opt.reach * Vec3(std::cos(k.towards_corner + da), std::sin(k.towards_corner + da), 0), -1, true);
  if (targets.empty()) return R;

  // the path again, with each spur after the point it leaves from (in path order)
  std::stable_sort(targets.begin(), targets.end(), [](const Target& a, const Target& b) { return a.at < b.at; });
  Coverage_path out;
  std::vector<int> pass;
  auto push = [&](const Point_3& p, Path_tag tag, int ps) {
    out.points.push_back(p);
    out.tags.push_back(tag);
    pass.push_back(ps);
  };
  std::size_t t = 0;
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    push(path.points[i], path.tags[i], segment_pass[i]);
    for (; t < targets.size() && targets[t].at == i; ++t) {
      std::vector<Point_3> way;
      for (const Vec3& x : targets[t].way) way.push_back(Point_3(x.x(), x.y(), x.z()));
      // out and back: the point it left from ends the spur, and the path goes on as it was
      out.tags.back() = Path_tag::turn;
      pass.back() = -1;
      for (const Point_3& q : way) push(q, Path_tag::turn, -1);
      for (std::size_t k = way.size() - 1; k-- > 0;) push(way[k], Path_tag::turn, -1);
      push(path.points[i], path.tags[i], segment_pass[i]);
    }
  }
  path = std::move(out);
  segment_pass = std::move(pass);
  return R;
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_MISSED_POINT_SPURS_H
