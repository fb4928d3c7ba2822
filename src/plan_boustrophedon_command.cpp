// cgal_qd plan --method boustrophedon: the baseline planner (boustrophedon
// cellular decomposition), its path, picture and report with the same measures as
// the QD planner.
#include "commands.h"

#include <CGAL_QD/boustrophedon.h>
#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/mesh_io.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/path_io.h>
#include <CGAL_QD/plan_svg.h>
#include <CGAL_QD/polygon_domain.h>
#include <CGAL_QD/report_json.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <optional>
#include <iostream>

namespace cgal_qd_cli {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

} // namespace

int run_plan_boustrophedon(const std::string& domain_path, const Input_options& in_opt, double radius,
                           double clearance, const Boustrophedon_cli_options& bcd, const std::string& out_path,
                           const std::string& svg, const std::string& report_file, bool check) {
  check_radius(radius);
  if (!std::isfinite(clearance))
    throw CGAL_QD::invalid_argument("--clearance must be a finite number (negative: the tool radius)");
  if (CGAL_QD::is_mesh_file(domain_path))
    throw CGAL_QD::invalid_argument("--method boustrophedon plans on planar polygon domains only (WKT, GeoJSON, "
                                    "CGAL polygon-with-holes text); '" + domain_path +
                                    "' is a mesh: use the default method (qd) for meshes and surfaces");
  // fail before the work: unknown path format, unwritable output files, a tool that does not fit
  Output_files outputs;
  const Plan_outputs tmp = reserve_plan_outputs(outputs, domain_path, out_path, svg, report_file);
  nlohmann::json timings;
  auto t = Clock::now();
  CGAL_QD::Polygon_domain poly = CGAL_QD::read_polygon_domain(domain_path, polygon_read_options(in_opt));
  timings["read"] = seconds_since(t);

  t = Clock::now();  // the mesh of the measures also tells whether the tool fits
  CGAL_QD::Polygon_meshing_options mo;
  mo.max_edge = in_opt.max_edge;
  mo.target_faces = in_opt.target_faces;
  CGAL_QD::Surface_mesh mesh;
  CGAL_QD::mesh_polygon_domain(poly, mesh, mo);
  timings["mesh_for_measures"] = seconds_since(t);
  check_tool_fits(mesh, radius, clearance);
  // computed at unit scale (see Normalization), reported in input units
  const Normalization n = normalization_for(mesh, domain_path);
  apply_normalization(n, mesh);
  apply_normalization(n, poly);
  const double iradius = n.to_internal(radius);

  t = Clock::now();
  CGAL_QD::Boustrophedon_options bo;
  bo.clearance = clearance < 0 ? clearance : n.to_internal(clearance);
  bo.sweep_angle_deg = bcd.sweep_angle_deg;
  bo.objective = bcd.fewest_turns ? CGAL_QD::Boustrophedon_objective::turns : CGAL_QD::Boustrophedon_objective::length;
  CGAL_QD::Boustrophedon_result R = CGAL_QD::boustrophedon_coverage(poly.outer, poly.holes, iradius, bo);
  timings["plan"] = seconds_since(t);
  t = Clock::now();
  CGAL_QD::Coverage_measures m =
      CGAL_QD::measure_coverage(mesh, R.path, iradius, CGAL_QD::report_measure_options(iradius));
  timings["measure"] = seconds_since(t);
  std::optional<CGAL_QD::Point_coverage> point_check;
  if (check) {
    t = Clock::now();
    point_check = CGAL_QD::check_point_coverage(mesh, R.path, iradius);
    timings["point_check"] = seconds_since(t);
  }
  if (!svg.empty()) {
    t = Clock::now();
    CGAL_QD::Plan_svg_options so;
    if (point_check) so.missed_points = point_check->missed;
    CGAL_QD::write_path_svg(tmp.svg, mesh, R.path, iradius, so);
    timings["svg"] = seconds_since(t);
  }
  denormalize_measures(m, n);
  if (point_check) denormalize_point_coverage(*point_check, n, poly.projection ? &*poly.projection : nullptr);
  denormalize_path(R.path, n);
  R.clearance = n.to_input(R.clearance);
  for (auto& c : R.components) {
    c.area *= n.unit * n.unit;
    c.path_length = n.to_input(c.path_length);
    c.passage_length = n.to_input(c.passage_length);
  }
  for (auto& c : R.sweep_candidates) {
    c.length = n.to_input(c.length);
    c.estimated_length = n.to_input(c.estimated_length);
  }

  if (!out_path.empty()) {
    CGAL_QD::Path_write_options wo;
    if (poly.projection) {
      const CGAL_QD::Geographic_projection proj = *poly.projection;
      wo.to_file = [proj](const CGAL_QD::Point_2& p) { return proj.inverse(p); };
    }
    CGAL_QD::write_path(tmp.path, R.path, wo);
  }


  nlohmann::json j;
  j["method"] = "boustrophedon";
  j["input"] = domain_path;
  if (poly.projection) {
    j["projection"] = poly.projection->description();
    j["units"] = "metres";
  }
  j["radius"] = radius;
  j["clearance"] = R.clearance;
  j["cells"] = R.bcd_cell_count;
  j["trapezoids"] = R.trapezoid_count;
  j["lanes"] = R.lane_count;
  j["unreachable_lanes"] = R.unreachable_lanes;
  j["pockets"] = R.pocket_count;
  j["visit_order"] = R.visit_order;
  // the moves into the cells: routed, as straight lines, and a bound no order beats
  j["cell_order"] = {{"method", "tour"},
                     {"transfer_length", n.to_input(R.cell_transfer_length)},
                     {"straight_length", n.to_input(R.cell_tour_length)},
                     {"lower_bound", n.to_input(R.cell_tour_lower_bound)}};
  j["sweep_angle_deg"] = R.sweep_angle_deg;
  j["sweep_objective"] = bcd.fewest_turns ? "turns" : "length";
  j["sweep_angle_chosen"] = !bcd.sweep_angle_deg.has_value();
  nlohmann::json cand = nlohmann::json::array();
  for (const auto& c : R.sweep_candidates)
  {
    nlohmann::json e = {{"angle_deg", c.angle_deg}, {"estimated_length", c.estimated_length},
                        {"estimated_turns", c.estimated_turns}, {"planned", c.planned}};
    if (c.planned) {
      e["length"] = c.length;
      e["turns"] = c.turns;
      e["unreachable"] = c.unreachable;
    }
    cand.push_back(e);
  }
  j["sweep_candidates"] = cand;
  nlohmann::json comps = nlohmann::json::array();
  for (const auto& c : R.components)
    comps.push_back({{"area", c.area}, {"order", c.order}, {"cells", c.cells}, {"lane_pieces", c.lane_pieces},
                     {"perimeter_loops", c.perimeter_loops}, {"path_length", c.path_length},
                     {"passage_length", c.passage_length}});
  j["components"] = comps;
  j["component_order"] = R.component_order;
  nlohmann::json passages = nlohmann::json::array();
  double passage_length = 0, below = 0;
  for (const auto& p : R.passages) {
    passages.push_back({{"component", p.component}, {"length", n.to_input(p.length)},
                        {"length_below_clearance", n.to_input(p.length_below_clearance)},
                        {"clearance_kept", n.to_input(p.clearance_kept)}});
    passage_length += n.to_input(p.length);
    below += n.to_input(p.length_below_clearance);
  }
  j["passages"] = {{"count", R.passages.size()}, {"length", passage_length}, {"length_below_clearance", below},
                   {"moves", passages}};
  j["warnings"] = R.warnings;  // always present (an empty array when all is well)
  j["path"] = {{"length", m.length}, {"points", R.path.size()}, {"turns", m.turns}, {"robots", R.path.robot_count()}};
  if (!out_path.empty()) j["path"]["file"] = out_path;
  j["measures"] = CGAL_QD::to_json(m);
  if (point_check) j["point_check"] = CGAL_QD::to_json(*point_check);
  if (n.active()) j["normalization"] = {{"unit", n.unit}};
  j["timings"] = timings;
  if (!report_file.empty()) write_json_report(tmp.report, report_file, j);

  std::cout << "boustrophedon: sweep angle " << R.sweep_angle_deg << " deg"
            << (bcd.sweep_angle_deg ? "" : " (best of " + std::to_string(R.sweep_candidates.size()) + ")") << ", "
            << R.bcd_cell_count << " cells (" << R.trapezoid_count << " trapezoids), " << R.lane_count << " lanes"
            << (R.pocket_count ? " (" + std::to_string(R.pocket_count) + " missed pockets)" : std::string()) << ", "
            << R.components.size() << " parts of the free space, " << R.passages.size() << " narrow passages, "
            << R.path.size() << " path points\n";
  // as the QD command: the first three on stderr, all of them in the report
  for (std::size_t i = 0; i < R.warnings.size() && i < 3; ++i) std::cerr << "cgal_qd: warning: " << R.warnings[i] << "\n";
  if (R.warnings.size() > 3) std::cerr << "cgal_qd: " << R.warnings.size() - 3 << " more warnings in the report\n";
  CGAL_QD::write_measures_text(std::cout, m);
  outputs.commit(&std::cerr);
  return 0;
}

} // namespace cgal_qd_cli
