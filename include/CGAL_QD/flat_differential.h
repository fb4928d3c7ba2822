// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_FLAT_DIFFERENTIAL_H
#define CGAL_QD_FLAT_DIFFERENTIAL_H

/// \file flat_differential.h
/// The flat quadratic differential of a planar domain, as one more foliation to plan
/// with.
///
/// On a planar domain Phi = e^{2i theta} dz^2 is holomorphic, with no zero inside:
/// its horizontal leaves are the straight lines at angle theta. It is not one of the
/// differentials the harmonic forms give: those make every boundary loop a leaf or
/// orthogonal to the leaves, so on a disk the lanes follow the outline (they
/// converge where the field narrows and fan out at its reflex corners), while the
/// flat leaves cross the outline at any angle. On the double of the polygon the flat
/// Phi has a simple pole at each convex corner and a simple zero at each reflex one;
/// its critical leaves from the reflex corners are the cuts of a boustrophedon
/// decomposition.
///
/// The pipeline computes it as it computes everything else: the domain is meshed
/// inside a rectangle whose sides follow the direction (`flat_enclosure()`), the
/// rectangle's own rectangle map (its corners given: `Harmonic_one_form_options::
/// disk_corner_points`), which is linear on any mesh of it, gives the straight leaves
/// across the sweep direction, and the
/// faces outside the domain's outer ring and inside its holes are islands
/// (`faces_outside_domain()`, `Coverage_options::island_faces`): the lanes are cut at
/// their clearance curves, the tangencies split the strip, and the path goes round
/// them. `flat_sweep_angles()` proposes directions, ranked by the boustrophedon
/// planner's estimate of its lanes and turns at each.
///
/// \code
/// Polygon_domain field = ...;
/// const double delta = 1.5;
/// for (double angle : flat_sweep_angles(field, delta, delta, 2)) {
///   Flat_enclosure E = flat_enclosure(field, angle, 2 * delta);
///   Polygon_meshing_options mo;
///   mo.constraint_rings = E.rings;
///   mo.tool_radius = delta;
///   mo.tool_domain = field; // the fine band inside the field only
///   Surface_mesh mesh = mesh_polygon_domain(E.rectangle, mo);
///   Decomposition_options dopt; // the rectangle's corners are the disk's (one solve)
///   for (const Point_2& p : E.rectangle.outer) dopt.forms.disk_corner_points.push_back({p.x(), p.y(), 0});
///   auto S = decompose_surface(mesh, dopt);
///   Coverage_options opt;
///   opt.radius = delta;
///   opt.island_faces = faces_outside_domain(mesh, field);
///   opt.margin = flat_lane_margin;
///   Coverage_plan plan = plan_coverage_path(S, opt);
/// }
/// \endcode


#include <CGAL_QD/boustrophedon.h>
#include <CGAL_QD/default_types.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/internal/ring_locator.h>
#include <CGAL_QD/polygon_domain.h>

#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL_QD {

/// \brief The lane margin for the flat foliation's straight lanes
/// (`Coverage_options::margin`): their gaps 2 delta (1 - 0.01) at most, the
/// boustrophedon's 2 delta within the point check's tolerance.
///
/// The default margin, 0.05, covers what the measured gap misses between two lanes:
/// the chords on a curved surface and the sampling of curved lanes (the lanes' points
/// and segment midpoints). Straight parallel lanes in the plane have neither, their
/// gap is exact; with 0.05 they were 5 % more lanes than needed, and the flat plans
/// 3-4 % longer than the boustrophedon's at the same radius (doc/coverage_tables.md,
/// session 23). The harmonic foliation keeps 0.05: with 0.01 the curved lanes of a
/// random holed domain of the robustness suite (seed 176) left points 1.037 delta
/// from the path.
constexpr double flat_lane_margin = 0.01;

/// \brief Where a planar domain is planned with both foliations (`cgal_qd plan
/// --foliation auto`), a harmonic candidate is planned only when its lane excess
/// (`cell_lane_excess`) is at most this: the flat foliation's lanes are straight and
/// evenly spaced (excess 1), so a harmonic one whose leaves fan out or crowd by more
/// needs that many more lanes, and its path has lost before it is traced.
///
/// Measured (doc/coverage_tables.md, session 26): the harmonic runs that won, the
/// annulus's concentric rings and the three-hole donut's disk, have excess 1.008 and
/// 1.000; on the two shared fields, the twelve of `scripts/field-comparison` and the
/// four-hole, pgn and sample_2 domains, every harmonic candidate has 1.11 or more and
/// its path was 3-530 % longer than the best flat one's. Its decomposition is a
/// fraction of its plan, which it saves.
constexpr double harmonic_candidate_excess_limit = 1.05;

/// \brief A planar domain inside a rectangle for the flat differential at one
/// direction: mesh `rectangle` with `rings` as constraint rings.
struct Flat_enclosure {
  Polygon_domain rectangle;                ///< the rectangle, counter-clockwise, as a domain without holes
  std::vector<std::vector<Point_2>> rings; ///< the domain's outer ring, then its holes
  double sweep_angle_deg = 0;              ///< the direction the lanes are stacked along; they run across it
};

