// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_MESH_POLYGON_DOMAIN_H
#define CGAL_QD_MESH_POLYGON_DOMAIN_H

/// \file mesh_polygon_domain.h
/// A `Polygon_domain` to a triangle mesh in the plane z = 0, with CGAL's
/// constrained Delaunay mesher (Shewchuk-style refinement with a minimum-angle
/// and a maximum-edge criterion). The mesh is what the harmonic and holomorphic
/// stages consume, so besides quality it has to satisfy one condition of their
/// own (DESIGN.md §3): no triangle may have all three vertices on the boundary
/// unless all three of its edges are boundary edges, because on such a triangle
/// every Dirichlet solution u_k is constant on each vertex's loop and its
/// piecewise-linear gradient, hence Φ, can vanish. Delaunay refinement leaves
/// exactly such triangles at convex corners (the two neighbours of a square
/// corner and the corner itself); they are split here.

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/polygon_domain.h>
#include <CGAL_QD/internal/segment_proximity.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_vertex_base_2.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <functional>
#include <memory>
#include <type_traits>
#include <vector>

namespace CGAL_QD {

/// \brief Parameters of `mesh_polygon_domain()`.
struct Polygon_meshing_options {
  /// Upper bound on every edge length, in the domain's units. 0 chooses it from
  /// `target_faces`.
  double max_edge = 0;
  /// Approximate number of triangles wanted when `max_edge` is 0. The result is
  /// within about 15 % of it unless the boundary alone needs more triangles
  /// (many short boundary edges).
  std::size_t target_faces = 20000;
  /// CGAL's shape bound B: triangles are refined until sin²(smallest angle) ≥ B.
  /// 0.125 (about 20.7°) is the largest value for which refinement is proven to
  /// terminate; larger values are refused.
  double angle_bound = 0.125;
  /// Rounds of "split every triangle with three boundary vertices at its
  /// centroid, then refine again" before the remaining ones are split without
  /// refinement (see `internal::refine_domain_cdt`). Typical domains need 1.
  std::size_t max_boundary_fix_rounds = 4;
  /// Closed polylines inside the domain (each a simple ring, off the boundary and
  /// off each other) whose edges become edges of the mesh, with their insides
  /// meshed: the islands of `split_islands()`. They are not validated beyond that.
  std::vector<std::vector<Point_2>> constraint_rings;
  /// Mesh from the tool (DESIGN.md §3b, remedy 6): > 0, the radius δ of the tool
  /// the mesh is for. Edges are then at most δ/2 within 2δ of the boundary and of
  /// the constraint rings (where the clearance curves and the perimeter passes run),
  /// and grow from there at half the distance, up to the interior bound (`max_edge`,
  /// or the uniform edge of `target_faces`, without its count correction).
  double tool_radius = 0;
  /// With `tool_radius`: the part of the meshed region the tool works in, when it is
  /// not all of it (the flat foliation's rectangle round a field, a field with its
  /// islands meshed through). The δ/2 band then runs along this domain's rings, on
  /// its inside only; beyond them the edges grow from δ/2 at half the distance (the
  /// lanes there are cut away, and the rectangle maps are linear on any mesh).
  /// Empty (no outer ring): the band is along every ring, on both sides.
  Polygon_domain tool_domain;
  /// Refine where two rings (the outer ring and a hole, or two holes) come closer
  /// than four edges: at least `gap_edges` edges across every such gap, graded at
  /// half the distance. A gap narrower than a triangle joins the two rings in the
  /// piecewise-linear forms, and the zeros between them are lost (7 holes: 10 zeros
  /// instead of 12 on a 20 000-face mesh). 0 switches it off.
  double gap_edges = 4;
};

namespace internal {

using Mesh_vb = CGAL::Triangulation_vertex_base_2<Kernel>;
using Mesh_fb = CGAL::Delaunay_mesh_face_base_2<Kernel>;
using Mesh_tds = CGAL::Triangulation_data_structure_2<Mesh_vb, Mesh_fb>;
using Mesh_cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Mesh_tds>;
using Mesh_criteria = CGAL::Delaunay_mesh_size_criteria_2<Mesh_cdt>;

/// Guard against a bound that would ask for more triangles than anyone can use
/// (a typo in the units, say max_edge in metres on a domain in millimetres).
constexpr double max_polygon_mesh_faces = 5.0e7;

/// A point strictly inside a simple ring, used as the mesher's seed that marks
/// the hole's triangles as outside the domain. The centroid would do for convex
/// holes only; this takes the midpoint of the widest interior interval on a
/// horizontal line through the widest slab between vertex heights, which avoids
/// every vertex and so crosses the boundary an even number of times.
inline Point_2 interior_point(const std::vector<Point_2>& ring, std::size_t hole_index)
{
  std::vector<double> ys;
  for (const Point_2& p : ring) ys.push_back(p.y());
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  std::size_t best = 0;
  for (std::size_t i = 1; i + 1 < ys.size(); ++i)
    if (ys[i + 1] - ys[i] > ys[best + 1] - ys[best]) best = i;
  const double y = 0.5 * (ys[best] + ys[best + 1]);
  std::vector<double> xs;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point_2& a = ring[i];
    const Point_2& b = ring[(i + 1) % n];
    if ((a.y() < y) != (b.y() < y)) xs.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
  }
  std::sort(xs.begin(), xs.end());
  Point_2 seed(0, 0);
  double widest = -1;
  for (std::size_t i = 0; i + 1 < xs.size(); i += 2)
    if (xs[i + 1] - xs[i] > widest) {
      widest = xs[i + 1] - xs[i];
      seed = Point_2(0.5 * (xs[i] + xs[i + 1]), y);
    }
  if (widest <= 0 || CGAL::bounded_side_2(ring.begin(), ring.end(), seed, Kernel()) != CGAL::ON_BOUNDED_SIDE)
    throw numerical_failure("could not find a point inside hole " + std::to_string(hole_index) +
                            " to mark it empty (is the hole thinner than rounding error?)");
  return seed;
}

/// The triangles that DESIGN.md §3 forbids: three boundary vertices but at
/// least one interior edge. Returns one split point per such triangle: its
/// centroid, or (`use_edge_midpoints`) the midpoint of its longest interior
/// edge, deduplicated (two such triangles can share that edge).
inline std::vector<Point_2> boundary_triangle_splits(const Mesh_cdt& cdt, bool use_edge_midpoints)
{
  std::vector<Point_2> splits;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    bool all_on_boundary = true;
    for (int i = 0; i < 3 && all_on_boundary; ++i)
      all_on_boundary = cdt.are_there_incident_constraints(f->vertex(i));
    if (!all_on_boundary) continue;
    int longest = -1;
    double longest_sq = -1;
    for (int i = 0; i < 3; ++i) {
      if (f->is_constrained(i)) continue;
      const double sq = CGAL::squared_distance(f->vertex(Mesh_cdt::cw(i))->point(),
                                               f->vertex(Mesh_cdt::ccw(i))->point());
      if (sq > longest_sq) { longest_sq = sq; longest = i; }
    }
    if (longest < 0) continue; // a triangle bounded by constraints only is a whole loop
    if (use_edge_midpoints)
      splits.push_back(CGAL::midpoint(f->vertex(Mesh_cdt::cw(longest))->point(),
                                      f->vertex(Mesh_cdt::ccw(longest))->point()));
    else
      splits.push_back(CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()));
  }
  std::sort(splits.begin(), splits.end());
  splits.erase(std::unique(splits.begin(), splits.end()), splits.end());
  return splits;
}

