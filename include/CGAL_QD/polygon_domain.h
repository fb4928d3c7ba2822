// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_POLYGON_DOMAIN_H
#define CGAL_QD_POLYGON_DOMAIN_H

/// \file polygon_domain.h
/// Planar domains (a polygon with holes) read from WKT, GeoJSON or CGAL's
/// polygon-with-holes text, checked, oriented, and projected to metres when
/// they are given in longitude/latitude. This is the input stage for fields,
/// rooms and yards; `mesh_polygon_domain.h` turns the result into a triangle
/// mesh for the rest of the pipeline.

#include <CGAL_QD/internal/file_names.h>
#include <CGAL_QD/default_types.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/geographic_projection.h>
#include <CGAL_QD/internal/polygon_formats.h>
#include <CGAL_QD/internal/polygon_validation.h>

#include <CGAL/Polygon_2_algorithms.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL_QD {

/// \brief How to read a planar-domain file.
struct Polygon_read_options {
  /// Whether coordinates are longitude/latitude (degrees, WGS 84, x = lon,
  /// y = lat) to be projected to metres.
  enum class Geographic {
    /// Decide from the file: GeoJSON is lon/lat (RFC 7946) unless its "crs"
    /// member names another system, a coordinate is out of lon/lat range or the
    /// domain spans more than 10 degrees (a sign of metres written without a
    /// "crs"); EWKT `SRID=4326;` is lon/lat; plain WKT and CGAL text, which carry
    /// no coordinate system, are lon/lat when `looks_geographic()` says so.
    automatic,
    yes, ///< always lon/lat; coordinates out of range are an error
    no   ///< never: coordinates are planar (metres or any other unit) as given
  };
  Geographic geographic = Geographic::automatic;
};

/// \brief A polygon with holes in the plane: the domain a robot covers.
///
/// After `validate_and_orient()` (which every reader calls) the rings are
/// simple, the outer ring is counterclockwise, the holes are clockwise, lie
/// strictly inside the outer ring and are pairwise disjoint, and no ring repeats
/// its first vertex at the end.
struct Polygon_domain {
  std::vector<Point_2> outer;
  std::vector<std::vector<Point_2>> holes;
  /// Set when the input was longitude/latitude and the coordinates above were
  /// projected to metres; `projection->inverse()` maps results (paths) back.
  std::optional<Geographic_projection> projection;

  /// Area of the outer ring minus the areas of the holes (shoelace formula), in
  /// the units of the coordinates (m^2 for projected input).
  double area() const
  {
    double a = std::abs(internal::signed_ring_area(outer));
    for (const auto& h : holes) a -= std::abs(internal::signed_ring_area(h));
    return a;
  }
};

/// \brief Cleans and checks a domain, fixing orientations silently.
///
/// Drops consecutive duplicate vertices and a repeated closing vertex; then
/// requires of each ring finite coordinates, at least 3 distinct vertices,
/// non-zero area and simplicity; requires every hole to lie strictly inside the
/// outer ring without touching it and the holes to be pairwise disjoint (no
/// touching, no nesting). Makes the outer ring counterclockwise and the holes
/// clockwise. Throws `invalid_input` with a message naming the ring ("outer
/// ring", "hole k", 1-based in file order) and, where cheap, the coordinates.
inline void validate_and_orient(Polygon_domain& d)
{
  std::vector<std::vector<Point_2>> rings;
  rings.reserve(d.holes.size() + 1);
  rings.push_back(std::move(d.outer));
  for (auto& h : d.holes) rings.push_back(std::move(h));
  d.holes.clear();
  try {
    for (std::size_t r = 0; r < rings.size(); ++r) internal::clean_ring(rings[r], r);
    const internal::Boundary_defect defect = internal::find_boundary_defect(rings);
    if (defect.found) internal::throw_boundary_defect(defect);
    internal::check_nesting(rings);
  } catch (...) {
    // Hand the rings back (some possibly cleaned already), then report.
    d.outer = std::move(rings[0]);
    for (std::size_t r = 1; r < rings.size(); ++r) d.holes.push_back(std::move(rings[r]));
    throw;
  }
  for (std::size_t r = 0; r < rings.size(); ++r) {
    // Exact for a simple polygon (orientation at its lexicographically smallest vertex).
    const CGAL::Orientation o = CGAL::orientation_2(rings[r].begin(), rings[r].end(), Kernel());
    const CGAL::Orientation wanted = r == 0 ? CGAL::COUNTERCLOCKWISE : CGAL::CLOCKWISE;
    if (o != wanted) std::reverse(rings[r].begin(), rings[r].end());
  }
  d.outer = std::move(rings[0]);
  for (std::size_t r = 1; r < rings.size(); ++r) d.holes.push_back(std::move(rings[r]));
}

