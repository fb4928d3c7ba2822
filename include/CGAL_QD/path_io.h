// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_PATH_IO_H
#define CGAL_QD_PATH_IO_H

/// \file path_io.h
/// Writing and reading coverage paths as CSV waypoints, GeoJSON and OBJ polylines.
///
/// The readers are meant for paths made by other tools too (the `evaluate` command
/// scores any path), so they are lenient about layout (CSV with only `x,y`, any
/// delimiter among `,;\t` or blanks, GeoJSON LineString / MultiLineString / Feature /
/// FeatureCollection, OBJ `l` elements split edge by edge) and strict about content:
/// an empty file, a malformed or non-finite number, or a robot with fewer than two
/// points is an `invalid_input` error naming the line or the feature.
///
/// GeoJSON needs nlohmann::json (header-only).

#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/path.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL_QD {

/// \brief A map of planar coordinates, e.g. metres → longitude/latitude for writing
/// and its inverse for reading. An empty function is the identity.
using Coordinate_map = std::function<Point_2(const Point_2&)>;

/// \brief Options of the path writers.
struct Path_write_options {
  /// Applied to (x, y) before writing GeoJSON and CSV (z is written unchanged). Use it
  /// to write the path back in the coordinates of the input domain.
  Coordinate_map to_file;
  /// Write the `z` coordinate in GeoJSON even when the path is planar (all z = 0).
  bool geojson_always_z = false;
};

/// \brief Options of the path readers.
struct Path_read_options {
  /// Applied to (x, y) after reading GeoJSON and CSV, e.g. longitude/latitude →
  /// metres, so that the path lives in the coordinates of the domain mesh.
  Coordinate_map from_file;
};

namespace internal {

inline std::string path_io_lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

inline std::string path_io_trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  std::string t = s.substr(b, e - b);
  if (t.size() >= 2 && ((t.front() == '"' && t.back() == '"') || (t.front() == '\'' && t.back() == '\'')))
    t = t.substr(1, t.size() - 2);
  return t;
}

/// Parses the whole of `s` as a double; false if it is not a number.
inline bool path_io_parse_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* b = s.c_str();
  char* e = nullptr;
  errno = 0;
  v = std::strtod(b, &e);
  if (e == b) return false;
  while (*e && std::isspace(static_cast<unsigned char>(*e))) ++e;
  return *e == '\0';
}

/// Parses a coordinate and reports malformed / non-finite values with `where`.
inline double path_io_coordinate(const std::string& s, const std::string& where) {
  double v;
  if (!path_io_parse_double(s, v)) throw invalid_input(where + ": '" + s + "' is not a number");
  if (!std::isfinite(v)) throw invalid_input(where + ": '" + s + "' is not a finite number");
  return v;
}

inline Point_3 path_io_map(const Point_3& p, const Coordinate_map& f) {
  if (!f) return p;
  const Point_2 q = f(Point_2(p.x(), p.y()));
  if (!std::isfinite(q.x()) || !std::isfinite(q.y()))
    throw invalid_input("the coordinate map gave a non-finite point for (" + std::to_string(p.x()) + ", " +
                        std::to_string(p.y()) + ")");
  return Point_3(q.x(), q.y(), p.z());
}

inline std::vector<std::string> path_io_split(const std::string& line, char delim) {
  std::vector<std::string> out;
  if (delim == ' ') {
    std::istringstream ss(line);
    std::string f;
    while (ss >> f) out.push_back(f);
    return out;
  }
  std::string cur;
  for (char c : line) {
    if (c == delim) { out.push_back(path_io_trim(cur)); cur.clear(); }
    else cur.push_back(c);
  }
  out.push_back(path_io_trim(cur));
  return out;
}

/// Finalizes a path assembled by a reader: a single robot gets an empty
/// `robot_begin`, and the path is checked.
inline Coverage_path path_io_finish(Coverage_path p, const std::string& what) {
  if (p.points.empty()) throw invalid_input(what + " contains no path points");
  if (p.robot_begin.size() == 1) p.robot_begin.clear();
  try {
    check_path(p);
  } catch (const Error& e) {
    throw invalid_input(what + ": " + e.what());
  }
  return p;
}

inline bool path_is_planar(const Coverage_path& p) {
  return std::all_of(p.points.begin(), p.points.end(), [](const Point_3& q) { return q.z() == 0; });
}

} // namespace internal

// ------------------------------------------------------------------------- CSV

