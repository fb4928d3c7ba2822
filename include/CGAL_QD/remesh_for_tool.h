// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_REMESH_FOR_TOOL_H
#define CGAL_QD_REMESH_FOR_TOOL_H

/// \file remesh_for_tool.h
/// Mesh from the tool, for mesh inputs (DESIGN.md §3b, remedy 6). The lanes and the
/// clearance curves are level sets of piecewise-linear functions: a mesh whose edges
/// are longer than about half the tool radius does not resolve them (measured: a
/// one-hole annulus planned at 13 % coverage, a perturbed blade.off at 70 %, points
/// missed on eight.off). `remesh_for_tool()` remeshes such a mesh isotropically
/// (CGAL::Polygon_mesh_processing::isotropic_remeshing, vertices projected back onto
/// the input surface) with its boundary and its creases kept: those edges are only
/// split, every input vertex on them stays where it is. Polygon domains are meshed for the tool
/// directly (`Polygon_meshing_options::tool_radius`).

#include <CGAL_QD/exceptions.h>

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <set>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL_QD {

/// \brief Parameters of `remesh_for_tool()`.
struct Tool_remeshing_options {
  /// A mesh is remeshed when its mean edge length, or the mean length of its border
  /// edges, exceeds this fraction of the tool radius.
  double trigger = 0.5;
  /// The target edge length of the remeshing, as a fraction of the tool radius
  /// (below the trigger, so that the result does not trigger again: the remeshed
  /// edges lie between 4/5 and 4/3 of the target).
  double target = 0.45;
  /// Iterations of split / collapse / flip / smooth.
  unsigned int iterations = 3;
  /// Edges whose faces meet at a dihedral angle sharper than this (degrees: the
  /// angle between their normals) are kept like the border, so that the creases of a
  /// part (a blade's edges) are not cut off. Planar meshes have none.
  double feature_angle = 60;
  /// A remeshing that would make more triangles than this is not done (the mesh is
  /// left as it is and `Tool_remeshing::done` is false, with the reason).
  std::size_t max_faces = 2000000;
};

/// \brief What `remesh_for_tool()` found and did.
struct Tool_remeshing {
  bool done = false;              ///< the mesh was remeshed
  double mean_edge = 0;           ///< before, over all edges
  double mean_border_edge = 0;    ///< before, over the border edges (0 for a closed mesh)
  double target_edge = 0;         ///< the target of the remeshing (also when not done)
  std::size_t faces_before = 0;
  std::size_t faces_after = 0;
  std::size_t crease_edges = 0;   ///< input edges kept as creases (see `feature_angle`)
  std::size_t border_faces_split = 0; ///< triangles with three border vertices split at their centroid
  std::string reason;             ///< why it was or was not remeshed, in words
};

namespace internal {

template <class M>
auto collect_garbage_if_any(M& m, int) -> decltype(m.collect_garbage(), void()) {
  m.collect_garbage();
}
template <class M>
void collect_garbage_if_any(M&, long) {}

/// The harmonic stage needs no triangle with its three vertices on the border
/// unless all three of its edges are border edges (DESIGN.md §3; see
/// mesh_polygon_domain.h): remeshing leaves such triangles at the corners of the
/// border. Each is split at its centroid; returns how many.
template <class TriangleMesh, class VertexPointMap>
std::size_t split_faces_with_three_border_vertices(TriangleMesh& tm, VertexPointMap vpm) {
  using GT = boost::graph_traits<TriangleMesh>;
  using Point = typename boost::property_traits<VertexPointMap>::value_type;
  std::vector<typename GT::halfedge_descriptor> to_split;
  for (auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    int border_vertices = 0, border_edges = 0;
    for (auto g : CGAL::halfedges_around_face(h, tm)) {
      if (CGAL::is_border(target(g, tm), tm)) ++border_vertices;
      if (CGAL::is_border(opposite(g, tm), tm)) ++border_edges;
    }
    if (border_vertices == 3 && border_edges < 3) to_split.push_back(h);
  }
  for (auto h : to_split) {
    const Point a = get(vpm, source(h, tm)), b = get(vpm, target(h, tm)), c = get(vpm, target(next(h, tm), tm));
    const auto g = CGAL::Euler::add_center_vertex(h, tm);
    put(vpm, target(g, tm),
        Point((a.x() + b.x() + c.x()) / 3, (a.y() + b.y() + c.y()) / 3, (a.z() + b.z() + c.z()) / 3));
  }
  return to_split.size();
}

} // namespace internal

/// \brief Remeshes `tm` for a tool of radius `radius` if its edges are too long to
/// resolve the lanes: see the file's comment and `Tool_remeshing_options`.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` whose faces are triangles
/// \param np optional named parameters: `vertex_point_map`
/// \returns what was measured and done; `tm` is changed only when `done`.
/// \throws invalid_argument if `radius` is not a positive finite number
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Tool_remeshing remesh_for_tool(TriangleMesh& tm, double radius, const Tool_remeshing_options& opt = {},
                               const NamedParameters& np = CGAL::parameters::default_values()) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  using GT = boost::graph_traits<TriangleMesh>;
  using edge_descriptor = typename GT::edge_descriptor;
  if (!(radius > 0) || !std::isfinite(radius))
    throw invalid_argument("remesh_for_tool: the tool radius must be a positive number");
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_property_map(CGAL::vertex_point, tm));
  Tool_remeshing r;
  r.faces_before = r.faces_after = num_faces(tm);
  r.target_edge = opt.target * radius;
  double sum = 0, border_sum = 0;
  std::size_t count = 0, border_count = 0;
  std::vector<edge_descriptor> border;
  for (edge_descriptor e : edges(tm)) {
    const double l = PMP::edge_length(e, tm, CGAL::parameters::vertex_point_map(vpm));
    sum += l;
    ++count;
    if (CGAL::is_border(e, tm)) {
      border_sum += l;
      ++border_count;
      border.push_back(e);
    }
  }
  r.mean_edge = count ? sum / double(count) : 0;
  r.mean_border_edge = border_count ? border_sum / double(border_count) : 0;
  std::ostringstream why;
  why.imbue(std::locale::classic());
  const double limit = opt.trigger * radius;
  if (r.mean_edge <= limit && r.mean_border_edge <= limit) {
    why << "the mean edge (" << r.mean_edge << ") is at most " << opt.trigger << " x the tool radius";
    r.reason = why.str();
    return r;
  }
  // an equilateral triangle of edge L has area sqrt(3)/4 L^2
  const double area = PMP::area(tm, CGAL::parameters::vertex_point_map(vpm));
  const double expected = area / (std::sqrt(3.0) / 4 * r.target_edge * r.target_edge);
  if (expected > double(opt.max_faces)) {
    why << "edges of " << r.target_edge << " would make about " << std::llround(expected) << " triangles, more than "
        << opt.max_faces << ": not remeshed";
    r.reason = why.str();
    return r;
  }
  // The border and the creases are kept: their edges are split to the target and
  // then protected, so that none of their vertices moves or goes and the outline is
  // the input's.
  std::unordered_map<edge_descriptor, bool> constrained_edges;
  auto ecm = boost::make_assoc_property_map(constrained_edges);
  PMP::detect_sharp_edges(tm, opt.feature_angle, ecm, CGAL::parameters::vertex_point_map(vpm));
  std::vector<edge_descriptor> kept = border;
  for (edge_descriptor e : edges(tm))
    if (!CGAL::is_border(e, tm) && get(ecm, e)) kept.push_back(e);
  r.crease_edges = kept.size() - border.size();
  for (edge_descriptor e : border) put(ecm, e, true);
  PMP::split_long_edges(kept, r.target_edge, tm, CGAL::parameters::edge_is_constrained_map(ecm).vertex_point_map(vpm));
  PMP::isotropic_remeshing(faces(tm), r.target_edge, tm,
                           CGAL::parameters::edge_is_constrained_map(ecm)
                               .protect_constraints(true)
                               .number_of_iterations(opt.iterations)
                               .vertex_point_map(vpm));
  internal::collect_garbage_if_any(tm, 0);
  r.border_faces_split = internal::split_faces_with_three_border_vertices(tm, vpm);
  r.done = true;
  r.faces_after = num_faces(tm);
  why << "the mean edge (" << r.mean_edge << ", border " << r.mean_border_edge << ") was more than " << opt.trigger
      << " x the tool radius: remeshed to edges of " << r.target_edge << " (border kept)";
  r.reason = why.str();
  return r;
}

} // namespace CGAL_QD

#endif