/// Delaunay refinement with an edge bound that varies over the domain: a triangle is
/// too big when its longest edge exceeds `size` at its centroid. The shape test is
/// CGAL's (`Delaunay_mesh_size_criteria_2`, of which this is the graded form).
template <class CDT>
class Graded_size_criteria_2 : public CGAL::Delaunay_mesh_size_criteria_2<CDT> {
  using Size_base = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
  using Traits = typename CDT::Geom_traits;

public:
  using Quality = typename Size_base::Quality;
  using Size = std::function<double(double, double)>;

  Graded_size_criteria_2(double aspect_bound, Size size, const Traits& traits = Traits())
      : CGAL::Delaunay_mesh_criteria_2<CDT>(aspect_bound, traits), Size_base(aspect_bound, 1.0, traits),
        size_(std::move(size)) {}

  class Is_bad : public Size_base::Is_bad {
  public:
    Is_bad(double aspect_bound, const Size& size, const Traits& traits)
        : Size_base::Is_bad(aspect_bound, 1.0, traits), size_(size) {}
    CGAL::Mesh_2::Face_badness operator()(const Quality q) const { return Size_base::Is_bad::operator()(q); }
    CGAL::Mesh_2::Face_badness operator()(const typename CDT::Face_handle& fh, Quality& q) const {
      const auto& pa = fh->vertex(0)->point();
      const auto& pb = fh->vertex(1)->point();
      const auto& pc = fh->vertex(2)->point();
      std::array<double, 3> l = {CGAL::to_double(CGAL::squared_distance(pb, pc)),
                                 CGAL::to_double(CGAL::squared_distance(pc, pa)),
                                 CGAL::to_double(CGAL::squared_distance(pa, pb))};
      std::sort(l.begin(), l.end());
      const double h = size_((CGAL::to_double(pa.x()) + CGAL::to_double(pb.x()) + CGAL::to_double(pc.x())) / 3,
                             (CGAL::to_double(pa.y()) + CGAL::to_double(pb.y()) + CGAL::to_double(pc.y())) / 3);
      q.second = l[2] / (h * h);
      if (q.size() > 1) {
        q.first = 1;
        return CGAL::Mesh_2::IMPERATIVELY_BAD;
      }
      const double area = 2 * CGAL::to_double(CGAL::area(pa, pb, pc));
      q.first = area * area / (l[2] * l[1]);
      return q.sine() < this->B ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }

  private:
    Size size_;
  };

  Is_bad is_bad_object() const { return Is_bad(this->bound(), size_, this->traits); }

private:
  Size size_;
};

/// The edge bound of a mesh for a tool of radius `delta`: delta/2 within 2 delta of
/// the rings, then growing at half the distance, up to `interior`. With a `work`
/// domain (an outer ring), the rings are its own and the band is on its side only:
/// outside it the bound grows from delta/2 at once. The distance is asked of a grid
/// as wide as the distance beyond which the bound is `interior`: the refinement asks
/// it of every triangle it makes, and a closest-point query in an AABB tree made the
/// meshing of a field a third slower.
inline std::function<double(double, double)> tool_size_field(const Polygon_domain& d,
                                                              const std::vector<std::vector<Point_2>>& more_rings,
                                                              double delta, double interior,
                                                              const Polygon_domain& work = {}) {
  auto segments = std::make_shared<std::vector<Seg3d>>();
  // (one-sided: whether each segment's ends are reflex corners of `work`; the outer
  // ring is counterclockwise and the holes clockwise, the domain on their left)
  auto reflex_ends = std::make_shared<std::vector<std::array<bool, 2>>>();
  const bool one_sided = !work.outer.empty();
  std::array<double, 6> box = {1e300, 1e300, 0, -1e300, -1e300, 0};
  auto add = [&](const std::vector<Point_2>& r) {
    const std::size_t n = r.size();
    auto reflex = [&](std::size_t k) {
      const Point_2 &u = r[(k + n - 1) % n], &v = r[k], &w = r[(k + 1) % n];
      return (v.x() - u.x()) * (w.y() - v.y()) - (v.y() - u.y()) * (w.x() - v.x()) <= 0;
    };
    for (std::size_t i = 0; i < n; ++i) {
      const Point_2& a = r[i];
      const Point_2& b = r[(i + 1) % n];
      segments->push_back({{a.x(), a.y(), 0}, {b.x(), b.y(), 0}});
      if (one_sided) reflex_ends->push_back({reflex(i), reflex((i + 1) % n)});
      box = {std::min(box[0], a.x()), std::min(box[1], a.y()), 0, std::max(box[3], a.x()), std::max(box[4], a.y()), 0};
    }
  };
  if (one_sided) {
    add(work.outer);
    for (const auto& h : work.holes) add(h);
    for (const Point_2& p : d.outer) // (the grid spans the whole meshed region)
      box = {std::min(box[0], p.x()), std::min(box[1], p.y()), 0, std::max(box[3], p.x()), std::max(box[4], p.y()), 0};
  } else {
    add(d.outer);
    for (const auto& h : d.holes) add(h);
    for (const auto& r : more_rings) add(r);
  }
  const double near = std::min(0.5 * delta, interior), band = 2 * delta;
  const double reach = band + 2 * (interior - near); // near + (reach - band) / 2 = interior
  auto grid = std::make_shared<Segment_grid>(*segments, reach, reach, box);
  return [segments, reflex_ends, grid, near, band, reach, interior, one_sided](double x, double y) {
    const Vec3d q = {x, y, 0};
    double best = reach * reach;
    std::int64_t nearest = -1;
    grid->for_each_candidate(q, [&](std::uint32_t id) {
      const double d2 = sq_dist_point_segment(q, (*segments)[id]);
      if (d2 < best) { best = d2; nearest = id; }
    });
    const double s = std::sqrt(best);
    if (one_sided && nearest >= 0) {
      // outside: the nearest point is inside a segment with q on its right, or a
      // convex corner (whose nearest points outside form a wedge)
      const Seg3d& g = (*segments)[std::size_t(nearest)];
      const Vec3d e = sub3(g.b, g.a), w = sub3(q, g.a);
      const double t = dot3(w, e) / std::max(dot3(e, e), 1e-300);
      const bool inside = t <= 0   ? (*reflex_ends)[std::size_t(nearest)][0]
                          : t >= 1 ? (*reflex_ends)[std::size_t(nearest)][1]
                                   : e[0] * w[1] - e[1] * w[0] >= 0;
      if (!inside) return std::min(interior, near + 0.5 * s);
    }
    return std::min(interior, near + 0.5 * std::max(0.0, s - band));
  };
}

