// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_POINT_COVERAGE_H
#define CGAL_QD_POINT_COVERAGE_H

/// \file point_coverage.h
/// The guarantee a robot operator asks for, checked point by point: is every vertex
/// of the mesh and every face centroid within the tool radius δ of the path? Points
/// that no disk of radius δ lying inside the domain can reach (the tips of sharp
/// corners) cannot be covered by any path that keeps the tool on the domain, so they
/// are counted apart rather than as misses.
///
/// A point p is reachable when its distance d(p) to the boundary is at least δ, or
/// when it is within δ of the level set {d = δ}: the centres of the disks inside the
/// domain are the points with d >= δ, and the nearest such centre to a point with
/// d(p) < δ lies on that level set. Distances are Euclidean (3D on surfaces), as in
/// coverage_measures.h.

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/internal/clearance_curves.h>
#include <CGAL_QD/internal/mesh_arrays.h>
#include <CGAL_QD/internal/path_routing.h>
#include <CGAL_QD/internal/segment_proximity.h>
#include <CGAL_QD/path.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL_QD {

/// \brief The result of `check_point_coverage()`.
struct Point_coverage {
  std::size_t points = 0;              ///< vertices plus face centroids
  std::size_t covered = 0;             ///< within δ (1 + tolerance) of the path
  std::size_t unreachable = 0;         ///< not covered, and no disk of radius δ inside the domain reaches them
  std::size_t uncovered_reachable = 0; ///< not covered although a disk inside the domain reaches them: misses
  double worst_reachable_gap = 0;      ///< largest distance from a reachable point to the path (capped at 4δ)
  std::vector<Point_3> missed;         ///< the first 1000 missed points, to show where they are
};

namespace internal {

inline std::vector<Seg3d> path_segments(const Coverage_path& path) {
  std::vector<Seg3d> segs;
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
    if (!path.has_segment(i)) continue;
    const Point_3& a = path.points[i];
    const Point_3& b = path.points[i + 1];
    segs.push_back({{a.x(), a.y(), a.z()}, {b.x(), b.y(), b.z()}});
  }
  if (path.points.size() == 1) {
    const Point_3& a = path.points[0];
    segs.push_back({{a.x(), a.y(), a.z()}, {a.x(), a.y(), a.z()}});
  }
  return segs;
}

} // namespace internal

/// \brief Checks every vertex and face centroid of `mesh` against `path` for a tool
/// of radius `radius`: covered (within radius·(1 + tolerance)), unreachable by any
/// disk inside the domain, or missed.
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
/// \param np optional `vertex_point_map`
/// \throws Error `invalid_argument` for a radius or tolerance that is not a positive number.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Point_coverage check_point_coverage(const TriangleMesh& mesh, const Coverage_path& path, double radius,
                                    double tolerance = 0.01,
                                    const NamedParameters& np = CGAL::parameters::default_values()) {
  using namespace internal;
  if (!(radius > 0) || !std::isfinite(radius)) throw invalid_argument("the tool radius must be a positive number");
  if (!(tolerance >= 0) || !std::isfinite(tolerance)) throw invalid_argument("the tolerance must be >= 0");
  const Indexed_mesh<TriangleMesh> I = index_mesh_np(mesh, np);
  const Mesh_arrays& A = I.A();
  std::array<double, 6> box = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
  for (const Vec3& p : A.position)
    for (int k = 0; k < 3; ++k) { box[k] = std::min(box[k], p[k]); box[k + 3] = std::max(box[k + 3], p[k]); }
  const double cap = 4 * radius;
  const Segment_distance to_path(path_segments(path), cap, box, radius * (1 + tolerance));
  const Boundary_distance to_boundary(A, 2 * radius + A.mean_edge_length);
  const Clearance_curves curves(A, to_boundary, radius);
  std::vector<Seg3d> curve_segs;
  for (const Clearance_curve& C : curves.curves())
    for (std::size_t i = 0; i < C.points.size(); ++i) {
      const Vec3& a = C.points[i];
      const Vec3& b = C.points[(i + 1) % C.points.size()];
      curve_segs.push_back({{a.x(), a.y(), a.z()}, {b.x(), b.y(), b.z()}});
    }
  const Segment_distance to_curves(std::move(curve_segs), 2 * radius, box);

  Point_coverage R;
  auto check = [&](const Vec3& p) {
    ++R.points;
    const double gap = to_path(p);
    const bool reachable = to_boundary.empty() || to_boundary(p) >= radius || to_curves(p) <= radius;
    if (reachable) R.worst_reachable_gap = std::max(R.worst_reachable_gap, gap);
    if (gap <= radius * (1 + tolerance)) ++R.covered;
    else if (reachable) {
      ++R.uncovered_reachable;
      if (R.missed.size() < 1000) R.missed.emplace_back(p.x(), p.y(), p.z());
    }
    else ++R.unreachable;
  };
  for (const Vec3& p : A.position) check(p);
  for (int f = 0; f < A.num_faces(); ++f) check(A.centroid(f));
  return R;
}

} // namespace CGAL_QD

#endif // CGAL_QD_POINT_COVERAGE_H
