// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_POLYGON_FORMATS_H
#define CGAL_QD_INTERNAL_POLYGON_FORMATS_H

/// \file internal/polygon_formats.h
/// Syntax of the three planar-domain formats (WKT, GeoJSON, CGAL's
/// polygon-with-holes text), read into raw rings; the geometry checks and the
/// projection are done by `polygon_domain.h`. Numbers are read with
/// `std::from_chars` and written with `std::to_chars`, so the result does not
/// depend on the global C locale (a German locale would read "1.5" as 1) and
/// written coordinates read back bit for bit.

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/internal/input_text.h>

#include <nlohmann/json.hpp>
#include <proj.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// What a file says about its coordinates, before the caller's options decide.
enum class Declared_crs {
  unspecified, ///< the format or the file says nothing (WKT, CGAL text, GeoJSON without "crs")
  geographic,  ///< longitude/latitude (GeoJSON "crs" naming CRS84/EPSG:4326, EWKT SRID=4326)
  planar       ///< some other, projected or local, coordinate system
};

struct Raw_polygon {
  std::vector<std::vector<Point_2>> rings; ///< rings[0] is the outer ring
  Declared_crs crs = Declared_crs::unspecified;
  std::string crs_name; ///< as written in the file, for messages
};

inline std::string excerpt(const std::string& s, std::size_t pos, std::size_t len = 24)
{
  std::string e = s.substr(pos, len);
  for (char& c : e)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  return e;
}

inline std::string to_upper(std::string s)
{
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

/// Parses a whole token as a double (accepting a leading '+', which
/// `from_chars` does not). Returns false if the token is not entirely a number
/// or is out of the range of double; "nan" and "inf" are accepted here and
/// rejected by the validation, with a message that names the ring.
inline bool parse_double(const char* first, const char* last, double& value)
{
  if (first != last && *first == '+') ++first;
  if (first == last) return false;
  const auto r = std::from_chars(first, last, value);
  return r.ec == std::errc() && r.ptr == last;
}

inline void append_number(std::string& out, double v)
{
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v); // shortest form that reads back exactly
  out.append(buf, r.ptr);
}

// ------------------------------------------------------------------ WKT

/// Recursive-descent reader for `POLYGON`, `MULTIPOLYGON` (one polygon) and the
/// EWKT `SRID=n;` prefix, with Z/M ordinates accepted and dropped.
class Wkt_reader {
public:
  explicit Wkt_reader(const std::string& text) : s_(text) {}

  Raw_polygon read()
  {
    Raw_polygon out;
    skip_ws();
    if (s_.size() - pos_ >= 5 && to_upper(s_.substr(pos_, 5)) == "SRID=") {
      pos_ += 5;
      const std::size_t start = pos_;
      while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) ++pos_;
      const std::string srid = s_.substr(start, pos_ - start);
      if (srid.empty()) fail("expected a number after 'SRID='");
      expect(';', "after the SRID");
      out.crs_name = "EPSG:" + srid;
      if (srid == "4326" || srid == "4258" || srid == "4269") out.crs = Declared_crs::geographic;
      else if (srid != "0") out.crs = Declared_crs::planar;
      skip_ws();
    }
    const std::size_t kw_pos = pos_;
    const std::string kw = to_upper(word());
    if (kw != "POLYGON" && kw != "MULTIPOLYGON") {
      static const char* other_types[] = {"POINT", "LINESTRING", "MULTIPOINT", "MULTILINESTRING",
                                          "GEOMETRYCOLLECTION", "TRIANGLE", "TIN", "POLYHEDRALSURFACE",
                                          "CIRCULARSTRING", "CURVEPOLYGON", "MULTISURFACE"};
      for (const char* t : other_types)
        if (kw == t)
          throw invalid_input("WKT geometry " + kw + " is not a polygon; CGAL_QD needs a POLYGON "
                              "(or a MULTIPOLYGON with exactly one polygon)");
      pos_ = kw_pos;
      fail("expected POLYGON or MULTIPOLYGON");
    }
    skip_ws();
    const std::size_t dim_pos = pos_;
    const std::string dims = to_upper(word());
    if (dims == "Z" || dims == "M") dimension_ = 3;
    else if (dims == "ZM") dimension_ = 4;
    else pos_ = dim_pos;
    skip_ws();
    const std::size_t empty_pos = pos_;
    if (to_upper(word()) == "EMPTY") throw invalid_input("the WKT polygon is EMPTY: there is no domain to cover");
    pos_ = empty_pos;