namespace internal {

/// Largest lon/lat extent (degrees) projected with one local transverse
/// Mercator; beyond it the scale error exceeds ~0.2 % and the domain is not a
/// robot's work area anyway.
constexpr double max_geographic_extent_degrees = 10.0;

inline bool in_lonlat_range(const Point_2& p)
{
  return p.x() >= -180 && p.x() <= 180 && p.y() >= -90 && p.y() <= 90;
}

/// Raw rings to a checked domain: validation in the file's coordinates (so
/// messages quote what the person wrote), the lon/lat decision, projection, and
/// validation again in metres (projection bends lines by nanometres; a domain
/// that was valid only by that margin is reported, not meshed wrongly).
inline Polygon_domain finish_domain(Raw_polygon raw, const Polygon_read_options& opt, bool lonlat_by_default)
{
  if (raw.rings.empty()) throw invalid_input("the input contains no polygon");
  Polygon_domain d;
  d.outer = std::move(raw.rings[0]);
  for (std::size_t r = 1; r < raw.rings.size(); ++r) d.holes.push_back(std::move(raw.rings[r]));

  // A lon/lat ring across the antimeridian jumps from +180 to -180: read as
  // written it spans the whole globe (its holes then cross it, or, taken as
  // planar, it is a 360 x 0.01 sliver). Shifting the western longitudes by 360
  // makes it continuous. Decided on the raw rings, before the validation, which
  // would otherwise judge the jumping rings.
  bool unwrap = false;
  {
    double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, uxmin = xmin, uxmax = -xmin;
    double ymin = xmin, ymax = -xmin;
    bool in_range = true, any = false;
    auto scan = [&](const std::vector<Point_2>& ring) {
      for (const Point_2& p : ring) {
        any = true;
        in_range = in_range && in_lonlat_range(p); // false for NaN too
        const double x = p.x(), ux = x < 0 ? x + 360 : x;
        xmin = (std::min)(xmin, x); xmax = (std::max)(xmax, x);
        uxmin = (std::min)(uxmin, ux); uxmax = (std::max)(uxmax, ux);
        ymin = (std::min)(ymin, p.y()); ymax = (std::max)(ymax, p.y());
      }
    };
    scan(d.outer);
    for (const auto& h : d.holes) scan(h);
    const double uextent = (std::max)(uxmax - uxmin, ymax - ymin);
    if (any && in_range && xmax - xmin > 180 && uextent <= max_geographic_extent_degrees) {
      switch (opt.geographic) {
      case Polygon_read_options::Geographic::no: break;
      case Polygon_read_options::Geographic::yes: unwrap = true; break;
      case Polygon_read_options::Geographic::automatic:
        if (raw.crs == Declared_crs::geographic || (raw.crs == Declared_crs::unspecified && lonlat_by_default))
          unwrap = true;
        else if (raw.crs == Declared_crs::unspecified) // as looks_geographic(), on the unwrapped extents
          unwrap = uxmax - uxmin < 5 && ymax - ymin < 5;
        break;
      }
    }
  }
  if (unwrap) {
    auto shift = [](std::vector<Point_2>& ring) {
      for (Point_2& p : ring)
        if (p.x() < 0) p = Point_2(p.x() + 360, p.y());
    };
    shift(d.outer);
    for (auto& h : d.holes) shift(h);
    try {
      validate_and_orient(d);
    } catch (const Error& e) {
      throw invalid_input(std::string("the ring crosses the antimeridian; after adding 360 degrees to the "
                                      "western (negative) longitudes: ") + e.what());
    }
  } else {
    validate_and_orient(d);
  }

  std::vector<Point_2> all(d.outer);
  for (const auto& h : d.holes) all.insert(all.end(), h.begin(), h.end());
  const Point_2* out_of_range = nullptr;
  if (!unwrap)
    for (const Point_2& p : all)
      if (!in_lonlat_range(p)) { out_of_range = &p; break; }
  double xmin = all[0].x(), xmax = xmin, ymin = all[0].y(), ymax = ymin;
  for (const Point_2& p : all) {
    xmin = (std::min)(xmin, p.x()); xmax = (std::max)(xmax, p.x());
    ymin = (std::min)(ymin, p.y()); ymax = (std::max)(ymax, p.y());
  }
  const double extent = (std::max)(xmax - xmin, ymax - ymin);

  bool geographic = false;
  std::string reason;
  switch (opt.geographic) {
  case Polygon_read_options::Geographic::no: geographic = false; break;
  case Polygon_read_options::Geographic::yes: geographic = true; reason = "the caller said so"; break;
  case Polygon_read_options::Geographic::automatic:
    if (unwrap) geographic = true;
    else if (raw.crs == Declared_crs::planar) geographic = false;
    else if (raw.crs == Declared_crs::geographic) { geographic = true; reason = "the file declares " + raw.crs_name; }
    else if (lonlat_by_default) geographic = !out_of_range && extent <= max_geographic_extent_degrees;
    else geographic = looks_geographic(all);
    break;
  }
  if (!geographic) return d;

  if (out_of_range)
    throw invalid_input("coordinate " + format_point(*out_of_range) +
                        " is not a longitude/latitude pair (longitude must be in [-180, 180], latitude in "
                        "[-90, 90]), but the input was taken as longitude/latitude because " + reason);
  if (extent > max_geographic_extent_degrees) {
    std::ostringstream s;
    s << "the longitude/latitude domain spans " << extent << " degrees; CGAL_QD projects geographic "
      << "domains with one local transverse Mercator, accurate only for domains up to "
      << max_geographic_extent_degrees << " degrees across: project the data yourself and pass planar coordinates";
    throw invalid_input(s.str());
  }
  // The bounding-box centre of the outer ring: every vertex is within a few
  // kilometres of it, where the projection's scale error is negligible.
  double lon0 = 0.5 * (xmin + xmax);
  if (lon0 > 180) lon0 -= 360; // PROJ takes longitudes relative to lon_0, so the shifted ones project alike
  Geographic_projection projection(lon0, 0.5 * (ymin + ymax));
  for (Point_2& p : d.outer) p = projection.forward(p);
  for (auto& h : d.holes)
    for (Point_2& p : h) p = projection.forward(p);
  try {
    validate_and_orient(d);
  } catch (const Error& e) {
    throw invalid_input(std::string("after projecting the longitude/latitude input to metres: ") + e.what());
  }
  d.projection = std::move(projection);
  return d;
}

/// The rings in the input's coordinates: lon/lat when the domain was projected.
inline std::vector<std::vector<Point_2>> rings_in_input_coordinates(const Polygon_domain& d)
{
  std::vector<std::vector<Point_2>> rings;
  rings.push_back(d.outer);
  for (const auto& h : d.holes) rings.push_back(h);
  if (d.projection)
    for (auto& r : rings)
      for (Point_2& p : r) p = d.projection->inverse(p);
  return rings;
}


} // namespace internal

