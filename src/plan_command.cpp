// `cgal_qd plan` with the quadratic-differential method: decomposition, lanes, tour,
// one continuous path; writes the path, a picture and a JSON report.
#include "analysis_report.h"
#include "commands.h"
#include "progress_line.h"

#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/coverage_path.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/islands.h>
#include <CGAL_QD/internal/parallel_for.h>
#include <CGAL_QD/path_io.h>
#include <CGAL_QD/plan_svg.h>
#include <CGAL_QD/remesh_for_tool.h>
#include <CGAL_QD/report_json.h>

#include <chrono>
#include <optional>
#include <cmath>
#include <iostream>

namespace cgal_qd_cli {

Plan_outputs reserve_plan_outputs(Output_files& outputs, const std::string& input, const std::string& out_path,
                                  const std::string& svg, const std::string& report_file) {
  check_path_output_format(out_path, "-o");
  outputs.add_input(input);
  Plan_outputs tmp;
  tmp.path = outputs.add(out_path, "-o");
  tmp.svg = outputs.add(svg, "--svg");
  tmp.report = outputs.add(report_file, "--report");
  return tmp;
}

int run_plan_qd(const std::string& input, const Input_options& in_opt, const CGAL_QD::Coverage_options& opt,
                const std::string& out_path, const std::string& svg, const std::string& report_file, bool check,
                bool quiet) {
  // everything that can be checked before the (possibly long) computation
  check_radius(opt.radius);
  if (!std::isfinite(opt.clearance))
    throw CGAL_QD::invalid_argument("--clearance must be a finite number (negative: the tool radius)");
  if (!std::isfinite(opt.step) || opt.step < 0)
    throw CGAL_QD::invalid_argument("--step must be a positive finite number (0: guaranteed-coverage spacing)");
  Output_files outputs;
  const Plan_outputs tmp = reserve_plan_outputs(outputs, input, out_path, svg, report_file);
  auto t0 = std::chrono::steady_clock::now();
  Loaded_domain d = load_domain(input, in_opt, false);
  // Small holes become islands: the decomposition runs on the domain with them
  // meshed through, the path goes round them, the measures are taken on the domain.
  CGAL_QD::Island_split islands;
  double island_size = 0;
  CGAL_QD::Surface_mesh filled;
  if (d.polygon && in_opt.island_size != 0) {
    island_size = in_opt.island_size < 0 ? 0.1 * CGAL_QD::outer_diameter(*d.polygon) : in_opt.island_size;
    islands = CGAL_QD::split_islands(*d.polygon, island_size);
  }
  const bool has_islands = !islands.islands.empty();
  if (d.polygon) {
    // the two meshes are independent: one per core
    CGAL_QD::internal::parallel_for(has_islands ? 2 : 1, opt.threads, [&](std::size_t k) {
      if (k == 0) d.mesh = mesh_polygon_input(*d.polygon, in_opt, input);
      else filled = mesh_polygon_input(islands.domain, in_opt, input, islands.islands);
    });
  }
  check_tool_fits(d.mesh, opt.radius, opt.clearance);
  auto t_read = std::chrono::steady_clock::now();
  // The computation runs on the domain scaled by a power of two (see Normalization);
  // `iopt` holds the tool in those units, every output is scaled back.
  const Normalization n = normalization_for(d.mesh, input);
  apply_normalization(n, d.mesh);
  if (has_islands) apply_normalization(n, filled);
  const CGAL_QD::Surface_mesh& decomposed = has_islands ? filled : d.mesh;
  CGAL_QD::Coverage_options iopt = opt;
  for (auto ring : islands.islands) {
    for (auto& p : ring) p = CGAL_QD::Point_2(n.to_internal(p.x()), n.to_internal(p.y()));
    iopt.islands.push_back(std::move(ring));
  }
  iopt.radius = n.to_internal(opt.radius);
  if (opt.clearance >= 0) iopt.clearance = n.to_internal(opt.clearance);
  iopt.step = n.to_internal(opt.step);
  CGAL_QD::Decomposition_options dopt;
  Progress_line progress(quiet);
  dopt.progress = [&progress](const std::string& stage) { progress.stage(stage); };
  // Mesh inputs too coarse for the tool are remeshed (polygons were meshed for it).
  std::optional<CGAL_QD::Tool_remeshing> remeshing;
  const auto t_remesh = std::chrono::steady_clock::now();
  if (!d.from_polygon && in_opt.tool_radius > 0) {
    progress.stage("remeshing for the tool");
    remeshing = CGAL_QD::remesh_for_tool(d.mesh, n.to_internal(in_opt.tool_radius));
  }
  const auto t_decompose = std::chrono::steady_clock::now();
  auto S = CGAL_QD::decompose_surface(decomposed, dopt);
  progress.stage("lanes and tour");
  iopt.progress = [&progress](std::size_t done, std::size_t cells, std::size_t lanes) {
    progress.cells(done, cells, lanes);
  };
  auto t1 = std::chrono::steady_clock::now();
  CGAL_QD::Coverage_plan plan = CGAL_QD::plan_coverage_path(S, iopt);
  auto t2 = std::chrono::steady_clock::now();
  progress.stage("measuring the path");
  CGAL_QD::Measure_options measure_options = CGAL_QD::report_measure_options(iopt.radius);
  measure_options.threads = opt.threads;
  CGAL_QD::Coverage_measures M = CGAL_QD::measure_coverage(d.mesh, plan.path, iopt.radius, measure_options);
  auto t3 = std::chrono::steady_clock::now();
  std::optional<CGAL_QD::Point_coverage> point_check;
  if (check) {
    progress.stage("checking every vertex and face centroid");
    point_check = CGAL_QD::check_point_coverage(d.mesh, plan.path, iopt.radius);
  }
  progress.end_line();
  const double point_check_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t3).count();
  // the picture is drawn on the normalized domain: the same drawing, only its
  // coordinate system differs by the power of two
  if (!svg.empty()) {
    CGAL_QD::Plan_svg_options so;
    if (point_check) so.missed_points = point_check->missed;
    CGAL_QD::write_plan_svg(tmp.svg, S, plan, iopt.radius, so);
  }
  nlohmann::json j = analysis_json(decomposed, S);
  denormalize_report(j, n);
  denormalize_measures(M, n);
  if (point_check) denormalize_point_coverage(*point_check, n, d.polygon_projection.get());
  denormalize_path(plan.path, n);