/// The edge bound near narrow gaps between rings: for each point p sampled along
/// a ring (every `max_edge` / 2) whose distance g to another ring is below
/// `gap_edges` × `max_edge`, at most g / `gap_edges` at p, growing at half the
/// distance from p; `max_edge` elsewhere. Empty (no point) when no gap is narrow.
class Gap_size_field {
public:
  Gap_size_field(const Polygon_domain& d, double max_edge, double gap_edges) : max_edge_(max_edge) {
    if (!(gap_edges > 0) || !(max_edge > 0)) return;
    using Segment = Kernel::Segment_3;
    using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_segment_primitive<Kernel, std::vector<Segment>::const_iterator>>>;
    std::vector<const std::vector<Point_2>*> rings{&d.outer};
    for (const auto& h : d.holes) rings.push_back(&h);
    if (rings.size() < 2) return;
    std::vector<std::vector<Segment>> segs(rings.size());
    for (std::size_t r = 0; r < rings.size(); ++r) {
      const auto& R = *rings[r];
      for (std::size_t i = 0; i < R.size(); ++i)
        segs[r].emplace_back(Point_3(R[i].x(), R[i].y(), 0), Point_3(R[(i + 1) % R.size()].x(), R[(i + 1) % R.size()].y(), 0));
    }
    std::vector<std::unique_ptr<Tree>> trees;
    for (auto& sg : segs) {
      trees.push_back(std::make_unique<Tree>(sg.cbegin(), sg.cend()));
      trees.back()->accelerate_distance_queries();
    }
    const double wide = gap_edges * max_edge;
    cell_ = 2 * max_edge; // a point's bound reaches max_edge within 2 max_edge of it
    for (std::size_t r = 0; r < rings.size(); ++r)
      for (const Segment& e : segs[r]) {
        const double len = std::sqrt(CGAL::to_double(e.squared_length()));
        const std::size_t m = std::min<std::size_t>(1u << 20, std::max<std::size_t>(1, std::size_t(std::ceil(len / (0.5 * max_edge)))));
        for (std::size_t k = 0; k < m; ++k) {
          const Point_3 p = e.source() + (e.target() - e.source()) * (double(k) / double(m));
          double g = std::numeric_limits<double>::infinity();
          for (std::size_t o = 0; o < rings.size(); ++o)
            if (o != r) g = std::min(g, std::sqrt(CGAL::to_double(trees[o]->squared_distance(p))));
          if (g < wide) add({CGAL::to_double(p.x()), CGAL::to_double(p.y()), g / gap_edges});
        }
      }
  }
  bool empty() const { return grid_.empty(); }
  double operator()(double x, double y) const {
    double h = max_edge_;
    const auto cx = std::int64_t(std::floor(x / cell_)), cy = std::int64_t(std::floor(y / cell_));
    for (std::int64_t i = cx - 1; i <= cx + 1; ++i)
      for (std::int64_t j = cy - 1; j <= cy + 1; ++j) {
        const auto it = grid_.find({i, j});
        if (it == grid_.end()) continue;
        for (const auto& [px, py, size] : it->second) h = std::min(h, size + 0.5 * std::hypot(x - px, y - py));
      }
    return h;
  }

private:
  void add(const std::array<double, 3>& p) {
    grid_[{std::int64_t(std::floor(p[0] / cell_)), std::int64_t(std::floor(p[1] / cell_))}].push_back(p);
  }
  double max_edge_, cell_ = 1;
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<std::array<double, 3>>> grid_;
};

