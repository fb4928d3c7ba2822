// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_MESH_IO_H
#define CGAL_QD_MESH_IO_H

/// \file mesh_io.h
/// Reading surface meshes (OFF, OBJ, PLY, STL) into a triangle mesh, with the
/// checks that turn a bad file into a clear message instead of a wrong result.

#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/internal/file_names.h>
#include <CGAL_QD/internal/input_text.h>

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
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
#include <iomanip>
#include <locale>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL_QD {


/// True when the file extension is one `read_triangle_mesh()` understands.
inline bool is_mesh_file(const std::string& path) {
  const std::string e = internal::lower_extension(path);
  return e == "off" || e == "obj" || e == "ply" || e == "stl";
}

namespace internal {

/// Longest edge over median edge beyond which a mesh is refused: a few vertices
/// pulled far away (spikes, a stray vertex at 1e6) give such ratios; refined CAD
/// and scanned meshes stay below 100. The planner's tracing and meshing steps are
/// scaled to typical edges and do not survive edges 1e4 times longer.
constexpr double max_edge_length_spread = 1.0e4;
/// Height over longest edge below which a triangle counts as degenerate: its
/// cotangent weights exceed ~1e10, and the harmonic solve is meaningless.
constexpr double min_triangle_height_ratio = 1.0e-10;

/// Refuses meshes the later stages cannot handle although they are 2-manifolds:
/// zero-area or needle faces, and edge lengths spread over many orders of magnitude.
template <class TriangleMesh>
void check_mesh_geometry(const TriangleMesh& tm, const std::string& name)
{
  auto vpm = get(CGAL::vertex_point, tm);
  std::vector<double> lengths;
  lengths.reserve(num_edges(tm));
  for (auto e : edges(tm))
    lengths.push_back(std::sqrt(CGAL::to_double(CGAL::squared_distance(get(vpm, source(e, tm)), get(vpm, target(e, tm))))));
  if (lengths.empty()) return;
  std::size_t index = 0;
  for (auto f : faces(tm)) {
    ++index;
    const auto h = halfedge(f, tm);
    const auto& p = get(vpm, source(h, tm));
    const auto& q = get(vpm, target(h, tm));
    const auto& r = get(vpm, target(next(h, tm), tm));
    auto where = [&] {
      std::ostringstream s;
      s.imbue(std::locale::classic());
      s << std::setprecision(12) << "(" << p << "), (" << q << "), (" << r << ")";
      return s.str();
    };
    if (CGAL::collinear(p, q, r))
      throw invalid_input("'" + name + "' has a degenerate face (zero area: its corners " + where() +
                          " are collinear); remove it, e.g. with CGAL::Polygon_mesh_processing::remove_degenerate_faces");
    const double a2 = CGAL::to_double(CGAL::squared_area(p, q, r));
    const double l2 = (std::max)({CGAL::to_double(CGAL::squared_distance(p, q)), CGAL::to_double(CGAL::squared_distance(q, r)),
                                  CGAL::to_double(CGAL::squared_distance(r, p))});
    // height/longest = 2 area / longest^2
    if (4 * a2 < CGAL::square(min_triangle_height_ratio) * l2 * l2) {
      std::ostringstream s;
      s.imbue(std::locale::classic());
      s << "'" << name << "' has a needle face (its height is less than " << min_triangle_height_ratio
        << " times its longest edge) at " << where()
        << "; such faces make the harmonic solve meaningless: remesh or remove them";
      throw invalid_input(s.str());
    }
  }
  std::vector<double> sorted = lengths;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double longest = *std::max_element(lengths.begin(), lengths.end());
  if (longest > max_edge_length_spread * median) {
    std::ostringstream s;
    s.imbue(std::locale::classic());
    s << "'" << name << "' has edges " << longest / median << " times longer than its median edge (" << longest
      << " against " << median << "): some vertices are far from the rest (spikes?). CGAL_QD refuses meshes whose "
      << "longest edge exceeds " << max_edge_length_spread << " times the median; fix or remove the stray vertices";
    throw invalid_input(s.str());
  }
}

/// A face of the soup as CGAL's readers fill it: they size it to the vertex count
/// written in the file before reading the indices ("1000000000 0 1 2" in an OFF
/// would allocate 8 GB). The bound is the size of the file: each index takes a byte.
struct Bounded_face : std::vector<std::size_t> {
  inline static thread_local std::size_t max_size = 0;
  void resize(std::size_t n)
  {
    if (n > max_size)
      throw invalid_input("a face claims " + std::to_string(n) + " vertices, more than the file can hold");
    std::vector<std::size_t>::resize(n);
  }
};

template <class Point>
bool read_mesh_soup_unchecked(std::string& bytes, const std::string& ext, const std::string& name,
                              std::vector<Point>& points, std::vector<Bounded_face>& polygons)
{
  if (ext == "stl") {
    // A BOM before "solid" (an ASCII STL saved by a Windows editor); a binary
    // header may begin with anything, so it is left alone.
    if (bytes.compare(0, 8, "\xEF\xBB\xBFsolid") == 0) strip_utf8_bom(bytes);
    check_stl_counts(bytes, name);
    {
      std::istringstream is(bytes, std::ios::binary);
      CGAL::IO::set_mode(is, CGAL::IO::BINARY);
      if (CGAL::IO::read_STL(is, points, polygons, CGAL::parameters::verbose(false))) return true;
    }
    points.clear();
    polygons.clear();
    std::istringstream is(bytes);
    CGAL::IO::set_mode(is, CGAL::IO::ASCII);
    return CGAL::IO::read_STL(is, points, polygons, CGAL::parameters::verbose(false).use_binary_mode(false));
  }
  strip_utf8_bom(bytes);
  std::istringstream is(bytes, std::ios::binary);
  if (ext == "off") {
    check_off_counts(bytes, name);
    return CGAL::IO::read_OFF(is, points, polygons, CGAL::parameters::verbose(false));
  }
  if (ext == "ply") {
    bytes = canonical_ply(bytes, name);
    is.str(bytes);
    CGAL::IO::set_mode(is, CGAL::IO::BINARY);
    return CGAL::IO::read_PLY(is, points, polygons, CGAL::parameters::verbose(false));
  }
  return CGAL::IO::read_OBJ(is, points, polygons, CGAL::parameters::verbose(false));
}

/// Parses mesh bytes in format `ext` (off, obj, ply, stl) into a soup. Throws
/// on a count in a header or a face that the file cannot hold; returns CGAL's verdict.
template <class Point>
bool read_mesh_soup(std::string bytes, const std::string& ext, const std::string& name, std::vector<Point>& points,
                    std::vector<std::vector<std::size_t>>& polygons)
{
  std::vector<Bounded_face> faces;
  Bounded_face::max_size = bytes.size();
  bool ok = false;
  try {
    ok = read_mesh_soup_unchecked(bytes, ext, name, points, faces);
  } catch (const Error& e) {
    if (e.kind() == Error_kind::invalid_input && std::string(e.what()).rfind("a face claims", 0) == 0)
      throw invalid_input("'" + name + "': " + e.what());
    throw;
  }
  polygons.clear();
  polygons.reserve(faces.size());
  for (auto& f : faces) polygons.push_back(std::move(static_cast<std::vector<std::size_t>&>(f)));
  return ok;
}

} // namespace internal

