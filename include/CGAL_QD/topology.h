// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_TOPOLOGY_H
#define CGAL_QD_TOPOLOGY_H

/// \file topology.h
/// First stage of the pipeline: what kind of surface is this? Boundary loops,
/// Euler characteristic, genus, components, manifoldness, and the classification
/// that decides which holomorphic differentials exist on it (DESIGN.md §2).

#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/internal/union_find.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Dynamic_property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace CGAL_QD {

/// \brief The topological class of a surface; it decides the construction of
/// the quadratic differential.
enum class Surface_class {
  disk,                ///< genus 0, one boundary loop
  annulus,             ///< genus 0, two boundary loops
  multiply_connected,  ///< genus 0, h+1 boundary loops with h >= 2 holes
  closed_genus_one,    ///< a closed torus
  closed_higher_genus, ///< closed, genus >= 2
  sphere,              ///< closed genus 0: no holomorphic quadratic differential exists
  open_with_genus,     ///< boundary and genus >= 1: not supported by this version
  invalid              ///< empty, several components, non-manifold, ...
};

inline const char* to_string(Surface_class c) {
  switch (c) {
    case Surface_class::disk: return "disk";
    case Surface_class::annulus: return "annulus";
    case Surface_class::multiply_connected: return "multiply_connected";
    case Surface_class::closed_genus_one: return "closed_genus_1";
    case Surface_class::closed_higher_genus: return "closed_genus_g";
    case Surface_class::sphere: return "sphere";
    case Surface_class::open_with_genus: return "open_with_genus";
    case Surface_class::invalid: return "invalid";
  }
  return "invalid";
}

/// \brief One boundary loop: an ordered cycle of border halfedges (the face of
/// each halfedge is null; its opposite is the interior halfedge along the loop).
template <class HalfedgeDescriptor>
struct Boundary_loop {
  std::vector<HalfedgeDescriptor> halfedges; ///< in order, `next` of each is the following one
  double length = 0;
  bool is_outer = false; ///< the loop enclosing the others (largest projected area or, on a curved surface, the longest)
};

/// \brief Everything the later stages and the report need to know about the
/// shape of the input.
template <class TriangleMesh>
struct Topology {
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;

  std::size_t vertices = 0, edges = 0, faces = 0;
  std::size_t components = 0;
  std::vector<Boundary_loop<halfedge_descriptor>> boundary_loops;
  long euler_characteristic = 0;
  long genus = 0;
  bool triangle_mesh = true;
  bool manifold = true;            ///< no pinched (non-manifold) vertex
  std::size_t non_manifold_vertices = 0;
  std::size_t degenerate_faces = 0;
  std::size_t isolated_vertices = 0;
  bool planar = false;             ///< all vertices on one plane (z = const after reading a 2D domain)
  double area = 0;
  double bbox[6] = {0, 0, 0, 0, 0, 0}; ///< xmin, ymin, zmin, xmax, ymax, zmax
  Surface_class surface_class = Surface_class::invalid;
  std::string reason; ///< for `invalid`, `sphere` and `open_with_genus`: why, in words

  std::size_t holes() const { return boundary_loops.empty() ? 0 : boundary_loops.size() - 1; }
  bool supported() const {
    return surface_class != Surface_class::invalid && surface_class != Surface_class::sphere &&
           surface_class != Surface_class::open_with_genus;
  }
  /// Index of the outer loop in `boundary_loops`, or -1 on a closed surface.
  int outer_loop() const {
    for (std::size_t i = 0; i < boundary_loops.size(); ++i)
      if (boundary_loops[i].is_outer) return static_cast<int>(i);
    return -1;
  }
};

namespace internal {

/// Signed area of a polygon projected on the plane with normal n (Newell's formula
/// restricted to n), used to find the outer loop of a planar domain.
template <class Point>
double projected_loop_area(const std::vector<Point>& pts, const double n[3]) {
  double a[3] = {0, 0, 0};
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Point& p = pts[i];
    const Point& q = pts[(i + 1) % pts.size()];
    a[0] += (CGAL::to_double(p.y()) - CGAL::to_double(q.y())) * (CGAL::to_double(p.z()) + CGAL::to_double(q.z()));
    a[1] += (CGAL::to_double(p.z()) - CGAL::to_double(q.z())) * (CGAL::to_double(p.x()) + CGAL::to_double(q.x()));
    a[2] += (CGAL::to_double(p.x()) - CGAL::to_double(q.x())) * (CGAL::to_double(p.y()) + CGAL::to_double(q.y()));
  }
  return 0.5 * (a[0] * n[0] + a[1] * n[1] + a[2] * n[2]);
}

} // namespace internal