/// \brief The rectangle round `domain`'s outer ring with sides along and across the
/// sweep direction `sweep_angle_deg` (degrees from the x axis; the lanes are
/// perpendicular to it, as in `Boustrophedon_options::sweep_angle_deg`), `margin`
/// beyond the ring on every side.
///
/// \throws Error `invalid_argument` for a margin that is not positive or an angle
/// that is not finite; `invalid_input` for an outer ring of fewer than three points.
inline Flat_enclosure flat_enclosure(const Polygon_domain& domain, double sweep_angle_deg, double margin) {
  if (!std::isfinite(sweep_angle_deg)) throw invalid_argument("the sweep angle must be finite");
  if (!(margin > 0) || !std::isfinite(margin)) throw invalid_argument("the margin round the domain must be positive");
  if (domain.outer.size() < 3) throw invalid_input("the outer ring needs at least three points");
  const double a = sweep_angle_deg * 3.14159265358979323846 / 180;
  const double sx = std::cos(a), sy = std::sin(a); // along the sweep; the lanes run along (-sy, sx)
  double s0 = std::numeric_limits<double>::infinity(), s1 = -s0, l0 = s0, l1 = -s0;
  for (const Point_2& p : domain.outer) {
    const double s = sx * p.x() + sy * p.y(), l = -sy * p.x() + sx * p.y();
    s0 = std::min(s0, s);
    s1 = std::max(s1, s);
    l0 = std::min(l0, l);
    l1 = std::max(l1, l);
  }
  s0 -= margin;
  s1 += margin;
  l0 -= margin;
  l1 += margin;
  auto corner = [&](double s, double l) { return Point_2(sx * s - sy * l, sy * s + sx * l); };
  Flat_enclosure E;
  E.sweep_angle_deg = sweep_angle_deg;
  E.rectangle.outer = {corner(s0, l0), corner(s1, l0), corner(s1, l1), corner(s0, l1)};
  E.rectangle.projection = domain.projection;
  E.rings.push_back(domain.outer);
  E.rings.insert(E.rings.end(), domain.holes.begin(), domain.holes.end());
  return E;
}

/// \brief The faces of the planar mesh `tm` (xy plane, through `vpm`) whose centroid
/// lies outside `domain`: outside its outer ring or inside one of its holes. Indices
/// in the order of `faces(tm)`, as `Coverage_options::island_faces` takes them.
template <class TriangleMesh, class VertexPointMap>
std::vector<std::size_t> faces_outside_domain(const TriangleMesh& tm, const Polygon_domain& domain,
                                              VertexPointMap vpm) {
  const internal::Ring_locator outer(domain.outer);
  std::vector<internal::Ring_locator> holes;
  for (const auto& h : domain.holes) holes.emplace_back(h);
  std::vector<std::size_t> out;
  std::size_t index = 0;
  for (auto f : faces(tm)) {
    double x = 0, y = 0;
    int n = 0;
    for (auto v : CGAL::vertices_around_face(halfedge(f, tm), tm)) {
      const auto& p = get(vpm, v);
      x += CGAL::to_double(p.x());
      y += CGAL::to_double(p.y());
      ++n;
    }
    const Point_2 q(x / n, y / n);
    bool outside = !outer.inside(q);
    for (std::size_t k = 0; k < holes.size() && !outside; ++k) outside = holes[k].inside(q);
    if (outside) out.push_back(index);
    ++index;
  }
  return out;
}

/// \brief As above, with the mesh's own vertex points.
template <class TriangleMesh>
std::vector<std::size_t> faces_outside_domain(const TriangleMesh& tm, const Polygon_domain& domain) {
  return faces_outside_domain(tm, domain, get(CGAL::vertex_point, tm));
}

/// \brief Up to `count` sweep directions for the flat differential (degrees, in
/// [0, 180)), best first: the boustrophedon planner's candidates (the outer ring's
/// long edges, every 15°), ranked by its estimate of the lanes and turns at each
/// (`Boustrophedon_planner::estimate`, no routing), each at least `min_gap_deg`
/// from those before it. `radius` and `clearance` as in the plan.
inline std::vector<double> flat_sweep_angles(const Polygon_domain& domain, double radius, double clearance,
                                             std::size_t count, double min_gap_deg = 5) {
  if (!(radius > 0) || !std::isfinite(radius)) throw invalid_argument("the tool radius must be a positive number");
  Boustrophedon_options bo;
  bo.clearance = clearance;
  std::vector<Boustrophedon_sweep_candidate> tried;
  for (double angle : internal::bcd_sweep_candidates(domain.outer, bo.sweep_angle_step_deg, bo.max_sweep_candidates))
    tried.push_back(internal::bcd_estimate(domain.outer, domain.holes, radius, bo, angle));
  std::stable_sort(tried.begin(), tried.end(), [](const auto& a, const auto& b) {
    return a.estimated_length < b.estimated_length;
  });
  std::vector<double> out;
  for (const auto& k : tried) {
    if (out.size() >= count) break;
    if (std::none_of(out.begin(), out.end(),
                     [&](double a) { return internal::bcd_angle_gap(a, k.angle_deg) < min_gap_deg; }))
      out.push_back(k.angle_deg);
  }
  return out;
}

} // namespace CGAL_QD

#endif // CGAL_QD_FLAT_DIFFERENTIAL_H
