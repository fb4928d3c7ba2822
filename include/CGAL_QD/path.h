// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_PATH_H
#define CGAL_QD_PATH_H

/// \file path.h
/// The coverage path: what every planner produces and what the measures, the
/// writers and the pictures consume. It is deliberately a plain polyline with a
/// tag per segment, so that a path made by another tool (read from CSV, GeoJSON or
/// OBJ) is the same kind of object as one made by CGAL_QD and is scored the same way.

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/exceptions.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_QD {

/// \brief What a segment of the path is for. Only used for reporting (length per
/// kind) and pictures; the measures treat every segment the same, because the tool
/// sweeps whatever the robot drives over. A `passage` is a move through a neck of the
/// domain narrower than twice the clearance (it joins parts of the free space that
/// no clearance-keeping move joins, and keeps less than the clearance there).
enum class Path_tag { lane, turn, transfer, perimeter, passage };

/// \brief The name written to files ("lane", "turn", "transfer", "perimeter", "passage").
inline const char* to_string(Path_tag t) {
  switch (t) {
    case Path_tag::lane: return "lane";
    case Path_tag::turn: return "turn";
    case Path_tag::transfer: return "transfer";
    case Path_tag::perimeter: return "perimeter";
    case Path_tag::passage: return "passage";
  }
  return "lane";
}

/// \brief Parses a tag name (case-insensitive; also 0/1/2). Returns false if the
/// text is not a tag, so that readers can report the line.
inline bool parse_path_tag(std::string s, Path_tag& out) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s.empty() || s == "lane" || s == "0") { out = Path_tag::lane; return true; }
  if (s == "turn" || s == "1") { out = Path_tag::turn; return true; }
  if (s == "transfer" || s == "2") { out = Path_tag::transfer; return true; }
  if (s == "perimeter" || s == "3") { out = Path_tag::perimeter; return true; }
  if (s == "passage" || s == "4") { out = Path_tag::passage; return true; }
  return false;
}

/// \brief One continuous path per robot, stored back to back.
///
/// Segment `i` joins `points[i]` to `points[i+1]` when both belong to the same
/// robot; `tags[i]` is the tag of that segment (the tag of the last point of a
/// robot is kept only so that the arrays have equal length). The robots' sub-paths
/// are `[robot_begin[r], robot_begin[r+1])`; an empty `robot_begin` means one robot.
/// There is no segment between two robots: they are separate vehicles.
struct Coverage_path {
  std::vector<Point_3> points;
  std::vector<Path_tag> tags;
  std::vector<std::size_t> robot_begin;

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }

  /// Number of robots (0 for an empty path).
  std::size_t robot_count() const {
    if (points.empty()) return 0;
    return robot_begin.empty() ? 1 : robot_begin.size();
  }

  /// Point index range `[first, second)` of robot `r`.
  std::pair<std::size_t, std::size_t> robot_range(std::size_t r) const {
    if (robot_begin.empty()) return {0, points.size()};
    const std::size_t e = (r + 1 < robot_begin.size()) ? robot_begin[r + 1] : points.size();
    return {robot_begin[r], e};
  }

  /// True if a segment starts at point `i` (i.e. `i+1` is a point of the same robot).
  bool has_segment(std::size_t i) const {
    if (i + 1 >= points.size()) return false;
    if (robot_begin.empty()) return true;
    // a new robot starting at i+1 means i is the last point of its robot
    auto it = std::lower_bound(robot_begin.begin(), robot_begin.end(), i + 1);
    return it == robot_begin.end() || *it != i + 1;
  }

  /// Appends a point; `tag` is the tag of the segment that will start at it.
  void push_back(const Point_3& p, Path_tag tag = Path_tag::lane) {
    points.push_back(p);
    tags.push_back(tag);
  }

  /// Starts a new robot: the next point pushed is its first point. Calling it on an
  /// empty path, or twice in a row, does not create empty robots.
  void start_robot() {
    if (points.empty()) return;
    if (robot_begin.empty()) robot_begin.push_back(0);
    if (robot_begin.back() != points.size()) robot_begin.push_back(points.size());
  }

  /// Length of robot `r`'s sub-path (3D Euclidean).
  double robot_length(std::size_t r) const {
    const auto [b, e] = robot_range(r);
    double L = 0;
    for (std::size_t i = b; i + 1 < e; ++i) L += std::sqrt(CGAL::squared_distance(points[i], points[i + 1]));
    return L;
  }

  /// Total length of all robots' sub-paths (3D Euclidean; nothing between robots).
  double length() const {
    double L = 0;
    for (std::size_t r = 0; r < robot_count(); ++r) L += robot_length(r);
    return L;
  }

  /// Total length of the segments carrying tag `t`.
  double length(Path_tag t) const {
    double L = 0;
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
      if (tags[i] == t && has_segment(i)) L += std::sqrt(CGAL::squared_distance(points[i], points[i + 1]));
    return L;
  }

  /// Robot `r`'s sub-path as a one-robot path.
  Coverage_path robot(std::size_t r) const {
    const auto [b, e] = robot_range(r);
    Coverage_path p;
    p.points.assign(points.begin() + b, points.begin() + e);
    p.tags.assign(tags.begin() + b, tags.begin() + e);
    return p;
  }

  /// Appends `other` as further robot(s).
  void append_robots(const Coverage_path& other) {
    for (std::size_t r = 0; r < other.robot_count(); ++r) {
      start_robot();
      const auto [b, e] = other.robot_range(r);
      for (std::size_t i = b; i < e; ++i) push_back(other.points[i], other.tags[i]);
    }
  }
};