    if (kw == "POLYGON") {
      out.rings = polygon();
    } else {
      expect('(', "to open the MULTIPOLYGON");
      std::size_t count = 0;
      do {
        auto p = polygon();
        if (count++ == 0) out.rings = std::move(p);
      } while (accept(','));
      expect(')', "to close the MULTIPOLYGON");
      if (count != 1)
        throw invalid_input("the WKT MULTIPOLYGON has " + std::to_string(count) +
                            " polygons; CGAL_QD plans on exactly one polygon (one connected domain), "
                            "so split the file or plan each part separately");
    }
    skip_ws();
    if (pos_ < s_.size() && s_[pos_] == ';') ++pos_;
    skip_ws();
    if (pos_ != s_.size()) fail("unexpected text after the polygon");
    return out;
  }

private:
  [[noreturn]] void fail(const std::string& what) const
  {
    std::string msg = "not valid WKT: " + what + " at character " + std::to_string(pos_ + 1);
    if (pos_ < s_.size()) msg += " (found '" + excerpt(s_, pos_) + "')";
    else msg += " (end of text)";
    throw invalid_input(msg);
  }
  void skip_ws()
  {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool accept(char c)
  {
    skip_ws();
    if (pos_ < s_.size() && s_[pos_] == c) { ++pos_; return true; }
    return false;
  }
  void expect(char c, const char* context)
  {
    if (!accept(c)) fail(std::string("expected '") + c + "' " + context);
  }
  std::string word()
  {
    const std::size_t start = pos_;
    while (pos_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[pos_]))) ++pos_;
    return s_.substr(start, pos_ - start);
  }
  bool number(double& v)
  {
    skip_ws();
    const std::size_t start = pos_;
    while (pos_ < s_.size() && !std::isspace(static_cast<unsigned char>(s_[pos_])) && s_[pos_] != ',' &&
           s_[pos_] != '(' && s_[pos_] != ')')
      ++pos_;
    if (start == pos_) return false;
    if (!parse_double(s_.data() + start, s_.data() + pos_, v)) {
      pos_ = start;
      fail("expected a number");
    }
    return true;
  }
  std::vector<Point_2> ring()
  {
    expect('(', "to open a ring");
    std::vector<Point_2> r;
    do {
      double c[4];
      int k = 0;
      while (k < 4 && number(c[k])) ++k;
      if (k < 2) fail("expected a coordinate 'x y'");
      if (dimension_ != 0 && k != dimension_)
        fail("expected " + std::to_string(dimension_) + " ordinates per coordinate");
      r.emplace_back(c[0], c[1]);
    } while (accept(','));
    expect(')', "to close a ring (or ',' before the next coordinate)");
    return r;
  }
  std::vector<std::vector<Point_2>> polygon()
  {
    expect('(', "to open the polygon");
    std::vector<std::vector<Point_2>> rings;
    do rings.push_back(ring());
    while (accept(','));
    expect(')', "to close the polygon");
    return rings;
  }

  const std::string& s_;
  std::size_t pos_ = 0;
  int dimension_ = 0; // 0: 2 to 4 ordinates accepted
};

inline std::string rings_to_wkt(const std::vector<const std::vector<Point_2>*>& rings)
{
  std::string out = "POLYGON (";
  for (std::size_t r = 0; r < rings.size(); ++r) {
    out += r ? ", (" : "(";
    const auto& ring = *rings[r];
    for (std::size_t i = 0; i <= ring.size(); ++i) { // closed: first vertex repeated
      const Point_2& p = ring[i % ring.size()];
      if (i) out += ", ";
      append_number(out, p.x());
      out += ' ';
      append_number(out, p.y());
    }
    out += ')';
  }
  out += ")\n";
  return out;
}

// ------------------------------------------------------------------ GeoJSON

/// Whether a GeoJSON (2008) "crs" name denotes longitude/latitude. PROJ answers
/// when it knows the name (it needs its database for that); otherwise the usual
/// spellings of WGS 84 decide, and anything else counts as planar.
inline bool crs_name_is_geographic(const std::string& name)
{
  PJ_CONTEXT* ctx = proj_context_create();
  if (ctx) {
    proj_log_level(ctx, PJ_LOG_NONE);
    PJ* crs = proj_create(ctx, name.c_str());
    if (crs) {
      const PJ_TYPE t = proj_get_type(crs);
      proj_destroy(crs);
      proj_context_destroy(ctx);
      return t == PJ_TYPE_GEOGRAPHIC_2D_CRS || t == PJ_TYPE_GEOGRAPHIC_3D_CRS || t == PJ_TYPE_GEOGRAPHIC_CRS;
    }
    proj_context_destroy(ctx);
  }
  const std::string u = to_upper(name);
  return u.find("CRS84") != std::string::npos || u.find("CRS:84") != std::string::npos ||
         (u.size() >= 4 && u.compare(u.size() - 4, 4, "4326") == 0);
}

inline Point_2 geojson_position(const nlohmann::json& p)
{
  if (!p.is_array() || p.size() < 2 || !p[0].is_number() || !p[1].is_number())
    throw invalid_input("GeoJSON: a position must be an array of 2 or 3 numbers, found " + p.dump());
  return Point_2(p[0].get<double>(), p[1].get<double>());
}

