// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_MESH_ISLANDS_H
#define CGAL_QD_MESH_ISLANDS_H

/// \file mesh_islands.h
/// Holes of a surface mesh as islands: the lakes of a terrain, the bores of a part.
///
/// The mesh twin of `islands.h`. With an SPD C every boundary loop is vertical, so
/// every hole draws a fan of converging leaves from the whole surface, and the lanes
/// pile up where they converge (the terrain with three lakes: 1.67 x the lower
/// bound). `fill_mesh_islands()` fills the holes at most a given size across with
/// refined, faired patches (Polygon_mesh_processing::triangulate_refine_and_fair_hole),
/// so that the decomposition runs as if they were not there, and lists the faces it
/// added; `Coverage_options::island_faces` then cuts the lanes at the islands'
/// clearance curves and sends the path round them, as for a polygon's islands.
///
/// \code
/// Mesh_island_fill fill = fill_mesh_islands(terrain, every_hole_island_size(mesh_loop_diameters(terrain).holes));
/// auto S = decompose_surface(fill.filled);
/// Coverage_options opt;
/// opt.radius = 1.5;
/// opt.island_faces = fill.island_faces;
/// Coverage_plan plan = plan_coverage_path(S, opt);
/// Coverage_measures M = measure_coverage(terrain, plan.path, opt.radius); // on the mesh with its holes
/// \endcode

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/islands.h>
#include <CGAL_QD/topology.h>

#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <vector>

namespace CGAL_QD {

/// \brief The diameters of a mesh's boundary loops: the outer loop's and the holes'
/// (every other loop, in the order of `compute_topology`'s loops).
struct Mesh_loop_diameters {
  double outer = 0;
  std::vector<double> holes;
  std::vector<std::size_t> hole_loop; ///< per hole: its index in `Topology::boundary_loops`
};

/// The largest distance between two vertices of each boundary loop of `tm`, whose
/// topology is `T`.
template <class TriangleMesh, class Topology_of_mesh>
Mesh_loop_diameters mesh_loop_diameters(const TriangleMesh& tm, const Topology_of_mesh& T) {
  const auto vpm = get(CGAL::vertex_point, tm);
  Mesh_loop_diameters D;
  for (std::size_t k = 0; k < T.boundary_loops.size(); ++k) {
    std::vector<Point_3> p;
    for (auto h : T.boundary_loops[k].halfedges) {
      const auto& q = get(vpm, source(h, tm));
      p.emplace_back(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
    }
    double d2 = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) d2 = std::max(d2, CGAL::to_double(CGAL::squared_distance(p[i], p[j])));
    if (T.boundary_loops[k].is_outer) {
      D.outer = std::sqrt(d2);
    } else {
      D.holes.push_back(std::sqrt(d2));
      D.hole_loop.push_back(k);
    }
  }
  return D;
}

/// The largest distance between two vertices of each boundary loop of `tm`.
template <class TriangleMesh>
Mesh_loop_diameters mesh_loop_diameters(const TriangleMesh& tm) {
  return mesh_loop_diameters(tm, compute_topology(tm));
}

/// \brief A mesh with some of its holes filled as islands.
struct Mesh_island_fill {
  Surface_mesh filled;                    ///< the mesh with the islands filled
  std::vector<std::size_t> island_faces;  ///< the faces that fill them, by index in `faces(filled)`
  std::vector<std::size_t> island_hole;   ///< per island: its index among the holes (Mesh_loop_diameters::holes)
  std::vector<double> island_diameter;    ///< per island: the largest distance between two of its vertices
  bool has_islands() const { return !island_hole.empty(); }
};

/// \brief Fills the holes of `tm` at most `max_island_diameter` across (the outer
/// loop is never filled) with refined, faired patches; 0 fills none. The patches
/// keep the density of the mesh round them. Throws `invalid_input` if a hole cannot
/// be filled.
template <class TriangleMesh>
Mesh_island_fill fill_mesh_islands(const TriangleMesh& tm, double max_island_diameter) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  if (!(max_island_diameter >= 0) || !std::isfinite(max_island_diameter))
    throw invalid_argument("the island size must be a finite number >= 0 (got " + std::to_string(max_island_diameter) +
                           ")");
  Mesh_island_fill F;
  CGAL::copy_face_graph(tm, F.filled);
  if (max_island_diameter == 0) return F;
  const auto T = compute_topology(F.filled);
  const Mesh_loop_diameters D = mesh_loop_diameters(F.filled, T);
  using face_descriptor = Surface_mesh::Face_index;
  std::vector<face_descriptor> added;
  for (std::size_t k = 0; k < D.holes.size(); ++k) {
    if (D.holes[k] > max_island_diameter) continue;
    const auto h = T.boundary_loops[D.hole_loop[k]].halfedges.front();
    std::vector<face_descriptor> patch;
    std::vector<Surface_mesh::Vertex_index> inner;
    // (an unfaired patch is still a patch: its faces are cut away again, so the
    // fairing's success is not asked)
    PMP::triangulate_refine_and_fair_hole(F.filled, h, std::back_inserter(patch), std::back_inserter(inner));
    if (patch.empty())
      throw invalid_input("hole " + std::to_string(k + 1) + " could not be filled as an island; make it a hole "
                                                           "(--island-size 0 or smaller)");
    added.insert(added.end(), patch.begin(), patch.end());
    F.island_hole.push_back(k);
    F.island_diameter.push_back(D.holes[k]);
  }
  // the face indices of a Surface_mesh without removed faces are their positions in faces()
  for (face_descriptor f : added) F.island_faces.push_back(std::size_t(f));
  std::sort(F.island_faces.begin(), F.island_faces.end());
  return F;
}

} // namespace CGAL_QD

#endif // CGAL_QD_MESH_ISLANDS_H