/// \brief Writes `x,y,z,tag` with a header line, one point per line, and a `robot`
/// column when there are several robots. Doubles are written with enough digits to
/// read back the same value.
inline void write_csv(std::ostream& os, const Coverage_path& path, const Path_write_options& opt = {}) {
  const bool multi = path.robot_count() > 1;
  os << "x,y,z,tag" << (multi ? ",robot" : "") << "\n";
  os << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (std::size_t r = 0; r < path.robot_count(); ++r) {
    const auto [b, e] = path.robot_range(r);
    for (std::size_t i = b; i < e; ++i) {
      const Point_3 p = internal::path_io_map(path.points[i], opt.to_file);
      os << p.x() << ',' << p.y() << ',' << p.z() << ',' << to_string(path.tags[i]);
      if (multi) os << ',' << r;
      os << '\n';
    }
  }
}

/// \brief Reads CSV waypoints. A header line is recognized when one of its fields is
/// not a number; its columns may be named `x`/`lon`/`longitude`/`easting`,
/// `y`/`lat`/`latitude`/`northing`, `z`/`alt`/`altitude`/`elevation`/`height`,
/// `tag`/`type`, `robot`/`robot_id`/`vehicle` (case-insensitive, any order, extra
/// columns ignored). Without a header the columns are x, y and optionally z. A
/// change of the robot value starts a new robot. Lines that are empty or start
/// with `#` are skipped.
inline Coverage_path read_csv(std::istream& is, const Path_read_options& opt = {},
                              const std::string& name = "CSV path") {
  std::string line;
  std::size_t lineno = 0;
  char delim = 0;
  int cx = 0, cy = 1, cz = -1, ctag = -1, crobot = -1;
  bool first = true;
  std::string last_robot;
  Coverage_path path;
  while (std::getline(is, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (lineno == 1 && line.size() >= 3 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
    const std::string t = internal::path_io_trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (!delim) {
      delim = t.find(',') != std::string::npos ? ','
            : t.find(';') != std::string::npos ? ';'
            : t.find('\t') != std::string::npos ? '\t' : ' ';
    }
    std::vector<std::string> f = internal::path_io_split(t, delim);
    if (first) {
      first = false;
      bool header = false;
      double dummy;
      for (const auto& s : f)
        if (!internal::path_io_parse_double(s, dummy)) header = true;
      if (header) {
        cx = cy = -1;
        for (int i = 0; i < static_cast<int>(f.size()); ++i) {
          const std::string h = internal::path_io_lower(f[i]);
          if (h == "x" || h == "lon" || h == "lng" || h == "long" || h == "longitude" || h == "easting") cx = i;
          else if (h == "y" || h == "lat" || h == "latitude" || h == "northing") cy = i;
          else if (h == "z" || h == "alt" || h == "altitude" || h == "elevation" || h == "height") cz = i;
          else if (h == "tag" || h == "type" || h == "kind") ctag = i;
          else if (h == "robot" || h == "robot_id" || h == "vehicle") crobot = i;
        }
        if (cx < 0 || cy < 0)
          throw invalid_input(name + ", line " + std::to_string(lineno) +
                              ": the header has no x/y (or lon/lat) columns: '" + t + "'");
        continue;
      }
      if (f.size() >= 3) cz = 2;
    }
    const std::string where = name + ", line " + std::to_string(lineno);
    if (static_cast<int>(f.size()) <= std::max(cx, cy))
      throw invalid_input(where + ": expected at least " + std::to_string(std::max(cx, cy) + 1) +
                          " fields, found " + std::to_string(f.size()));
    const double x = internal::path_io_coordinate(f[cx], where + ", x");
    const double y = internal::path_io_coordinate(f[cy], where + ", y");
    double z = 0;
    if (cz >= 0 && cz < static_cast<int>(f.size()) && !f[cz].empty())
      z = internal::path_io_coordinate(f[cz], where + ", z");
    Path_tag tag = Path_tag::lane;
    if (ctag >= 0 && ctag < static_cast<int>(f.size()) && !parse_path_tag(f[ctag], tag))
      throw invalid_input(where + ": unknown tag '" + f[ctag] + "' (expected lane, turn or transfer)");
    if (crobot >= 0 && crobot < static_cast<int>(f.size())) {
      if (!path.points.empty() && f[crobot] != last_robot) path.start_robot();
      last_robot = f[crobot];
    }
    path.push_back(internal::path_io_map(Point_3(x, y, z), opt.from_file), tag);
  }
  if (lineno == 0) throw invalid_input(name + " is empty");
  return internal::path_io_finish(std::move(path), name);
}

// --------------------------------------------------------------------- GeoJSON

/// \brief Writes a FeatureCollection with one LineString Feature per robot; the
/// properties hold the robot index and the per-point tags, so that the file reads
/// back to the same path. Positions are `[x, y]`, or `[x, y, z]` if the path is not
/// planar (or `geojson_always_z`).
inline void write_geojson(std::ostream& os, const Coverage_path& path, const Path_write_options& opt = {}) {
  const bool with_z = opt.geojson_always_z || !internal::path_is_planar(path);
  nlohmann::json fc = {{"type", "FeatureCollection"}, {"features", nlohmann::json::array()}};
  for (std::size_t r = 0; r < path.robot_count(); ++r) {
    const auto [b, e] = path.robot_range(r);
    nlohmann::json coords = nlohmann::json::array();
    nlohmann::json tags = nlohmann::json::array();
    for (std::size_t i = b; i < e; ++i) {
      const Point_3 p = internal::path_io_map(path.points[i], opt.to_file);
      if (with_z) coords.push_back({p.x(), p.y(), p.z()});
      else coords.push_back({p.x(), p.y()});
      tags.push_back(to_string(path.tags[i]));
    }
    fc["features"].push_back({{"type", "Feature"},
                              {"properties", {{"robot", r}, {"tags", tags}}},
                              {"geometry", {{"type", "LineString"}, {"coordinates", coords}}}});
  }
  os << fc.dump() << "\n";
}

namespace internal {

inline void geojson_line(const nlohmann::json& coords, const nlohmann::json* tags, Coverage_path& path,
                         const Path_read_options& opt, const std::string& where) {
  if (!coords.is_array()) throw invalid_input(where + ": 'coordinates' is not an array");
  const bool use_tags = tags && tags->is_array() && tags->size() == coords.size();
  path.start_robot();
  for (std::size_t i = 0; i < coords.size(); ++i) {
    const auto& c = coords[i];
    const std::string w = where + ", position " + std::to_string(i);
    if (!c.is_array() || c.size() < 2) throw invalid_input(w + ": a position must be an array of 2 or 3 numbers");
    double v[3] = {0, 0, 0};
    for (std::size_t k = 0; k < std::min<std::size_t>(3, c.size()); ++k) {
      if (!c[k].is_number()) throw invalid_input(w + ": '" + c[k].dump() + "' is not a number");
      v[k] = c[k].get<double>();
      if (!std::isfinite(v[k])) throw invalid_input(w + ": a coordinate is not finite");
    }
    Path_tag tag = Path_tag::lane;
    if (use_tags && (*tags)[i].is_string() && !parse_path_tag((*tags)[i].get<std::string>(), tag))
      throw invalid_input(w + ": unknown tag '" + (*tags)[i].get<std::string>() + "'");
    path.push_back(path_io_map(Point_3(v[0], v[1], v[2]), opt.from_file), tag);
  }
}

inline void geojson_geometry(const nlohmann::json& g, const nlohmann::json* tags, Coverage_path& path,
                             const Path_read_options& opt, const std::string& where) {
  if (g.is_null()) return;
  if (!g.is_object() || !g.contains("type") || !g["type"].is_string())
    throw invalid_input(where + ": a geometry without a 'type'");
  const std::string type = g["type"].get<std::string>();
  if (type == "LineString") {
    if (!g.contains("coordinates")) throw invalid_input(where + ": LineString without 'coordinates'");
    geojson_line(g["coordinates"], tags, path, opt, where);
  } else if (type == "MultiLineString") {
    if (!g.contains("coordinates") || !g["coordinates"].is_array())
      throw invalid_input(where + ": MultiLineString without a 'coordinates' array");
    for (std::size_t i = 0; i < g["coordinates"].size(); ++i)
      geojson_line(g["coordinates"][i], nullptr, path, opt, where + ", line " + std::to_string(i));
  } else if (type == "GeometryCollection") {
    if (!g.contains("geometries") || !g["geometries"].is_array())
      throw invalid_input(where + ": GeometryCollection without a 'geometries' array");
    for (std::size_t i = 0; i < g["geometries"].size(); ++i)
      geojson_geometry(g["geometries"][i], nullptr, path, opt, where + ", geometry " + std::to_string(i));
  }
  // Points and polygons (e.g. a base station or the field outline stored alongside
  // the path) are not part of the path and are skipped.
}

inline void geojson_object(const nlohmann::json& j, Coverage_path& path, const Path_read_options& opt,
                           const std::string& where) {
  if (!j.is_object() || !j.contains("type") || !j["type"].is_string())
    throw invalid_input(where + ": not a GeoJSON object (no 'type')");
  const std::string type = j["type"].get<std::string>();
  if (type == "FeatureCollection") {
    if (!j.contains("features") || !j["features"].is_array())
      throw invalid_input(where + ": FeatureCollection without a 'features' array");
    for (std::size_t i = 0; i < j["features"].size(); ++i)
      geojson_object(j["features"][i], path, opt, where + ", feature " + std::to_string(i));
  } else if (type == "Feature") {
    const nlohmann::json* tags = nullptr;
    if (j.contains("properties") && j["properties"].is_object() && j["properties"].contains("tags"))
      tags = &j["properties"]["tags"];
    if (j.contains("geometry")) geojson_geometry(j["geometry"], tags, path, opt, where);
  } else {
    geojson_geometry(j, nullptr, path, opt, where);
  }
}

} // namespace internal

/// \brief Reads a GeoJSON LineString, MultiLineString (one robot per line),
/// GeometryCollection, Feature or FeatureCollection (one robot per line feature).
/// Non-line geometries are skipped; a file without any line is an error.
inline Coverage_path read_geojson(std::istream& is, const Path_read_options& opt = {},
                                  const std::string& name = "GeoJSON path") {
  std::stringstream ss;
  ss << is.rdbuf();
  const std::string text = ss.str();
  if (std::all_of(text.begin(), text.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }))
    throw invalid_input(name + " is empty");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) { // parse_error, or out_of_range for a number beyond double
    throw invalid_input(name + " is not valid JSON: " + e.what());
  }
  Coverage_path path;
  internal::geojson_object(j, path, opt, name);
  if (path.points.empty()) throw invalid_input(name + " contains no LineString or MultiLineString");
  return internal::path_io_finish(std::move(path), name);
}