inline std::vector<std::vector<Point_2>> geojson_polygon(const nlohmann::json& coords)
{
  if (!coords.is_array() || coords.empty())
    throw invalid_input("GeoJSON: the coordinates of a Polygon must be a non-empty array of rings");
  std::vector<std::vector<Point_2>> rings;
  for (const auto& ring : coords) {
    if (!ring.is_array()) throw invalid_input("GeoJSON: a ring must be an array of positions");
    std::vector<Point_2> r;
    for (const auto& p : ring) r.push_back(geojson_position(p));
    rings.push_back(std::move(r));
  }
  return rings;
}

/// Collects the polygons of a geometry object (Polygon, MultiPolygon,
/// GeometryCollection); other geometry types (a Point marking a charging
/// station, a LineString) contribute nothing.
inline void collect_geojson_polygons(const nlohmann::json& g, std::vector<std::vector<std::vector<Point_2>>>& out,
                                     int depth = 0)
{
  if (g.is_null()) return;
  // Each level recurses; a hostile file could nest deep enough to overflow the stack.
  if (depth > 32) throw invalid_input("GeoJSON: GeometryCollections nested more than 32 deep");
  if (!g.is_object() || !g.contains("type") || !g["type"].is_string())
    throw invalid_input("GeoJSON: a geometry must be an object with a \"type\"");
  const std::string type = g["type"].get<std::string>();
  if (type == "Polygon") {
    if (!g.contains("coordinates")) throw invalid_input("GeoJSON: a Polygon without \"coordinates\"");
    out.push_back(geojson_polygon(g["coordinates"]));
  } else if (type == "MultiPolygon") {
    if (!g.contains("coordinates") || !g["coordinates"].is_array())
      throw invalid_input("GeoJSON: a MultiPolygon needs an array of polygons as \"coordinates\"");
    for (const auto& poly : g["coordinates"]) out.push_back(geojson_polygon(poly));
  } else if (type == "GeometryCollection") {
    if (g.contains("geometries") && g["geometries"].is_array())
      for (const auto& sub : g["geometries"]) collect_geojson_polygons(sub, out, depth + 1);
  }
}

inline Raw_polygon read_geojson_raw(const std::string& text)
{
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number beyond double (found by fuzz_geojson: "6e666")
    throw invalid_input(std::string("not valid GeoJSON (JSON syntax error): ") + e.what());
  }
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string())
    throw invalid_input("not valid GeoJSON: the top level must be an object with a \"type\" member");

  Raw_polygon out;
  if (j.contains("crs") && !j["crs"].is_null()) {
    const auto& crs = j["crs"];
    if (crs.contains("properties") && crs["properties"].contains("name") && crs["properties"]["name"].is_string())
      out.crs_name = crs["properties"]["name"].get<std::string>();
    else
      out.crs_name = crs.dump();
    out.crs = crs_name_is_geographic(out.crs_name) ? Declared_crs::geographic : Declared_crs::planar;
  }

  const std::string type = j["type"].get<std::string>();
  std::vector<std::vector<std::vector<Point_2>>> polygons;
  if (type == "FeatureCollection") {
    if (!j.contains("features") || !j["features"].is_array())
      throw invalid_input("GeoJSON: a FeatureCollection needs a \"features\" array");
    for (const auto& f : j["features"])
      if (f.is_object() && f.contains("geometry")) collect_geojson_polygons(f["geometry"], polygons);
  } else if (type == "Feature") {
    if (j.contains("geometry")) collect_geojson_polygons(j["geometry"], polygons);
  } else if (type == "Polygon" || type == "MultiPolygon" || type == "GeometryCollection") {
    collect_geojson_polygons(j, polygons);
  } else {
    throw invalid_input("GeoJSON object of type \"" + type +
                        "\" has no polygon; CGAL_QD reads a Polygon, a MultiPolygon with one "
                        "polygon, a Feature or a FeatureCollection holding exactly one polygon");
  }
  if (polygons.size() != 1)
    throw invalid_input("the GeoJSON " + type + " contains " + std::to_string(polygons.size()) +
                        " polygons; CGAL_QD plans on exactly one polygon (one connected domain)");
  out.rings = std::move(polygons[0]);
  return out;
}

// ------------------------------------------------------------------ CGAL text

