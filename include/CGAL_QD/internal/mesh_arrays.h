// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_MESH_ARRAYS_H
#define CGAL_QD_INTERNAL_MESH_ARRAYS_H

// A flat, index-based copy of a triangle FaceGraph: positions, corner indices,
// face adjacency, per-face frames and gradients of the hat functions. Every
// numerical stage runs on this copy, so the generic part (graph_traits and
// property maps) is written once, here, and the numerics stay readable.

#include <CGAL_QD/exceptions.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <complex>
#include <cmath>
#include <memory>
#include <vector>

namespace CGAL_QD {
namespace internal {

using Vec3 = Eigen::Vector3d;
using Complex = std::complex<double>;

/// Local edge j of face f joins corner j to corner j+1 (mod 3); corner j+2 is opposite.
struct Mesh_arrays {
  std::vector<Vec3> position;                 // per vertex
  std::vector<std::array<int, 3>> corner;     // per face: vertex indices, CCW
  std::vector<std::array<int, 3>> neighbor;   // per face, per local edge: neighbouring face or -1
  std::vector<std::array<int, 3>> neighbor_edge; // local edge index in the neighbour
  std::vector<std::array<int, 3>> edge_id;    // per face, per local edge: undirected edge index
  std::vector<std::array<int, 2>> edge_vertices; // per edge (v < w is not assumed)
  std::vector<std::array<int, 2>> edge_faces;    // per edge: face on each side (-1 on the border)
  std::vector<std::vector<int>> vertex_faces;   // per vertex: incident faces (unordered)
  std::vector<char> on_border;                // per vertex
  std::vector<Vec3> normal, e1, e2;           // per face orthonormal frame
  std::vector<double> area;                   // per face
  std::vector<std::array<Vec3, 3>> hat_gradient; // per face: gradient of the hat function of each corner
  double mean_edge_length = 0;

  int num_vertices() const { return int(position.size()); }
  int num_faces() const { return int(corner.size()); }
  int num_edges() const { return int(edge_vertices.size()); }

  /// Complex coordinate of a tangent vector in the frame of face f.
  Complex in_frame(int f, const Vec3& v) const { return Complex(v.dot(e1[f]), v.dot(e2[f])); }
  /// The tangent vector of face f with complex coordinate c.
  Vec3 from_frame(int f, Complex c) const { return c.real() * e1[f] + c.imag() * e2[f]; }
  Vec3 edge_vector(int f, int j) const { return position[corner[f][(j + 1) % 3]] - position[corner[f][j]]; }
  Vec3 centroid(int f) const {
    return (position[corner[f][0]] + position[corner[f][1]] + position[corner[f][2]]) / 3.0;
  }
  /// Gradient in face f of the piecewise-linear function with corner values c.
  Vec3 gradient(int f, const std::array<double, 3>& c) const {
    return c[0] * hat_gradient[f][0] + c[1] * hat_gradient[f][1] + c[2] * hat_gradient[f][2];
  }
  double total_area() const {
    double a = 0;
    for (double x : area) a += x;
    return a;
  }
};

/// The arrays plus the maps back to the descriptors of the original graph.
template <class TriangleMesh>
struct Indexed_mesh {
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using face_descriptor = typename GT::face_descriptor;

  std::shared_ptr<Mesh_arrays> arrays = std::make_shared<Mesh_arrays>();
  std::vector<vertex_descriptor> vertex_of; // index -> descriptor
  std::vector<face_descriptor> face_of;