// ------------------------------------------------------------------------- OBJ

/// \brief Writes `v x y z` lines and one `l` element per robot. A comment line
/// `# cgal_qd-tags ...` before each `l` keeps the tags (other tools ignore it).
inline void write_obj(std::ostream& os, const Coverage_path& path) {
  os << "# coverage path written by CGAL_QD: " << path.robot_count() << " robot(s)\n";
  os << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (const Point_3& p : path.points) os << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (std::size_t r = 0; r < path.robot_count(); ++r) {
    const auto [b, e] = path.robot_range(r);
    os << "# cgal_qd-tags";
    for (std::size_t i = b; i < e; ++i) os << ' ' << to_string(path.tags[i]);
    os << "\nl";
    for (std::size_t i = b; i < e; ++i) os << ' ' << (i + 1);
    os << '\n';
  }
}

/// \brief Reads the `l` (polyline) elements of an OBJ file; faces and other
/// elements are ignored. Consecutive `l` elements that continue each other (the
/// first index of one is the last of the previous, as written by tools that store
/// every edge separately) are joined into one polyline; each polyline is a robot.
inline Coverage_path read_obj(std::istream& is, const std::string& name = "OBJ path") {
  std::vector<Point_3> verts;
  std::vector<std::vector<long>> lines;
  std::vector<std::vector<Path_tag>> line_tags;
  std::vector<Path_tag> pending_tags;
  bool have_pending = false;
  std::string line;
  std::size_t lineno = 0;
  bool any = false;
  while (std::getline(is, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (lineno == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3); // UTF-8 byte order mark
    std::istringstream ss(line);
    std::string kw;
    if (!(ss >> kw)) continue;
    any = true;
    const std::string where = name + ", line " + std::to_string(lineno);
    if (kw == "#") {
      std::string what;
      if (ss >> what && what == "cgal_qd-tags") {
        pending_tags.clear();
        std::string t;
        Path_tag tag;
        have_pending = true;
        while (ss >> t) {
          if (!parse_path_tag(t, tag)) { have_pending = false; break; }
          pending_tags.push_back(tag);
        }
      }
    } else if (kw == "v") {
      std::string f[3];
      if (!(ss >> f[0] >> f[1] >> f[2])) throw invalid_input(where + ": a vertex needs 3 coordinates");
      verts.emplace_back(internal::path_io_coordinate(f[0], where + ", x"),
                         internal::path_io_coordinate(f[1], where + ", y"),
                         internal::path_io_coordinate(f[2], where + ", z"));
    } else if (kw == "l") {
      std::vector<long> idx;
      std::string f;
      while (ss >> f) {
        const std::string s = f.substr(0, f.find('/'));
        char* e = nullptr;
        errno = 0;
        const long k = std::strtol(s.c_str(), &e, 10);
        if (s.empty() || *e != '\0' || errno != 0 || k == 0)
          throw invalid_input(where + ": '" + f + "' is not a vertex index");
        const long n = static_cast<long>(verts.size());
        const long i0 = k > 0 ? k - 1 : n + k;  // negative = relative to the last vertex
        if (i0 < 0 || i0 >= n)
          throw invalid_input(where + ": vertex index " + f + " is out of range (" + std::to_string(n) +
                              " vertices so far)");
        idx.push_back(i0);
      }
      if (idx.size() < 2) throw invalid_input(where + ": an 'l' element needs at least 2 vertex indices");
      std::vector<Path_tag> tags(idx.size(), Path_tag::lane);
      if (have_pending && pending_tags.size() == idx.size()) tags = pending_tags;
      have_pending = false;
      if (!lines.empty() && lines.back().back() == idx.front()) {
        lines.back().insert(lines.back().end(), idx.begin() + 1, idx.end());
        line_tags.back().back() = tags.front();
        line_tags.back().insert(line_tags.back().end(), tags.begin() + 1, tags.end());
      } else {
        lines.push_back(std::move(idx));
        line_tags.push_back(std::move(tags));
      }
    }
  }
  if (!any) throw invalid_input(name + " is empty");
  if (lines.empty())
    throw invalid_input(name + " has no 'l' (polyline) elements; a path in OBJ is a set of 'l' lines");
  Coverage_path path;
  for (std::size_t r = 0; r < lines.size(); ++r) {
    path.start_robot();
    for (std::size_t i = 0; i < lines[r].size(); ++i) path.push_back(verts[lines[r][i]], line_tags[r][i]);
  }
  return internal::path_io_finish(std::move(path), name);
}

// ------------------------------------------------------------ by file extension

/// \brief Path file formats.
enum class Path_format { csv, geojson, obj };

/// \brief The format of `filename` from its extension (`.csv`/`.txt`, `.geojson`/
/// `.json`, `.obj`); throws `invalid_input` for anything else.
inline Path_format path_format_from_filename(const std::string& filename) {
  const auto dot = filename.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : internal::path_io_lower(filename.substr(dot + 1));
  if (ext == "csv" || ext == "txt" || ext == "xyz") return Path_format::csv;
  if (ext == "geojson" || ext == "json") return Path_format::geojson;
  if (ext == "obj") return Path_format::obj;
  throw invalid_input("cannot tell the path format of '" + filename +
                      "' (expected .csv, .geojson, .json or .obj)");
}

/// \brief Reads a path, the format chosen by the file extension.
inline Coverage_path read_path(const std::string& filename, const Path_read_options& opt = {}) {
  const Path_format fmt = path_format_from_filename(filename);
  std::ifstream in(filename, std::ios::binary);
  if (!in) throw invalid_input("cannot open path file '" + filename + "'");
  switch (fmt) {
    case Path_format::csv: return read_csv(in, opt, filename);
    case Path_format::geojson: return read_geojson(in, opt, filename);
    case Path_format::obj: return read_obj(in, filename);
  }
  throw invalid_input("unknown path format");
}

/// \brief Writes a path, the format chosen by the file extension.
inline void write_path(const std::string& filename, const Coverage_path& path, const Path_write_options& opt = {}) {
  const Path_format fmt = path_format_from_filename(filename);
  std::ofstream out(filename, std::ios::binary);
  if (!out) throw invalid_input("cannot write path file '" + filename + "'");
  switch (fmt) {
    case Path_format::csv: write_csv(out, path, opt); break;
    case Path_format::geojson: write_geojson(out, path, opt); break;
    case Path_format::obj: write_obj(out, path); break;
  }
  if (!out) throw invalid_input("error while writing path file '" + filename + "'");
}

} // namespace CGAL_QD

#endif // CGAL_QD_PATH_IO_H