/// Meshes a validated domain with edge bound `max_edge`: constraints, seeds,
/// refinement, then the boundary-triangle splits.
///
/// Why two kinds of split: a point inserted inside a corner triangle usually
/// lies in the diametral circle of a boundary edge at the corner (the midpoint
/// of the interior edge always does: one of its two angles is at least 90°), so
/// refinement splits that boundary edge and can rebuild a smaller corner
/// triangle, self-similarly, down to rounding error. The centroid followed by
/// refinement settles most corners in one round and keeps all of the mesher's
/// guarantees. Whatever is left after `max_boundary_fix_rounds` rounds is split
/// at the midpoint of its interior edge *without* refining again: a Delaunay
/// insertion only creates triangles incident to the new, interior, vertex, so
/// every insertion removes at least one offending triangle and creates none,
/// and this ends.
inline void refine_domain_cdt(const Polygon_domain& d, double max_edge, const Polygon_meshing_options& opt,
                              Mesh_cdt& cdt)
{
  cdt.clear();
  auto insert_ring = [&cdt](const std::vector<Point_2>& ring) {
    std::vector<Mesh_cdt::Vertex_handle> vh;
    vh.reserve(ring.size());
    for (const Point_2& p : ring) vh.push_back(cdt.insert(p));
    for (std::size_t i = 0; i < vh.size(); ++i) cdt.insert_constraint(vh[i], vh[(i + 1) % vh.size()]);
  };
  insert_ring(d.outer);
  std::vector<Point_2> seeds;
  for (std::size_t k = 0; k < d.holes.size(); ++k) {
    insert_ring(d.holes[k]);
    seeds.push_back(interior_point(d.holes[k], k + 1));
  }
  for (const auto& ring : opt.constraint_rings) insert_ring(ring);
  // seeds_are_in_domain = false: the seeds mark the holes as outside.
  const auto gaps = std::make_shared<Gap_size_field>(d, max_edge, opt.gap_edges);
  std::function<double(double, double)> tool;
  if (opt.tool_radius > 0) tool = tool_size_field(d, opt.constraint_rings, opt.tool_radius, max_edge, opt.tool_domain);
  auto refine = [&]() {
    if (opt.tool_radius > 0 || !gaps->empty()) {
      std::function<double(double, double)> size = [gaps](double x, double y) { return (*gaps)(x, y); };
      if (tool) size = [gaps, tool](double x, double y) { return std::min(tool(x, y), (*gaps)(x, y)); };
      const Graded_size_criteria_2<Mesh_cdt> graded(opt.angle_bound, size);
      CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), graded, false);
    } else {
      CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), Mesh_criteria(opt.angle_bound, max_edge), false);
    }
  };
  refine();
  for (std::size_t round = 0; round < opt.max_boundary_fix_rounds; ++round) {
    const std::vector<Point_2> splits = boundary_triangle_splits(cdt, false);
    if (splits.empty()) return;
    for (const Point_2& p : splits) cdt.insert(p);
    refine();
  }
  // Each pass removes at least one offending triangle (see above); the bound
  // only guards against a bug.
  const std::size_t max_passes = cdt.number_of_faces() + 1;
  for (std::size_t pass = 0;; ++pass) {
    const std::vector<Point_2> splits = boundary_triangle_splits(cdt, true);
    if (splits.empty()) return;
    if (pass == max_passes)
      throw numerical_failure("could not split the triangles with three boundary vertices (one is near " +
                              format_point(splits.front()) + ")");
    for (const Point_2& p : splits) cdt.insert(p);
    // New faces start outside the domain; mark again from the seeds.
    CGAL::Delaunay_mesher_2<Mesh_cdt, Mesh_criteria>::mark_facets(cdt, seeds.begin(), seeds.end(), false);
  }
}

