// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_REPORT_JSON_H
#define CGAL_QD_REPORT_JSON_H

/// \file report_json.h
/// JSON rendering of the coverage measures (the `evaluate --json` report), kept
/// out of coverage_measures.h so that users of the measures do not need
/// nlohmann::json.

#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/point_coverage.h>

#include <nlohmann/json.hpp>

namespace CGAL_QD {

/// The stored missed points (the first 1000) as [x, y, z] triples.
inline nlohmann::json missed_points_json(const Point_coverage& c) {
  nlohmann::json a = nlohmann::json::array();
  for (const Point_3& p : c.missed) a.push_back({p.x(), p.y(), p.z()});
  return a;
}

/// \brief The vertex and centroid check as a JSON object; `missed_points` lists
/// where the first 1000 missed points are.
inline nlohmann::json to_json(const Point_coverage& c) {
  return {{"points", c.points},
          {"covered", c.covered},
          {"unreachable", c.unreachable},
          {"missed", c.uncovered_reachable},
          {"worst_reachable_gap", c.worst_reachable_gap},
          {"missed_points", missed_points_json(c)}};
}

/// \brief The measures as a JSON object. Rates are fractions in [0, 1] (not
/// percent); lengths and areas are in the units of the domain.
inline nlohmann::json to_json(const Coverage_measures& m) {
  nlohmann::json j;
  j["method"] = m.method;
  j["radius"] = m.radius;
  j["domain_area"] = m.domain_area;
  j["coverage_rate"] = m.coverage_rate;
  j["covered_area"] = m.covered_area;
  j["uncovered_area"] = m.uncovered_area;
  j["overlap_rate"] = m.overlap_rate;
  j["overlap_area"] = m.overlap_area;
  j["length"] = m.length;
  j["length_by_tag"] = {{"lane", m.length_lane}, {"turn", m.length_turn}, {"transfer", m.length_transfer}, {"perimeter", m.length_perimeter}, {"passage", m.length_passage}};
  j["lower_bound"] = m.lower_bound;
  j["length_ratio"] = m.length_ratio;
  j["turns"] = m.turns;
  j["turn_angle_deg"] = m.turn_angle_deg;
  j["length_outside_domain"] = m.length_outside_domain;
  j["length_tool_outside"] = m.length_tool_outside;
  j["robot_count"] = m.robot_count;
  nlohmann::json robots = nlohmann::json::array();
  for (std::size_t r = 0; r < m.robot_lengths.size(); ++r)
    robots.push_back({{"length", m.robot_lengths[r]}, {"turns", r < m.robot_turns.size() ? m.robot_turns[r] : 0}});
  j["robots"] = robots;
  j["samples"] = {{"count", m.sample_count}, {"leaves", m.leaf_count}, {"spacing", m.sample_spacing},
                  {"cap_reached", m.sample_cap_reached}, {"algorithm", m.algorithm}};
  // what the coverage number is: an area estimate from stratified samples refined at
  // the edge of the swept region, with a bound on its error
  j["coverage_error"] = {{"estimate", "area samples (sub-triangles of the faces, refined where the pass count changes)"},
                         {"area_bound", m.coverage_error_bound},
                         {"rate_bound", m.domain_area > 0 ? m.coverage_error_bound / m.domain_area : 0.0}};
  j["face_count"] = m.face_count;
  j["path_points"] = m.path_points;
  return j;
}

/// \brief nlohmann's ADL hook, so that `nlohmann::json j = measures;` works.
inline void to_json(nlohmann::json& j, const Coverage_measures& m) { j = to_json(m); }

} // namespace CGAL_QD

#endif // CGAL_QD_REPORT_JSON_H