/// \brief Splits a one-robot path into `robots` contiguous parts of nearly equal
/// length; robot r starts where robot r - 1 ends (the shared point is repeated).
/// `per_point`, if given, is a per-point attribute kept in step with the points.
inline void split_among_robots(Coverage_path& path, std::size_t robots, std::vector<int>* per_point = nullptr) {
  if (robots < 1) throw invalid_argument("the number of robots must be at least 1");
  if (robots == 1 || path.points.size() < 2) return;
  std::vector<double> cum(path.points.size(), 0.0);
  for (std::size_t i = 1; i < cum.size(); ++i)
    cum[i] = cum[i - 1] + std::sqrt(CGAL::to_double(CGAL::squared_distance(path.points[i - 1], path.points[i])));
  Coverage_path split;
  std::vector<int> split_attribute;
  auto take = [&](std::size_t i) {
    split.push_back(path.points[i], path.tags[i]);
    if (per_point) split_attribute.push_back((*per_point)[i]);
  };
  std::size_t i = 0;
  for (std::size_t r = 0; r < robots; ++r) {
    const double end = cum.back() * double(r + 1) / double(robots);
    split.start_robot();
    take(i);
    while (i + 1 < cum.size() && (cum[i + 1] <= end || r + 1 == robots)) take(++i);
  }
  path = std::move(split);
  if (per_point) *per_point = std::move(split_attribute);
}

/// \brief Throws `invalid_input` unless `path` is well formed: one tag per point,
/// `robot_begin` starting at 0 and strictly increasing, every robot with at least
/// two points, every coordinate finite. Readers and measures call it so that a bad
/// path is reported once, with the reason, instead of producing odd numbers.
inline void check_path(const Coverage_path& path) {
  if (path.points.size() < 2)
    throw invalid_input("the path has " + std::to_string(path.points.size()) +
                        " point(s); a coverage path needs at least 2");
  if (path.tags.size() != path.points.size())
    throw invalid_input("the path has " + std::to_string(path.points.size()) + " points but " +
                        std::to_string(path.tags.size()) + " tags (one tag per point is required)");
  if (!path.robot_begin.empty()) {
    if (path.robot_begin.front() != 0) throw invalid_input("path.robot_begin must start with 0");
    for (std::size_t r = 1; r < path.robot_begin.size(); ++r)
      if (path.robot_begin[r] <= path.robot_begin[r - 1])
        throw invalid_input("path.robot_begin must be strictly increasing");
    if (path.robot_begin.back() >= path.points.size())
      throw invalid_input("path.robot_begin has an entry past the last point");
  }
  for (std::size_t r = 0; r < path.robot_count(); ++r) {
    const auto [b, e] = path.robot_range(r);
    if (e - b < 2)
      throw invalid_input("robot " + std::to_string(r) + " of the path has only " + std::to_string(e - b) +
                          " point; each robot needs at least 2");
  }
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    const Point_3& p = path.points[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw invalid_input("path point " + std::to_string(i) + " has a non-finite coordinate");
  }
}

} // namespace CGAL_QD

#endif // CGAL_QD_PATH_H