  const Mesh_arrays& A() const { return *arrays; }
};

/// Builds the arrays of a triangle mesh, through its vertex point map.
template <class TriangleMesh, class VertexPointMap>
Indexed_mesh<TriangleMesh> index_mesh(const TriangleMesh& tm, VertexPointMap vpm) {
  Indexed_mesh<TriangleMesh> M;
  Mesh_arrays& A = *M.arrays;

  auto vid = get(CGAL::dynamic_vertex_property_t<int>(), tm);
  auto fid = get(CGAL::dynamic_face_property_t<int>(), tm);
  auto hid = get(CGAL::dynamic_halfedge_property_t<int>(), tm); // local edge index in its face
  int n = 0;
  for (auto v : vertices(tm)) {
    put(vid, v, n++);
    M.vertex_of.push_back(v);
    const auto& p = get(vpm, v);
    A.position.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  int nf = 0;
  for (auto f : faces(tm)) {
    put(fid, f, nf++);
    M.face_of.push_back(f);
    std::array<int, 3> c;
    int j = 0;
    for (auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      if (j >= 3) throw invalid_input("the mesh has a face with more than three vertices");
      // halfedge h ends at corner j+1: local edge j is (source(h), target(h))
      c[j] = get(vid, source(h, tm));
      put(hid, h, j);
      ++j;
    }
    if (j != 3) throw invalid_input("the mesh has a face with fewer than three vertices");
    A.corner.push_back(c);
  }
  A.neighbor.assign(nf, {-1, -1, -1});
  A.neighbor_edge.assign(nf, {-1, -1, -1});
  A.edge_id.assign(nf, {-1, -1, -1});
  A.on_border.assign(n, 0);
  A.vertex_faces.assign(n, {});
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) A.vertex_faces[A.corner[f][k]].push_back(f);
  int ne = 0;
  double total_len = 0;
  for (auto e : edges(tm)) {
    auto h = halfedge(e, tm), o = opposite(h, tm);
    A.edge_vertices.push_back({get(vid, source(h, tm)), get(vid, target(h, tm))});
    std::array<int, 2> ef = {-1, -1};
    if (!is_border(h, tm)) ef[0] = get(fid, face(h, tm));
    if (!is_border(o, tm)) ef[1] = get(fid, face(o, tm));
    A.edge_faces.push_back(ef);
    if (ef[0] >= 0) A.edge_id[ef[0]][get(hid, h)] = ne;
    if (ef[1] >= 0) A.edge_id[ef[1]][get(hid, o)] = ne;
    if (ef[0] >= 0 && ef[1] >= 0) {
      A.neighbor[ef[0]][get(hid, h)] = ef[1];
      A.neighbor_edge[ef[0]][get(hid, h)] = get(hid, o);
      A.neighbor[ef[1]][get(hid, o)] = ef[0];
      A.neighbor_edge[ef[1]][get(hid, o)] = get(hid, h);
    } else {
      A.on_border[get(vid, source(h, tm))] = 1;
      A.on_border[get(vid, target(h, tm))] = 1;
    }
    total_len += (A.position[A.edge_vertices.back()[0]] - A.position[A.edge_vertices.back()[1]]).norm();
    ++ne;
  }
  A.mean_edge_length = ne ? total_len / ne : 0;

  A.normal.resize(nf);
  A.e1.resize(nf);
  A.e2.resize(nf);
  A.area.resize(nf);
  A.hat_gradient.resize(nf);
  for (int f = 0; f < nf; ++f) {
    const Vec3& p0 = A.position[A.corner[f][0]];
    const Vec3& p1 = A.position[A.corner[f][1]];
    const Vec3& p2 = A.position[A.corner[f][2]];
    Vec3 cr = (p1 - p0).cross(p2 - p0);
    double twice = cr.norm();
    if (!(twice > 0)) throw invalid_input("the mesh has a degenerate (zero-area) triangle");
    A.area[f] = 0.5 * twice;
    A.normal[f] = cr / twice;
    A.e1[f] = (p1 - p0).normalized();
    A.e2[f] = A.normal[f].cross(A.e1[f]);
    // grad of the hat function of corner k: n x (opposite edge) / (2 area)
    for (int k = 0; k < 3; ++k) {
      const Vec3& a = A.position[A.corner[f][(k + 1) % 3]];
      const Vec3& b = A.position[A.corner[f][(k + 2) % 3]];
      A.hat_gradient[f][k] = A.normal[f].cross(b - a) / twice;
    }
  }
  return M;
}

template <class TriangleMesh, class NamedParameters>
Indexed_mesh<TriangleMesh> index_mesh_np(const TriangleMesh& tm, const NamedParameters& np) {
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, tm));
  return index_mesh(tm, vpm);
}

/// True if p lies in face f (in the face's plane, up to rounding).
inline bool point_in_face(const Mesh_arrays& A, int f, const Vec3& p) {
  const Vec3& o = A.position[A.corner[f][0]];
  const Complex P = A.in_frame(f, p - o), B = A.in_frame(f, A.position[A.corner[f][1]] - o),
                C = A.in_frame(f, A.position[A.corner[f][2]] - o);
  auto cross = [](Complex a, Complex b) { return a.real() * b.imag() - a.imag() * b.real(); };
  const double area = cross(B, C), tol = 1e-9 * area * area;
  return cross(B, P) * area >= -tol && cross(P, C) * area >= -tol && cross(C - B, P - B) * area >= -tol;
}

/// {xmin, ymin, zmin, xmax, ymax, zmax} of the vertices.
inline std::array<double, 6> bounding_box(const Mesh_arrays& A) {
  if (A.position.empty()) return {0, 0, 0, 0, 0, 0};
  Vec3 lo = A.position[0], hi = A.position[0];
  for (const Vec3& p : A.position) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  return {lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z()};
}

/// Corner index of vertex v in face f, or -1.
inline int corner_of(const Mesh_arrays& A, int f, int v) {
  for (int k = 0; k < 3; ++k)
    if (A.corner[f][k] == v) return k;
  return -1;
}

/// Interior angle at corner k of face f.
inline double corner_angle(const Mesh_arrays& A, int f, int k) {
  const Vec3& p = A.position[A.corner[f][k]];
  Vec3 a = A.position[A.corner[f][(k + 1) % 3]] - p;
  Vec3 b = A.position[A.corner[f][(k + 2) % 3]] - p;
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

/// The faces around vertex v in counter-clockwise order, starting (for a border
/// vertex) at the face after the border. `fan_edges[i]` is the local edge of
/// `fan[i]` shared with `fan[i+1]` (the edge leaving v on the far side).
struct Vertex_fan {
  std::vector<int> faces;
  bool closed = true;
};

inline Vertex_fan vertex_fan(const Mesh_arrays& A, int v) {
  Vertex_fan fan;
  const auto& inc = A.vertex_faces[v];
  if (inc.empty()) return fan;
  // Step from face f to the face across the edge (v, corner k+2) i.e. local edge k+2 = (c[k+2], c[k]).
  auto next_ccw = [&](int f) {
    int k = corner_of(A, f, v);
    return A.neighbor[f][(k + 2) % 3];
  };
  auto prev_cw = [&](int f) {
    int k = corner_of(A, f, v);
    return A.neighbor[f][k];
  };
  int start = inc[0];
  if (A.on_border[v]) {
    // walk clockwise to the first face after the border
    int f = start;
    for (std::size_t guard = 0; guard <= inc.size(); ++guard) {
      int g = prev_cw(f);
      if (g < 0) break;
      f = g;
    }
    start = f;
    fan.closed = false;
  }
  int f = start;
  for (std::size_t guard = 0; guard <= inc.size(); ++guard) {
    fan.faces.push_back(f);
    int g = next_ccw(f);
    if (g < 0 || g == start) break;
    f = g;
  }
  return fan;
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_MESH_ARRAYS_H