/// \brief Computes the topology of `tm` and classifies it. Never throws for a
/// bad mesh: an unusable one gets `Surface_class::invalid` and a `reason`.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \param np optional `vertex_point_map`
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Topology<TriangleMesh> compute_topology(const TriangleMesh& tm,
                                        const NamedParameters& np = CGAL::parameters::default_values()) {
  using GT = boost::graph_traits<TriangleMesh>;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;

  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, tm));
  Topology<TriangleMesh> T;
  T.vertices = static_cast<std::size_t>(num_vertices(tm));
  T.edges = static_cast<std::size_t>(num_edges(tm));
  T.faces = static_cast<std::size_t>(num_faces(tm));
  if (T.faces == 0) {
    T.reason = "the mesh has no faces";
    return T;
  }

  // Bounding box, finiteness, area.
  double lo[3] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                  std::numeric_limits<double>::max()};
  double hi[3] = {-lo[0], -lo[1], -lo[2]};
  bool finite = true;
  for (vertex_descriptor v : vertices(tm)) {
    const auto& p = get(vpm, v);
    double c[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(c[k])) finite = false;
      lo[k] = (std::min)(lo[k], c[k]);
      hi[k] = (std::max)(hi[k], c[k]);
    }
    if (halfedge(v, tm) == GT::null_halfedge()) ++T.isolated_vertices;
  }
  for (int k = 0; k < 3; ++k) { T.bbox[k] = lo[k]; T.bbox[k + 3] = hi[k]; }
  if (!finite) {
    T.reason = "some vertex coordinates are not finite numbers (NaN or infinity)";
    return T;
  }
  const double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                (hi[2] - lo[2]) * (hi[2] - lo[2]));
  T.planar = (hi[2] - lo[2]) <= 1e-12 * (std::max)(diag, 1e-300);

  for (face_descriptor f : faces(tm)) {
    if (CGAL::halfedges_around_face(halfedge(f, tm), tm).size() != 3) T.triangle_mesh = false;
  }
  if (!T.triangle_mesh) {
    T.reason = "the mesh has non-triangular faces (triangulate it first)";
    return T;
  }
  for (face_descriptor f : faces(tm)) {
    if (CGAL::Polygon_mesh_processing::is_degenerate_triangle_face(f, tm, CGAL::parameters::vertex_point_map(vpm)))
      ++T.degenerate_faces;
    T.area += CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, tm, CGAL::parameters::vertex_point_map(vpm)));
  }

  // Connected components of faces, by union-find over interior edges.
  auto fid = get(CGAL::dynamic_face_property_t<std::size_t>(), tm);
  std::size_t n = 0;
  for (face_descriptor f : faces(tm)) put(fid, f, n++);
  internal::Union_find sets(n);
  for (halfedge_descriptor h : halfedges(tm))
    if (!is_border_edge(h, tm)) sets.unite(get(fid, face(h, tm)), get(fid, face(opposite(h, tm), tm)));
  T.components = sets.count();

  // Pinched vertices: the halfedges around a vertex do not form a single fan.
  {
    auto seen = get(CGAL::dynamic_halfedge_property_t<bool>(), tm);
    for (halfedge_descriptor h : halfedges(tm)) put(seen, h, false);
    std::vector<std::size_t> fans(static_cast<std::size_t>(num_vertices(tm)), 0);
    auto vid = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
    std::size_t k = 0;
    for (vertex_descriptor v : vertices(tm)) put(vid, v, k++);
    for (halfedge_descriptor h : halfedges(tm)) {
      if (get(seen, h)) continue;
      // walk the umbrella of target(h) starting at h
      ++fans[get(vid, target(h, tm))];
      halfedge_descriptor c = h;
      std::size_t guard = 0, bound = static_cast<std::size_t>(num_halfedges(tm)) + 1;
      do {
        put(seen, c, true);
        c = opposite(next(c, tm), tm);
      } while (c != h && ++guard < bound);
    }
    for (std::size_t f : fans) if (f > 1) ++T.non_manifold_vertices;
    T.manifold = T.non_manifold_vertices == 0;
  }

  // Boundary loops: follow `next` along border halfedges.
  {
    auto seen = get(CGAL::dynamic_halfedge_property_t<bool>(), tm);
    for (halfedge_descriptor h : halfedges(tm)) put(seen, h, false);
    const std::size_t bound = static_cast<std::size_t>(num_halfedges(tm)) + 1;
    for (halfedge_descriptor h : halfedges(tm)) {
      if (!is_border(h, tm) || get(seen, h)) continue;
      Boundary_loop<halfedge_descriptor> loop;
      halfedge_descriptor c = h;
      std::size_t guard = 0;
      do {
        put(seen, c, true);
        loop.halfedges.push_back(c);
        loop.length += std::sqrt(CGAL::to_double(CGAL::squared_distance(get(vpm, source(c, tm)), get(vpm, target(c, tm)))));
        c = next(c, tm);
      } while (c != h && ++guard < bound);
      T.boundary_loops.push_back(std::move(loop));
    }
  }

  T.euler_characteristic = static_cast<long>(T.vertices - T.isolated_vertices) - static_cast<long>(T.edges) +
                           static_cast<long>(T.faces);
  const long b = static_cast<long>(T.boundary_loops.size());
  const long twice_genus = 2 - T.euler_characteristic - b;
  T.genus = twice_genus / 2;

  // The outer loop: on a planar domain the one enclosing the largest area; on a
  // curved surface there is no canonical choice, take the longest (nothing later
  // depends on it for correctness).
  if (!T.boundary_loops.empty()) {
    std::size_t best = 0;
    double best_score = -1;
    const double nz[3] = {0, 0, 1};
    for (std::size_t i = 0; i < T.boundary_loops.size(); ++i) {
      double score = T.boundary_loops[i].length;
      if (T.planar) {
        std::vector<typename boost::property_traits<decltype(vpm)>::value_type> pts;
        for (halfedge_descriptor h : T.boundary_loops[i].halfedges) pts.push_back(get(vpm, source(h, tm)));
        score = std::abs(internal::projected_loop_area(pts, nz));
      }
      if (score > best_score) { best_score = score; best = i; }
    }
    T.boundary_loops[best].is_outer = true;
  }

  // Classification.
  if (T.components != 1) {
    T.reason = "the mesh has " + std::to_string(T.components) +
               " connected components; CGAL_QD plans one surface at a time (split the input)";
  } else if (!T.manifold) {
    T.reason = "the mesh is not manifold: " + std::to_string(T.non_manifold_vertices) +
               " pinched vertices (where two fans of faces meet in one vertex)";
  } else if (T.degenerate_faces > 0) {
    T.reason = "the mesh has " + std::to_string(T.degenerate_faces) +
               " degenerate (zero-area) triangles; remove them first (e.g. "
               "CGAL::Polygon_mesh_processing::remove_degenerate_faces)";
  } else if (twice_genus < 0 || twice_genus % 2 != 0) {
    T.reason = "inconsistent Euler characteristic " + std::to_string(T.euler_characteristic) + " with " +
               std::to_string(b) + " boundary loops";
  } else if (b == 0) {
    if (T.genus == 0) {
      T.surface_class = Surface_class::sphere;
      T.reason = "the surface is a closed sphere (genus 0, no boundary): it carries no non-zero holomorphic "
                 "quadratic differential without poles, so there are no trajectories to follow; cut it open "
                 "(remove a cap to make a disk) or add holes";
    } else {
      T.surface_class = T.genus == 1 ? Surface_class::closed_genus_one : Surface_class::closed_higher_genus;
    }
  } else if (T.genus > 0) {
    T.surface_class = Surface_class::open_with_genus;
    T.reason = "the surface has genus " + std::to_string(T.genus) + " and " + std::to_string(b) +
               " boundary loops; this version handles open surfaces of genus 0 and closed surfaces";
  } else {
    T.surface_class = b == 1 ? Surface_class::disk
                    : b == 2 ? Surface_class::annulus
                             : Surface_class::multiply_connected;
  }
  if (T.surface_class == Surface_class::invalid && T.reason.empty()) T.reason = "unclassifiable mesh";
  return T;
}

/// \brief Throws a `CGAL_QD::Error` saying why, unless the method applies to `T`.
template <class TriangleMesh>
void require_supported(const Topology<TriangleMesh>& T) {
  if (T.supported()) return;
  if (T.surface_class == Surface_class::invalid) throw invalid_input("invalid mesh: " + T.reason);
  throw unsupported_topology("unsupported surface: " + T.reason);
}

} // namespace CGAL_QD

#endif // CGAL_QD_TOPOLOGY_H