/// \brief Reads a domain from WKT text: `POLYGON ((x y, ...), (hole), ...)` or a
/// `MULTIPOLYGON` holding exactly one polygon. Z/M ordinates are dropped; an
/// EWKT `SRID=n;` prefix is honoured for the lon/lat decision.
inline Polygon_domain parse_wkt(std::string text, const Polygon_read_options& opt = {})
{
  internal::strip_utf8_bom(text);
  return internal::finish_domain(internal::Wkt_reader(text).read(), opt, false);
}

/// \brief Reads a domain from GeoJSON text: a Polygon or MultiPolygon geometry,
/// a Feature, or a FeatureCollection with exactly one polygon among its
/// features (features of other geometry types are ignored).
inline Polygon_domain parse_geojson(std::string text, const Polygon_read_options& opt = {})
{
  internal::strip_utf8_bom(text);
  return internal::finish_domain(internal::read_geojson_raw(text), opt, true);
}

/// \brief Reads a domain from CGAL's `Polygon_with_holes_2` text format (outer
/// boundary as "n x1 y1 ... xn yn", then the number of holes, then the holes).
inline Polygon_domain parse_cgal_polygon_with_holes(std::string text, const Polygon_read_options& opt = {})
{
  internal::strip_utf8_bom(text);
  return internal::finish_domain(internal::read_cgal_text_raw(text), opt, false);
}