/// \brief Reads a surface mesh from the bytes of a file in format `ext` ("off",
/// "obj", "ply" or "stl"); `name` is used in messages. See `read_triangle_mesh()`.
template <class TriangleMesh>
void read_triangle_mesh_from_bytes(const std::string& bytes, const std::string& ext, const std::string& name,
                                   TriangleMesh& tm) {
  using Point = typename boost::property_traits<
      typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;
  namespace PMP = CGAL::Polygon_mesh_processing;

  if (bytes.empty()) throw invalid_input("'" + name + "' is empty");
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  try {
    ok = internal::read_mesh_soup(bytes, ext, name, points, polygons);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw invalid_input("'" + name + "' could not be parsed: " + e.what());
  }
  if (!ok) throw invalid_input("'" + name + "' could not be parsed as a mesh (truncated or malformed file?)");
  if (polygons.empty()) throw invalid_input("'" + name + "' contains no faces");
  for (const Point& p : points)
    if (!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
        !std::isfinite(CGAL::to_double(p.z())))
      throw invalid_input("'" + name + "' has a vertex with a non-finite coordinate (NaN or infinity)");
  auto check_faces = [&](const char* how) {
    for (const auto& poly : polygons) {
      if (poly.size() < 3) throw invalid_input("'" + name + "' has a face with fewer than 3 vertices");
      for (std::size_t i : poly)
        if (i >= points.size()) throw invalid_input("'" + name + "' has a face referring to a missing vertex");
      std::set<std::size_t> distinct(poly.begin(), poly.end());
      if (distinct.size() != poly.size()) throw invalid_input("'" + name + "' has a face that repeats a vertex" + how);
    }
  };
  check_faces("");

  // STL has no shared vertices; other formats may repeat points too. Merging
  // exact duplicates restores the connectivity the file meant.
  PMP::merge_duplicate_points_in_polygon_soup(points, polygons);
  check_faces(" (two of its corners are at the same point: a degenerate face)");
  {
    // A face given twice (or once each way round) is either a modelling error or
    // two sheets glued together; merging silently would hide which was meant.
    std::map<std::vector<std::size_t>, std::size_t> seen;
    for (std::size_t f = 0; f < polygons.size(); ++f) {
      std::vector<std::size_t> key = polygons[f];
      std::sort(key.begin(), key.end());
      const auto ins = seen.emplace(key, f);
      if (!ins.second)
        throw invalid_input("'" + name + "': face " + std::to_string(f + 1) + " has the same vertices as face " +
                            std::to_string(ins.first->second + 1) +
                            " (a duplicated face, possibly with the opposite orientation); remove the duplicate");
    }
  }

  // A vertex that no face uses (a stray point, or the middle of a hole cut out of a
  // grid) carries no surface; left in, it is a Laplacian row of zeros that no solver
  // can factor (issue 13: "could not be factored" on a quad grid with a hole).
  PMP::remove_isolated_points_in_polygon_soup(points, polygons);

  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    // Inconsistent orientation can be fixed; non-manifold or non-orientable cannot
    // without changing the surface (orient_polygon_soup would duplicate vertices).
    std::vector<std::vector<std::size_t>> oriented = polygons;
    std::vector<Point> opoints = points;
    const bool clean = PMP::orient_polygon_soup(opoints, oriented);
    if (!clean || !PMP::is_polygon_soup_a_polygon_mesh(oriented))
      throw invalid_input("'" + name +
                          "' is not an orientable 2-manifold: some edge is shared by more than two faces, "
                          "some vertex joins separate fans of faces, or the faces cannot be oriented consistently");
    points.swap(opoints);
    polygons.swap(oriented);
  }

  clear(tm);
  PMP::polygon_soup_to_polygon_mesh(points, polygons, tm);
  if (!CGAL::is_triangle_mesh(tm)) {
    if (!PMP::triangulate_faces(tm))
      throw invalid_input("'" + name + "': some polygonal faces could not be triangulated");
  }
  internal::check_mesh_geometry(tm, name);
}

/// \brief Reads a surface mesh file into `tm` (any `MutableFaceGraph`).
///
/// Polygonal faces are triangulated; duplicated vertices are merged (STL stores
/// each triangle's corners separately); a UTF-8 byte-order mark is skipped. A
/// file that cannot be read, holds no face, has non-finite coordinates, a header
/// count the file cannot hold, a duplicated face, a degenerate (zero-area or
/// needle) face, edges spread over more than four orders of magnitude, or is not
/// an orientable 2-manifold raises `CGAL_QD::Error` with `Error_kind::invalid_input`.
template <class TriangleMesh>
void read_triangle_mesh(const std::string& path, TriangleMesh& tm) {
  if (!is_mesh_file(path))
    throw invalid_input("'" + path + "': unknown mesh format (expected .off, .obj, .ply or .stl)");
  read_triangle_mesh_from_bytes(internal::read_file_bytes(path), internal::lower_extension(path), path, tm);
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