inline std::size_t count_domain_faces(const Mesh_cdt& cdt)
{
  std::size_t n = 0;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) n += f->is_in_domain() ? 1 : 0;
  return n;
}

/// Refinement with an edge bound L gives edges between about L/2 and L rather
/// than all of length L, so it makes more triangles than area/(√3/4·L²): 2.17
/// times more, measured on the project's test domains from 2k to 20k triangles
/// (more on coarse meshes, where the boundary vertices dominate). The factor
/// gives the first guess; up to two corrections with F ∝ 1/L² then bring the
/// count within 15 % of the target when the boundary allows it.
constexpr double refinement_density_factor = 2.17;

inline void check_meshing_options(const Polygon_meshing_options& opt)
{
  if (!(opt.max_edge >= 0) || !std::isfinite(opt.max_edge))
    throw invalid_argument("max_edge must be a finite number >= 0 (0 = automatic), got " +
                           std::to_string(opt.max_edge));
  if (opt.max_edge == 0 && opt.target_faces == 0)
    throw invalid_argument("target_faces must be positive when max_edge is 0 (automatic)");
  if (!(opt.tool_radius >= 0) || !std::isfinite(opt.tool_radius))
    throw invalid_argument("tool_radius must be a finite number >= 0 (0 = no grading), got " +
                           std::to_string(opt.tool_radius));
  if (!(opt.gap_edges >= 0) || !std::isfinite(opt.gap_edges))
    throw invalid_argument("gap_edges must be a finite number >= 0 (0 = no refinement at narrow gaps), got " +
                           std::to_string(opt.gap_edges));
  if (!(opt.angle_bound >= 0 && opt.angle_bound <= 0.125))
    throw invalid_argument("angle_bound must be in [0, 0.125] (sin² of the smallest angle; 0.125 ≈ 20.7° is "
                           "the largest bound for which Delaunay refinement is known to terminate)");
}

} // namespace internal

/// \brief Triangulates a planar domain into `out`, which is cleared first.
///
/// Vertices get z = 0 and every face is oriented counterclockwise seen from +z.
/// The domain is validated (on a copy), so a hand-built domain gets the same
/// messages as one read from a file. Holes stay empty: each hole is marked by a
/// seed point inside it (`refine_Delaunay_mesh_2` with seeds outside the
/// domain). Every edge is at most `opt.max_edge` long (or the automatic bound
/// derived from `opt.target_faces`), every triangle not forced by a small input
/// angle has its smallest angle above asin(√B), and no triangle has three
/// boundary vertices and an interior edge (see the file comment).
///
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \param np optional `vertex_point_map` of `out` (default: its internal one)
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters,
          class = std::enable_if_t<!std::is_same<TriangleMesh, Polygon_meshing_options>::value>>