/// \brief Reads a domain from a file.
///
/// The format comes from the extension (`.wkt`; `.geojson` or `.json`; `.dat`,
/// as CGAL's demos name polygon-with-holes files) and, for any other extension,
/// from the content: `{` starts GeoJSON, a letter starts WKT, a number starts
/// CGAL text. Every error message starts with the path.
inline Polygon_domain read_polygon_domain(const std::string& path, const Polygon_read_options& opt = {})
{
  std::ifstream in(path, std::ios::binary);
  if (!in) throw invalid_input(path + ": cannot open the file for reading");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw invalid_input(path + ": read error");
  std::size_t start = 0;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) start = 3; // UTF-8 byte order mark (Windows editors)
  while (start < text.size() && std::isspace(static_cast<unsigned char>(text[start]))) ++start;
  if (start == text.size()) throw invalid_input(path + ": the file is empty; expected a polygon domain");
  text.erase(0, start);

  const std::string ext = internal::lower_extension(path);
  enum { wkt, geojson, cgal } format;
  if (ext == "wkt") format = wkt;
  else if (ext == "geojson" || ext == "json") format = geojson;
  else if (ext == "dat") format = cgal;
  else {
    const unsigned char c = static_cast<unsigned char>(text[0]);
    if (c == '{') format = geojson;
    else if (std::isalpha(c)) format = wkt;
    else if (std::isdigit(c) || c == '+' || c == '-' || c == '.') format = cgal;
    else
      throw invalid_input(path + ": unknown format; expected WKT (.wkt), GeoJSON (.geojson) or CGAL "
                                 "polygon-with-holes text (.dat)");
  }
  try {
    switch (format) {
    case wkt: return parse_wkt(text, opt);
    case geojson: return parse_geojson(text, opt);
    case cgal: default: return parse_cgal_polygon_with_holes(text, opt);
    }
  } catch (const Error& e) {
    throw Error(e.kind(), path + ": " + e.what());
  }
}

/// \brief WKT `POLYGON` of the domain, in the input's coordinates (lon/lat when
/// `projection` is set; clear it to write metres). Numbers are written in the
/// shortest form that reads back exactly.
inline std::string to_wkt(const Polygon_domain& d)
{
  const auto rings = internal::rings_in_input_coordinates(d);
  std::vector<const std::vector<Point_2>*> ptrs;
  for (const auto& r : rings) ptrs.push_back(&r);
  return internal::rings_to_wkt(ptrs);
}

/// \brief GeoJSON Feature with a Polygon geometry, in the input's coordinates.
/// A projected domain is written as lon/lat (RFC 7946). A planar domain gets a
/// "crs" member naming `urn:cgal_qd:crs:planar`, so that readers (this one
/// included) do not take coordinates that happen to lie in [-180,180] x
/// [-90,90] for degrees.
inline std::string to_geojson(const Polygon_domain& d)
{
  const auto rings = internal::rings_in_input_coordinates(d);
  nlohmann::json coords = nlohmann::json::array();
  for (const auto& r : rings) {
    nlohmann::json ring = nlohmann::json::array();
    for (std::size_t i = 0; i <= r.size(); ++i) ring.push_back({r[i % r.size()].x(), r[i % r.size()].y()});
    coords.push_back(std::move(ring));
  }
  nlohmann::json j = {{"type", "Feature"},
                      {"properties", nlohmann::json::object()},
                      {"geometry", {{"type", "Polygon"}, {"coordinates", std::move(coords)}}}};
  if (!d.projection) j["crs"] = {{"type", "name"}, {"properties", {{"name", "urn:cgal_qd:crs:planar"}}}};
  return j.dump() + "\n";
}

/// \brief CGAL polygon-with-holes text of the domain, in the input's coordinates.
inline std::string to_cgal_polygon_with_holes(const Polygon_domain& d)
{
  const auto rings = internal::rings_in_input_coordinates(d);
  std::string out;
  auto write_ring = [&out](const std::vector<Point_2>& r) {
    out += std::to_string(r.size()) + "\n";
    for (const Point_2& p : r) {
      internal::append_number(out, p.x());
      out += ' ';
      internal::append_number(out, p.y());
      out += '\n';
    }
  };
  write_ring(rings[0]);
  out += "\n" + std::to_string(rings.size() - 1) + "\n";
  for (std::size_t r = 1; r < rings.size(); ++r) {
    out += '\n';
    write_ring(rings[r]);
  }
  return out;
}

/// \brief Writes the domain to a file, the format chosen by the extension as in
/// `read_polygon_domain()`.
inline void write_polygon_domain(const Polygon_domain& d, const std::string& path)
{
  const std::string ext = internal::lower_extension(path);
  std::string text;
  if (ext == "wkt") text = to_wkt(d);
  else if (ext == "geojson" || ext == "json") text = to_geojson(d);
  else if (ext == "dat") text = to_cgal_polygon_with_holes(d);
  else throw invalid_argument(path + ": unknown extension; use .wkt, .geojson or .dat");
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw invalid_argument(path + ": cannot write the file");
}

} // namespace CGAL_QD

#endif // CGAL_QD_POLYGON_DOMAIN_H
