// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_BOUNDARY_LOOPS_H
#define CGAL_QD_INTERNAL_BOUNDARY_LOOPS_H

// Boundary loops of the mesh arrays, as vertex cycles with the surface on the left.

#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/internal/mesh_arrays.h>

#include <cmath>
#include <vector>

namespace CGAL_QD {
namespace internal {

struct Array_loop {
  std::vector<int> vertices; ///< v_i -> v_{i+1} is a border edge, surface on its left
  std::vector<int> edges;    ///< edge index of v_i -> v_{i+1}
  std::vector<int> faces;    ///< the face on the left of that edge
  double length = 0;
  bool is_outer = false;
};

inline std::vector<Array_loop> boundary_loops(const Mesh_arrays& A, bool planar) {
  const int n = A.num_vertices();
  std::vector<int> out_edge(n, -1), out_face(n, -1), out_to(n, -1);
  for (int f = 0; f < A.num_faces(); ++f)
    for (int j = 0; j < 3; ++j)
      if (A.neighbor[f][j] < 0) {
        int a = A.corner[f][j];
        out_edge[a] = A.edge_id[f][j];
        out_face[a] = f;
        out_to[a] = A.corner[f][(j + 1) % 3];
      }
  std::vector<char> seen(n, 0);
  std::vector<Array_loop> loops;
  for (int v = 0; v < n; ++v) {
    if (out_edge[v] < 0 || seen[v]) continue;
    Array_loop L;
    int c = v;
    for (int guard = 0; guard <= n; ++guard) {
      seen[c] = 1;
      L.vertices.push_back(c);
      L.edges.push_back(out_edge[c]);
      L.faces.push_back(out_face[c]);
      L.length += (A.position[out_to[c]] - A.position[c]).norm();
      c = out_to[c];
      if (c == v) break;
      if (c < 0 || out_edge[c] < 0) throw invalid_input("a boundary loop is not closed (non-manifold border)");
    }
    loops.push_back(std::move(L));
  }
  // Outer loop: largest enclosed area for planar domains, longest otherwise.
  int best = -1;
  double best_score = -1;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    double score = loops[i].length;
    if (planar) {
      double a = 0;
      const auto& V = loops[i].vertices;
      for (std::size_t k = 0; k < V.size(); ++k) {
        const Vec3& p = A.position[V[k]];
        const Vec3& q = A.position[V[(k + 1) % V.size()]];
        a += p.x() * q.y() - q.x() * p.y();
      }
      score = std::abs(a);
    }
    if (score > best_score) { best_score = score; best = int(i); }
  }
  if (best >= 0) loops[best].is_outer = true;
  return loops;
}

/// Whether all vertices lie in the plane z = const.
inline bool is_planar_z(const Mesh_arrays& A) {
  if (A.position.empty()) return false;
  double lo = A.position[0].z(), hi = lo, ext = 0;
  for (const Vec3& p : A.position) {
    lo = std::min(lo, p.z());
    hi = std::max(hi, p.z());
    ext = std::max(ext, std::max(std::abs(p.x()), std::abs(p.y())));
  }
  return hi - lo <= 1e-12 * std::max(ext, 1e-300);
}

} // namespace internal
} // namespace CGAL_QD

#endif