/// CGAL's ASCII `Polygon_with_holes_2` format, as written by its `operator<<`:
/// the outer boundary (vertex count, then x y per vertex), the number of
/// holes, then each hole the same way. Read token by token, so line breaks do
/// not matter; a file holding only a `Polygon_2` (no hole count) is accepted
/// as a polygon without holes. Parsed by hand rather than with CGAL's
/// `operator>>`, which reports only a failed stream, not where or why.
inline Raw_polygon read_cgal_text_raw(const std::string& text)
{
  std::size_t pos = 0;
  std::size_t token_index = 0;
  auto next_token = [&](std::string& tok) {
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
    const std::size_t start = pos;
    while (pos < text.size() && !std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
    tok = text.substr(start, pos - start);
    if (!tok.empty()) ++token_index;
    return !tok.empty();
  };
  auto fail = [&](const std::string& what, const std::string& tok) {
    std::string msg = "not valid CGAL polygon-with-holes text: " + what;
    msg += tok.empty() ? " (end of file)" : " (token " + std::to_string(token_index) + ": '" + excerpt(tok, 0) + "')";
    throw invalid_input(msg);
  };
  auto read_count = [&](const std::string& what, bool optional, bool& present) -> std::size_t {
    std::string tok;
    present = next_token(tok);
    if (!present) {
      if (optional) return 0;
      fail("expected " + what, tok);
    }
    std::size_t n = 0;
    const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), n);
    if (r.ec == std::errc::result_out_of_range && r.ptr == tok.data() + tok.size())
      fail(what + " " + tok + " is absurd: the file has only " + std::to_string(text.size()) + " bytes", tok);
    if (r.ec != std::errc() || r.ptr != tok.data() + tok.size()) fail("expected " + what, tok);
    return n;
  };
  // CGAL's exact kernels (Gmpq, Lazy_exact_nt) write coordinates as "p/q".
  auto parse_coordinate = [](const std::string& tok, double& v) {
    const std::size_t slash = tok.find('/');
    if (slash == std::string::npos) return parse_double(tok.data(), tok.data() + tok.size(), v);
    double p = 0, q = 0;
    if (!parse_double(tok.data(), tok.data() + slash, p) ||
        !parse_double(tok.data() + slash + 1, tok.data() + tok.size(), q) || q == 0)
      return false;
    v = p / q;
    if (!std::isfinite(v) && std::isfinite(p) && std::isfinite(q)) return false;
    return true;
  };
  auto read_ring = [&](const std::string& name) {
    bool present = false;
    const std::size_t n = read_count("the vertex count of the " + name, false, present);
    // A count far beyond what the file can hold is garbage, not a reason to allocate
    // or loop. (Every vertex takes at least 4 bytes; a count up to the file size is
    // left to the loop, which names the vertex where a truncated file ends.)
    if (count_exceeds(n, 1, text.size() - (std::min)(pos, text.size())))
      fail("the " + name + " claims " + std::to_string(n) + " vertices, more than the " +
               std::to_string(text.size()) + " bytes of the file can hold",
           std::to_string(n));
    std::vector<Point_2> ring;
    ring.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      double c[2];
      for (double& v : c) {
        std::string tok;
        if (!next_token(tok))
          fail("the file ends after " + std::to_string(i) + " of the " + std::to_string(n) + " vertices of the " + name, tok);
        if (!parse_coordinate(tok, v))
          fail("expected a coordinate of vertex " + std::to_string(i + 1) + " of the " + name, tok);
      }
      ring.emplace_back(c[0], c[1]);
    }
    return ring;
  };

  auto read_polygon = [&](std::vector<std::vector<Point_2>>& rings, const std::string& prefix) {
    rings.push_back(read_ring(prefix + "outer ring"));
    bool present = false;
    const std::size_t holes = read_count("the number of holes", true, present);
    if (count_exceeds(holes, 1, text.size() - (std::min)(pos, text.size())))
      fail("the polygon claims " + std::to_string(holes) + " holes, more than the " + std::to_string(text.size()) +
               " bytes of the file can hold",
           std::to_string(holes));
    for (std::size_t k = 0; k < holes; ++k) rings.push_back(read_ring(prefix + "hole " + std::to_string(k + 1)));
  };

  Raw_polygon out;
  read_polygon(out.rings, "");
  std::string tok;
  const std::size_t after_first = pos, tokens_of_first = token_index;
  if (!next_token(tok)) return out;
  // More data: several polygons written one after the other (operator<< on a
  // container), or garbage. Count the polygons to say which.
  pos = after_first;
  --token_index;
  std::size_t count = 1;
  try {
    while (next_token(tok)) {
      pos -= tok.size();
      --token_index;
      std::vector<std::vector<Point_2>> more;
      read_polygon(more, "polygon " + std::to_string(count + 1) + ", ");
      ++count;
    }
  } catch (const Error&) {
    pos = after_first;
    token_index = tokens_of_first;
    next_token(tok);
    fail("unexpected data after the last hole", tok);
  }
  throw invalid_input("the CGAL polygon-with-holes text holds " + std::to_string(count) +
                      " polygons; CGAL_QD plans on exactly one polygon (one connected domain), so split the "
                      "file or plan each part separately");
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_POLYGON_FORMATS_H