void mesh_polygon_domain(const Polygon_domain& domain, TriangleMesh& out,
                         const Polygon_meshing_options& opt = {},
                         const NamedParameters& np = CGAL::parameters::default_values())
{
  internal::check_meshing_options(opt);
  Polygon_domain d;
  d.outer = domain.outer;
  d.holes = domain.holes;
  validate_and_orient(d);
  const double area = d.area();

  internal::Mesh_cdt cdt;
  const double equilateral = std::sqrt(3.0) / 4.0;
  if (opt.max_edge > 0) {
    const double estimate = internal::refinement_density_factor * area / (equilateral * opt.max_edge * opt.max_edge);
    if (estimate > internal::max_polygon_mesh_faces) {
      std::ostringstream s;
      s << "max_edge " << opt.max_edge << " on a domain of area " << area << " would give about " << estimate
        << " triangles; choose a larger max_edge (it is in the units of the domain's coordinates)";
      throw invalid_argument(s.str());
    }
    internal::refine_domain_cdt(d, opt.max_edge, opt, cdt);
  } else if (opt.tool_radius > 0) {
    // the tool sets the size near the rings; the face target only the interior's
    const double edge = std::sqrt(internal::refinement_density_factor * area /
                                  (equilateral * static_cast<double>(std::max<std::size_t>(opt.target_faces, 1))));
    double perimeter = 0;
    auto add = [&](const std::vector<Point_2>& r) {
      for (std::size_t i = 0; i < r.size(); ++i) perimeter += std::sqrt(CGAL::to_double(CGAL::squared_distance(r[i], r[(i + 1) % r.size()])));
    };
    add(d.outer);
    for (const auto& h : d.holes) add(h);
    for (const auto& r : opt.constraint_rings) add(r);
    const double near = std::min(0.5 * opt.tool_radius, edge);
    const double estimate = internal::refinement_density_factor * std::min(area, 2 * opt.tool_radius * perimeter) /
                            (equilateral * near * near);
    if (estimate > internal::max_polygon_mesh_faces) {
      std::ostringstream s;
      s << "a mesh for a tool of radius " << opt.tool_radius << " along a boundary " << perimeter
        << " long would have about " << estimate << " triangles; the radius is too small for this domain";
      throw invalid_argument(s.str());
    }
    internal::refine_domain_cdt(d, edge, opt, cdt);
  } else {
    const double target = static_cast<double>(opt.target_faces);
    if (target > internal::max_polygon_mesh_faces)
      throw invalid_argument("target_faces " + std::to_string(opt.target_faces) + " is above the limit of " +
                             std::to_string(static_cast<std::size_t>(internal::max_polygon_mesh_faces)));
    double edge = std::sqrt(internal::refinement_density_factor * area / (equilateral * target));
    for (int attempt = 0;; ++attempt) {
      internal::refine_domain_cdt(d, edge, opt, cdt);
      const double faces = static_cast<double>(internal::count_domain_faces(cdt));
      const double ratio = faces / target;
      if (attempt == 2 || (ratio > 1 / 1.15 && ratio < 1.15)) break;
      edge *= std::sqrt(ratio);
    }
  }

  using Vpm = typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::type;
  using Out_point = typename boost::property_traits<Vpm>::value_type;
  std::vector<Out_point> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::map<internal::Mesh_cdt::Vertex_handle, std::size_t> index;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    std::array<std::size_t, 3> t;
    for (int i = 0; i < 3; ++i) {
      const auto v = f->vertex(i);
      auto it = index.find(v);
      if (it == index.end()) {
        it = index.emplace(v, points.size()).first;
        points.push_back(Out_point(v->point().x(), v->point().y(), 0));
      }
      t[i] = it->second; // CDT faces are counterclockwise
    }
    triangles.push_back(t);
  }
  CGAL::clear(out);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, out,
                                                              CGAL::parameters::default_values(), np);
}

/// \brief Convenience overload returning a `CGAL_QD::Surface_mesh`.
inline Surface_mesh mesh_polygon_domain(const Polygon_domain& domain, const Polygon_meshing_options& opt = {})
{
  Surface_mesh mesh;
  mesh_polygon_domain(domain, mesh, opt);
  return mesh;
}

} // namespace CGAL_QD

#endif // CGAL_QD_MESH_POLYGON_DOMAIN_H
