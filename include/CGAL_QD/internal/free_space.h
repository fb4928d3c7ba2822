// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_FREE_SPACE_H
#define CGAL_QD_INTERNAL_FREE_SPACE_H

// The free space of a domain with islands (DESIGN.md §3b, remedy 3): the
// decomposed mesh minus the faces inside the islands (polygons of a planar domain,
// or the faces that fill a mesh's holes: mesh_islands.h). Small obstacles are meshed
// through (their outlines are constraint edges of the mesh, their insides are
// triangulated) so that they do not shape the foliation; the path is planned in the
// free space, where the islands are holes: lanes are cut at their clearance curves
// and turns go round them.
//
// The free space keeps the decomposed mesh's vertices and the order of its faces, so
// a face of the mesh maps to a face of the free space by `free_face`.

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/internal/mesh_arrays.h>
#include <CGAL_QD/internal/ring_locator.h>

#include <CGAL/Polygon_2_algorithms.h>

#include <memory>
#include <string>
#include <vector>

namespace CGAL_QD {
namespace internal {

struct Free_space {
  std::shared_ptr<const Mesh_arrays> arrays; ///< the mesh without the island faces
  std::vector<int> free_face;                ///< per face of the mesh: its index in `arrays`, -1 inside an island
  std::size_t island_faces = 0;
  bool has_islands() const { return island_faces > 0; }
};

/// The faces of `A` whose centroid lies inside one of `islands` (planar, in the xy
/// plane), and the faces `island_faces` (any surface), are removed. Without islands
/// the free space is `A` itself (shared, no copy).
inline Free_space make_free_space(const std::shared_ptr<const Mesh_arrays>& A,
                                  const std::vector<std::vector<Point_2>>& islands,
                                  const std::vector<std::size_t>& island_faces = {}) {
  Free_space F;
  const int nf = A->num_faces();
  F.free_face.resize(nf);
  if (islands.empty() && island_faces.empty()) {
    for (int f = 0; f < nf; ++f) F.free_face[f] = f;
    F.arrays = A;
    return F;
  }
  for (const auto& ring : islands)
    if (ring.size() < 3) throw invalid_argument("an island needs at least three vertices");
  std::vector<char> listed(std::size_t(nf), 0);
  for (std::size_t f : island_faces) {
    if (f >= std::size_t(nf))
      throw invalid_argument("island face " + std::to_string(f) + " is not a face of the mesh (" + std::to_string(nf) +
                             " faces)");
    listed[f] = 1;
  }
  std::vector<Ring_locator> island_rings;
  for (const auto& ring : islands) island_rings.emplace_back(ring);
  Surface_mesh sub;
  std::vector<Surface_mesh::Vertex_index> vertex(A->num_vertices());
  for (int v = 0; v < A->num_vertices(); ++v)
    vertex[v] = sub.add_vertex(Point_3(A->position[v].x(), A->position[v].y(), A->position[v].z()));
  int kept = 0;
  for (int f = 0; f < nf; ++f) {
    const Vec3 c = A->centroid(f);
    const Point_2 q(c.x(), c.y());
    bool inside = listed[std::size_t(f)] != 0;
    for (std::size_t k = 0; k < island_rings.size() && !inside; ++k) inside = island_rings[k].inside(q);
    if (inside) { F.free_face[f] = -1; ++F.island_faces; continue; }
    sub.add_face(vertex[A->corner[f][0]], vertex[A->corner[f][1]], vertex[A->corner[f][2]]);
    F.free_face[f] = kept++;
  }
  if (kept == 0) throw invalid_argument("the islands cover the whole domain");
  if (F.island_faces == 0) { // islands that hold no face centroid change nothing
    F.arrays = A;
    return F;
  }
  // Removing faces can pinch a vertex (two island corners touching it); such a
  // free space is not a manifold mesh and the routes through it are ill defined.
  if (sub.number_of_faces() != std::size_t(kept))
    throw invalid_input("an island touches the boundary or another island at a vertex; make it a hole");
  auto M = index_mesh(sub, sub.points());
  F.arrays = M.arrays;
  return F;
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_FREE_SPACE_H
