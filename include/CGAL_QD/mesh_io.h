// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_MESH_IO_H
#define CGAL_QD_MESH_IO_H

/// \file mesh_io.h
/// Reading surface meshes (OFF, OBJ, PLY, STL) into a triangle mesh, with the
/// checks that turn a bad file into a clear message instead of a wrong result.

#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/internal/file_names.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace CGAL_QD {


/// True when the file extension is one `read_triangle_mesh()` understands.
inline bool is_mesh_file(const std::string& path) {
  const std::string e = internal::lower_extension(path);
  return e == "off" || e == "obj" || e == "ply" || e == "stl";
}

/// \brief Reads a surface mesh file into `tm` (any `MutableFaceGraph`).
///
/// Polygonal faces are triangulated; duplicated vertices are merged (STL stores
/// each triangle's corners separately). A file that cannot be read, holds no
/// face, has non-finite coordinates, or is not an orientable 2-manifold raises
/// `CGAL_QD::Error` with `Error_kind::invalid_input`.
template <class TriangleMesh>
void read_triangle_mesh(const std::string& path, TriangleMesh& tm) {
  using Point = typename boost::property_traits<
      typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;
  namespace PMP = CGAL::Polygon_mesh_processing;

  if (!is_mesh_file(path))
    throw invalid_input("'" + path + "': unknown mesh format (expected .off, .obj, .ply or .stl)");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw invalid_input("cannot open '" + path + "'");
    if (probe.peek() == std::ifstream::traits_type::eof()) throw invalid_input("'" + path + "' is empty");
  }

  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  try {
    ok = CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false));
  } catch (const std::exception& e) {
    throw invalid_input("'" + path + "' could not be parsed: " + e.what());
  }
  if (!ok) throw invalid_input("'" + path + "' could not be parsed as a mesh (truncated or malformed file?)");
  if (polygons.empty()) throw invalid_input("'" + path + "' contains no faces");
  for (const Point& p : points)
    if (!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
        !std::isfinite(CGAL::to_double(p.z())))
      throw invalid_input("'" + path + "' has a vertex with a non-finite coordinate (NaN or infinity)");
  for (const auto& poly : polygons) {
    if (poly.size() < 3) throw invalid_input("'" + path + "' has a face with fewer than 3 vertices");
    for (std::size_t i : poly)
      if (i >= points.size()) throw invalid_input("'" + path + "' has a face referring to a missing vertex");
    std::set<std::size_t> distinct(poly.begin(), poly.end());
    if (distinct.size() != poly.size())
      throw invalid_input("'" + path + "' has a face that repeats a vertex");
  }

  // STL has no shared vertices; other formats may repeat points too. Merging
  // exact duplicates restores the connectivity the file meant.
  PMP::merge_duplicate_points_in_polygon_soup(points, polygons);
  PMP::merge_duplicate_polygons_in_polygon_soup(points, polygons);

  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    // Inconsistent orientation can be fixed; non-manifold or non-orientable cannot
    // without changing the surface (orient_polygon_soup would duplicate vertices).
    std::vector<std::vector<std::size_t>> oriented = polygons;
    std::vector<Point> opoints = points;
    const bool clean = PMP::orient_polygon_soup(opoints, oriented);
    if (!clean || !PMP::is_polygon_soup_a_polygon_mesh(oriented))
      throw invalid_input("'" + path +
                          "' is not an orientable 2-manifold: some edge is shared by more than two faces, "
                          "some vertex joins separate fans of faces, or the faces cannot be oriented consistently");
    points.swap(opoints);
    polygons.swap(oriented);
  }

  clear(tm);
  PMP::polygon_soup_to_polygon_mesh(points, polygons, tm);
  if (!CGAL::is_triangle_mesh(tm)) {
    if (!PMP::triangulate_faces(tm))
      throw invalid_input("'" + path + "': some polygonal faces could not be triangulated");
  }
}

/// Writes `tm` to `path` in the format given by its extension (OFF, OBJ, PLY, STL).
template <class TriangleMesh>
void write_triangle_mesh(const std::string& path, const TriangleMesh& tm) {
  if (!is_mesh_file(path))
    throw invalid_argument("'" + path + "': unknown output mesh format (use .off, .obj, .ply or .stl)");
  if (!CGAL::IO::write_polygon_mesh(path, tm, CGAL::parameters::stream_precision(17)))
    throw invalid_argument("cannot write '" + path + "'");
}

} // namespace CGAL_QD

#endif // CGAL_QD_MESH_IO_H