  if (!out_path.empty()) {
    CGAL_QD::Path_write_options w;
    if (d.polygon_projection) {
      auto proj = d.polygon_projection;
      w.to_file = [proj](const CGAL_QD::Point_2& p) { return proj->inverse(p); };
    }
    CGAL_QD::write_path(tmp.path, plan.path, w);
  }
  j["input"] = input;
  if (remeshing) // (the reason's lengths are in the computation's units, see normalization)
    j["remeshing"] = {{"done", remeshing->done}, {"mean_edge_before", n.to_input(remeshing->mean_edge)},
                      {"mean_border_edge_before", n.to_input(remeshing->mean_border_edge)},
                      {"target_edge", n.to_input(remeshing->target_edge)}, {"faces_before", remeshing->faces_before},
                      {"faces_after", remeshing->faces_after}, {"why", remeshing->reason}};
  if (n.active()) j["normalization"] = {{"unit", n.unit}, {"why", "computed on the domain divided by unit; every "
                                                                  "length and area of this report is in input units"}};
  j["method"] = "quadratic_differential";
  j["radius"] = opt.radius;
  j["clearance"] = opt.clearance < 0 ? opt.radius : opt.clearance;
  j["spacing"] = plan.spacing;
  if (opt.step > 0) j["step"] = opt.step;
  j["lane_direction"] = plan.lane_direction;
  j["strip_sweep"] = plan.strip_sweep;
  j["objective"] = opt.objective == CGAL_QD::Path_objective::turns ? "turns" : "length";
  if (opt.objective == CGAL_QD::Path_objective::length) j["turn_cost"] = CGAL_QD::turn_cost(opt);
  j["lane_density"] = opt.lane_density == CGAL_QD::Lane_density::need      ? "need"
                      : opt.lane_density == CGAL_QD::Lane_density::partial ? "partial"
                                                                           : "full";
  if (d.polygon) {
    nlohmann::json isl = nlohmann::json::array();
    for (std::size_t k = 0; k < islands.islands.size(); ++k)
      isl.push_back({{"hole", islands.island_hole[k] + 1}, {"diameter", islands.island_diameter[k]}});
    j["islands"] = {{"size", island_size}, {"islands", isl},
                    {"why", "holes at most `size` across are islands: the decomposition ignores them, the path goes "
                            "round them (hole numbers are 1-based, in file order)"}};
  }
  nlohmann::json cells = nlohmann::json::array();
  for (std::size_t i = 0; i < plan.cells.size(); ++i)
    cells.push_back({{"lanes", plan.cells[i].lanes}, {"visits", plan.cells[i].visits},
                     {"transversal_length", n.to_input(plan.cells[i].transversal_length)},
                     {"lane_direction", plan.cells[i].vertical_lanes ? "vertical" : "horizontal"},
                     {"extra_transversals", plan.cells[i].extra_transversals},
                     {"partial_lanes", plan.cells[i].partial_lanes},
                     {"sub_strips", plan.cells[i].sub_strips},
                     {"lane_length_kept", plan.cells[i].lane_length_kept}});
  j["plan_cells"] = cells;
  j["tour"] = nlohmann::json::array();
  for (const auto& s : plan.tour) j["tour"].push_back({{"cell", s.cell}, {"from_zero", s.from}, {"to_zero", s.to}, {"pass", s.pass}});
  j["path"] = {{"length", M.length}, {"points", plan.path.points.size()}, {"turns", M.turns},
               {"lanes", plan.lanes}, {"per_robot_lengths", M.robot_lengths},
               {"narrow_passages", plan.narrow_passages},
               {"narrow_passage_length", n.to_input(plan.narrow_passage_length)},
               {"spurs", plan.spurs}, {"spur_length", n.to_input(plan.spur_length)}};
  if (!out_path.empty()) j["path"]["file"] = out_path;
  j["measures"] = CGAL_QD::to_json(M);
  if (point_check) {
    j["point_check"] = CGAL_QD::to_json(*point_check);
    j["timings"]["point_check"] = point_check_seconds;
  }
  j["warnings"] = nlohmann::json::array();  // always present, so that a reader need not test for it
  for (const auto& w : plan.warnings) j["warnings"].push_back(w);
  for (std::size_t i = 0; i < plan.warnings.size() && i < 3; ++i) std::cerr << "cgal_qd: warning: " << plan.warnings[i] << "\n";
  if (plan.warnings.size() > 3) std::cerr << "cgal_qd: " << plan.warnings.size() - 3 << " more warnings in the report\n";
  j["timings"]["read_and_mesh"] = std::chrono::duration<double>(t_read - t0).count();
  if (remeshing) j["timings"]["remesh"] = std::chrono::duration<double>(t_decompose - t_remesh).count();
  j["timings"]["decompose"] = std::chrono::duration<double>(t1 - t_decompose).count();
  j["timings"]["plan"] = std::chrono::duration<double>(t2 - t1).count();
  for (const auto& [stage, seconds] : plan.timings) j["timings"]["plan_" + stage] = seconds;
  j["timings"]["measure"] = std::chrono::duration<double>(t3 - t2).count();
  j["timings"]["total"] = std::chrono::duration<double>(t3 - t0).count();
  if (!report_file.empty()) write_json_report(tmp.report, report_file, j);
  if (remeshing && remeshing->done)
    std::cout << "remeshed for the tool: " << remeshing->faces_before << " -> " << remeshing->faces_after
              << " triangles, edges of " << n.to_input(remeshing->target_edge) << " (--no-remesh keeps the input mesh)\n";
  if (has_islands) std::cout << islands.islands.size() << " of " << d.polygon->holes.size() << " holes are islands (at most " << island_size << " across); ";
  std::cout << S.zeros.zeros.size() << " zeros, " << S.cells.cells.size() << " cells, " << plan.lanes << " lanes; path "
            << M.length << " long (" << M.length_ratio << " x the lower bound A/2delta), " << M.turns << " turns; coverage "
            << 100 * M.coverage_rate << " %, overlap " << 100 * M.overlap_rate << " %\n";
  outputs.commit(&std::cerr);
  return 0;
}

} // namespace cgal_qd_cli
