// cgal_qd: coverage paths on surfaces from holomorphic quadratic differentials.
//
// Exit codes: 0 success; 1 unexpected internal error; 2 invalid input; 3 unsupported
// topology (e.g. a sphere); 4 numerical failure; 5 invalid argument; 105-109 command
// line syntax errors (CLI11).
#include "analysis_report.h"
#include "commands.h"
#include "domain_input.h"
#include "output_files.h"
#include "report_json.h"

#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/mesh_io.h>
#include <CGAL_QD/plan_svg.h>
#include <CGAL_QD/topology.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

namespace {

using namespace cgal_qd_cli;

void add_input_options(CLI::App* cmd, std::string& input, Input_options& opt) {
  cmd->add_option("INPUT", input, "domain: mesh (.off .obj .ply .stl) or polygon (.wkt .geojson .json .dat)")
      ->required();
  cmd->add_option("--geographic", opt.geographic, "polygon coordinates are lon/lat: auto, yes, no")
      ->check(CLI::IsMember({"auto", "yes", "no"}));
  cmd->add_option("--max-edge", opt.max_edge, "polygon meshing: longest edge (0 = from --target-faces)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--target-faces", opt.target_faces, "polygon meshing: about this many triangles")
      ->check(CLI::PositiveNumber);
}

int run_info(const std::string& input, const Input_options& opt, bool json) {
  Loaded_domain d = load_domain(input, opt);
  auto T = CGAL_QD::compute_topology(d.mesh);
  if (json) {
    nlohmann::json j;
    j["input"] = input;
    j["topology"] = topology_json(d.mesh, T);
    if (d.geographic) j["projection"] = d.projection;
    std::cout << j.dump(2) << "\n";
  } else {
    print_topology(std::cout, d.mesh, T);
  }
  CGAL_QD::require_supported(T);
  return 0;
}

int run_mesh(const std::string& input, const Input_options& opt, const std::string& output) {
  Output_files outputs;
  outputs.add_input(input);
  const std::string output_tmp = outputs.add(output, "-o");
  Loaded_domain d = load_domain(input, opt);
  auto T = CGAL_QD::compute_topology(d.mesh);
  CGAL_QD::write_triangle_mesh(output_tmp, d.mesh);
  outputs.commit();
  std::cerr << "wrote " << output << ": " << T.vertices << " vertices, " << T.faces << " faces, "
            << T.boundary_loops.size() << " boundary loops\n";
  return 0;
}

int run_analyze(const std::string& input, const Input_options& opt, bool json, const std::string& svg,
                const std::string& report, const std::string& phi_coefficients) {
  Output_files outputs;
  outputs.add_input(input);
  const std::string svg_tmp = outputs.add(svg, "--svg");
  const std::string report_tmp = outputs.add(report, "--report");
  Loaded_domain d = load_domain(input, opt);
  CGAL_QD::Decomposition_options o;
  o.progress = [](const std::string& stage) { std::cerr << "cgal_qd: " << stage << "\n"; };
  if (!phi_coefficients.empty()) {
    std::vector<double> v;
    std::stringstream ss(phi_coefficients);
    std::string item;
    while (std::getline(ss, item, ',')) {
      try { v.push_back(std::stod(item)); } catch (...) {
        throw CGAL_QD::invalid_argument("--phi-coefficients: '" + item + "' is not a number");
      }
    }
    const int n = int(std::lround(std::sqrt(double(v.size()))));
    if (n * n != int(v.size()) || n == 0)
      throw CGAL_QD::invalid_argument("--phi-coefficients needs n*n comma-separated numbers (row-major C)");
    o.phi.coefficients = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(v.data(), n, n);
  }
  const Normalization n = normalization_for(d.mesh, input); // as in plan: computed at unit scale
  apply_normalization(n, d.mesh);
  auto S = CGAL_QD::decompose_surface(d.mesh, o);
  nlohmann::json j = analysis_json(d.mesh, S);
  denormalize_report(j, n);
  j["input"] = input;
  if (n.active()) j["normalization"] = {{"unit", n.unit}};
  if (!svg.empty()) CGAL_QD::write_decomposition_svg(svg_tmp, S);
  if (!report.empty()) write_json_report(report_tmp, report, j);
  outputs.commit();
  if (json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "class " << j["topology"]["class"].get<std::string>() << ", " << S.zeros.zeros.size() << " zeros, "
              << S.critical.trajectories.size() << " critical trajectories, " << S.cells.cells.size() << " cells\n";
    for (const auto& c : j["cells"])
      std::cout << "  " << c["kind"].get<std::string>() << " area " << c["area"].get<double>() << "\n";
    if (j.contains("warnings"))
      for (const auto& w : j["warnings"]) std::cout << "warning: " << w.get<std::string>() << "\n";
  }
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"cgal_qd: robot coverage paths on surfaces from holomorphic quadratic differentials"};
  app.require_subcommand(1);
  std::string input, output;
  Input_options in_opt;
  bool json = false;

  CLI::App* info = app.add_subcommand("info", "print the topology of a domain (loops, genus, class, area)");
  add_input_options(info, input, in_opt);
  info->add_flag("--json", json, "print one JSON object");

  CLI::App* mesh = app.add_subcommand("mesh", "triangulate a polygon domain (or re-save a mesh)");
  add_input_options(mesh, input, in_opt);
  mesh->add_option("-o,--output", output, "output mesh (.off .obj .ply .stl)")->required();

  std::string svg, report, phi_coefficients; // shared by analyze and plan
  CLI::App* analyze = app.add_subcommand("analyze", "zeros, critical trajectories and cells of the quadratic differential");
  add_input_options(analyze, input, in_opt);
  analyze->add_flag("--json", json, "print the report as JSON");
  analyze->add_option("--svg", svg, "write a picture: domain, cells, critical graph, zeros");
  analyze->add_option("--report", report, "write the JSON report to a file");
  analyze->add_option("--phi-coefficients", phi_coefficients,
                      "multiply-connected: symmetric matrix C of Phi = sum C_ij zeta_i zeta_j, row-major, comma-separated");

  std::string path_file;
  std::string radius_text, clearance_text = "-1", step_text = "0"; // numbers, checked by the commands (exit 5)
  CLI::App* evaluate = app.add_subcommand("evaluate", "measure a coverage path (any CSV/GeoJSON/OBJ) on a domain: "
                                                      "coverage, overlap, length ratio, turns");
  add_input_options(evaluate, input, in_opt);
  evaluate->add_option("PATH", path_file, "path file: .csv waypoints, .geojson LineString(s), .obj polyline(s)")
      ->required();
  evaluate->add_option("-r,--radius", radius_text, "tool radius delta (domain units; metres for lon/lat domains)")
      ->required();
  evaluate->add_flag("--json", json, "print the measures as JSON");
  evaluate->add_option("--report", report, "write the JSON report to a file");
  bool check = false;  // shared by evaluate and plan
  const std::string check_help = "also check every vertex and face centroid: covered, unreachable by the tool, or "
                                 "missed (exact, slower than the sampled measures)";
  evaluate->add_flag("--check", check, check_help);

  CGAL_QD::Coverage_options copt;
  std::string method = "qd";
  CLI::App* plan = app.add_subcommand("plan", "plan a continuous coverage path for a tool of radius R");
  add_input_options(plan, input, in_opt);
  plan->add_option("-r,--radius", radius_text, "tool radius delta")->required();
  plan->add_option("--clearance", clearance_text, "distance kept from the boundary (default: the radius)");
  plan->add_option("--step", step_text, "lanes every STEP along each cell's transversal (paper's density step) "
                                        "instead of the guaranteed-coverage spacing");
  plan->add_option("--threads", copt.threads, "threads for the meshing, the lanes and the measures (0: one per "
                                              "core); the outputs do not depend on it");
  plan->add_option("--robots", copt.robots, "split the path into K contiguous parts of nearly equal length")
      ->check(CLI::PositiveNumber);
  std::string lanes = "auto";
  plan->add_option("--lanes", lanes, "lane direction in strips: horizontal (Im xi = const, boundary to boundary), "
                                     "vertical (Re xi = const, along the boundary arcs) or auto (fewer turns)")
      ->check(CLI::IsMember({"auto", "horizontal", "vertical"}));
  std::string density = "need";
  plan->add_option("--lane-density", density, "need: strips split along Re xi where the lanes they need change "
                                              "(sub-strips), and partial lanes where the leaves converge; partial: "
                                              "partial lanes only (a lane is kept where its neighbours leave a gap "
                                              "above 2 R); full: whole leaves")
      ->check(CLI::IsMember({"need", "partial", "full"}));
  std::string strip_sweep = "auto";
  plan->add_option("--strip-sweep", strip_sweep, "strips the tour crosses twice: interlaced (the paper's: every other "
                                                 "lane on each crossing), once (every lane on the first crossing, "
                                                 "sub-strips where the need changes; the second crossing is a "
                                                 "transfer) or auto (both planned, the better kept by --objective)")
      ->check(CLI::IsMember({"auto", "interlaced", "once"}));
  std::string island_text = "auto";
  plan->add_option("--island-size", island_text, "polygon domains: holes at most this wide (input units, metres for "
                                                 "lon/lat) are islands that the lanes are cut by and the path goes "
                                                 "round, instead of shaping the lanes; auto: planned with a tenth of "
                                                 "the outer ring's diameter and with every hole an island, the "
                                                 "better path kept by --objective; all: every hole; 0: none");
  std::string foliation = "auto";
  plan->add_option("--foliation", foliation, "qd, polygon domains: harmonic (the harmonic forms' foliation: lanes that "
                                             "follow the outline and the holes), flat (the flat differential: "
                                             "straight lanes across --sweep-angle, the holes as islands) or auto "
                                             "(both planned, the better path kept by --objective, a harmonic candidate "
                                             "only when its leaves are evenly spaced, lane excess <= 1.05; harmonic "
                                             "when --island-size is given)")
      ->check(CLI::IsMember({"auto", "harmonic", "flat"}));
  plan->add_option("--flat-directions", in_opt.flat_directions,
                   "qd's flat foliation with --sweep-angle auto: how many of the best-estimated directions are "
                   "planned (each is a run of its own: 1 is the fastest); 0 (the default): the two best and the "
                   "best one's perpendicular")
      ->check(CLI::Range(0, 12));
  plan->add_option("--candidate-budget", in_opt.candidate_budget,
                   "qd: the work of the candidate plans (island splits, flat directions, other rectangle corners "
                   "of a disk), planned while it stays within this budget, the split with the most islands and "
                   "the best flat direction first; a candidate's work is "
                   "A/(2R^2), its path's lower bound in tool radii (a field of a square kilometre at R = 1.5 m: "
                   "222 000); the first candidate is always planned")
      ->check(CLI::PositiveNumber);
  std::string strebel_text = "auto";
  plan->add_option("--strebel-form", strebel_text,
                   "qd, closed surfaces of genus g >= 1: which harmonic basis form (0 .. 2g-1, as in `analyze`) "
                   "makes the Strebel differential whose closed leaves are the lanes; auto: each is a candidate "
                   "(within --candidate-budget), the better path kept");
  bool no_remesh = false;
  plan->add_flag("--no-remesh", no_remesh, "polygon domains: mesh uniformly (--max-edge, --target-faces) instead of "
                                          "from the tool (edges of R/2 near the boundary, graded coarser inside); "
                                          "meshes: keep the input mesh (by default a mesh whose mean edge exceeds "
                                          "R/2 is remeshed to edges of 0.45 R, its border kept)");
  std::string sweep_angle_text = "auto", objective = "length";
  plan->add_option("--sweep-angle", sweep_angle_text, "boustrophedon, and qd's flat foliation: direction of the "
                                                      "sweep in degrees (lanes perpendicular to it), or auto: the "
                                                      "best of the outer ring's edge directions and every 15 degrees "
                                                      "(qd: the two best estimates are planned)");
  plan->add_option("--objective", objective, "what the automatic choices keep: the shortest path (length) or the "
                                             "fewest turns (turns); qd: the lane direction (--lanes auto), "
                                             "boustrophedon: the sweep direction (--sweep-angle auto)")
      ->check(CLI::IsMember({"length", "turns"}));
  std::string turn_cost_text = "auto";
  plan->add_option("--turn-cost", turn_cost_text, "qd, objective length: what a turn costs as a length (input units, "
                                                  "metres for lon/lat): the layout with the least length + cost x "
                                                  "turns is kept; auto: a tenth of the radius (a tie-break); 0: the length alone");
  std::string margin_text = "auto";
  plan->add_option("--lane-margin", margin_text, "qd, guaranteed spacing: neighbouring lanes are at most 2R(1 - M) "
                                                 "apart, a lane at most R(1 - M) from a cell's side; M in [0, 0.5); "
                                                 "auto: 0.01 for the flat foliation's straight lanes (their gaps "
                                                 "are exact), 0.05 for the others (measured as chords, sampled)");
  plan->add_option("--method", method, "qd (quadratic differential), boustrophedon (baseline, polygons only) or "
                                       "auto (polygons: plan with both, keep the better path by --objective)")
      ->check(CLI::IsMember({"qd", "boustrophedon", "auto"}));
  plan->add_option("-o,--output", output, "path file: .csv, .geojson (input coordinates), .obj");
  plan->add_option("--svg", svg, "picture of the domain, path and swept area");
  plan->add_option("--report", report, "JSON report: topology, zeros, cells, tour, path, measures, timings");
  plan->add_flag("--check", check, check_help);
  bool quiet = false;
  plan->add_flag("-q,--quiet", quiet, "no stage lines and no progress line on stderr (warnings and errors remain)");

  CLI11_PARSE(app, argc, argv);
  try {
    if (info->parsed()) return run_info(input, in_opt, json);
    if (mesh->parsed()) return run_mesh(input, in_opt, output);
    if (analyze->parsed()) return run_analyze(input, in_opt, json, svg, report, phi_coefficients);
    if (evaluate->parsed())
      return run_evaluate(input, path_file, parse_number(radius_text, "--radius"), json, in_opt, report, check);
    if (plan->parsed()) {
      copt.radius = parse_number(radius_text, "--radius");
      copt.clearance = parse_number(clearance_text, "--clearance");
      copt.step = parse_number(step_text, "--step");
      if (turn_cost_text != "auto") {
        copt.turn_cost = parse_number(turn_cost_text, "--turn-cost");
        if (!(copt.turn_cost >= 0)) throw CGAL_QD::invalid_argument("--turn-cost must be a number >= 0 or auto");
      }
      if (margin_text != "auto") {
        copt.margin = parse_number(margin_text, "--lane-margin");
        if (!(copt.margin >= 0 && copt.margin < 0.5))
          throw CGAL_QD::invalid_argument("--lane-margin must be a number in [0, 0.5) or auto");
        in_opt.lane_margin_given = true;
      }
      copt.lane_direction = lanes == "horizontal" ? CGAL_QD::Lane_direction::horizontal
                            : lanes == "vertical" ? CGAL_QD::Lane_direction::vertical
                                                  : CGAL_QD::Lane_direction::automatic;
      copt.lane_density = density == "full"      ? CGAL_QD::Lane_density::full
                          : density == "partial" ? CGAL_QD::Lane_density::partial
                                                 : CGAL_QD::Lane_density::need;
      copt.strip_sweep = strip_sweep == "interlaced" ? CGAL_QD::Strip_sweep::interlaced
                         : strip_sweep == "once"     ? CGAL_QD::Strip_sweep::once
                                                     : CGAL_QD::Strip_sweep::automatic;
      if (!no_remesh) in_opt.tool_radius = copt.radius;
      if (island_text == "all") {
        in_opt.island_size = std::numeric_limits<double>::infinity();
      } else if (island_text != "auto") {
        in_opt.island_size = parse_number(island_text, "--island-size");
        if (!(in_opt.island_size >= 0) || !std::isfinite(in_opt.island_size))
          throw CGAL_QD::invalid_argument("--island-size must be a finite number >= 0 (0: no islands), all or auto");
      }
      if (strebel_text != "auto") {
        const double k = parse_number(strebel_text, "--strebel-form");
        if (!(k >= 0 && k < 1000 && k == std::floor(k)))
          throw CGAL_QD::invalid_argument("--strebel-form must be a form index 0, 1, ... or auto");
        in_opt.strebel_form = int(k);
      }
      Boustrophedon_cli_options bcd;
      if (sweep_angle_text != "auto") bcd.sweep_angle_deg = parse_number(sweep_angle_text, "--sweep-angle");
      bcd.fewest_turns = objective == "turns";
      // (an island size given asks for the holes of that size as holes: harmonic only,
      // unless the flat foliation is asked for)
      in_opt.foliation = foliation == "auto" && island_text != "auto" ? "harmonic" : foliation;
      if (bcd.sweep_angle_deg && method != "boustrophedon") {
        if (foliation == "harmonic" && method == "qd")
          throw CGAL_QD::invalid_argument("--sweep-angle goes with --method boustrophedon or auto, or with qd's "
                                          "flat foliation (--foliation flat or auto)");
        in_opt.flat_sweep_deg = bcd.sweep_angle_deg;
      }
      if (method == "boustrophedon")
        return run_plan_boustrophedon(input, in_opt, copt.radius, copt.clearance, bcd, output, svg, report, check);
      copt.objective = bcd.fewest_turns ? CGAL_QD::Path_objective::turns : CGAL_QD::Path_objective::length;
      if (method == "auto") return run_plan_auto(input, in_opt, copt, bcd, output, svg, report, check, quiet);
      return run_plan_qd(input, in_opt, copt, output, svg, report, check, quiet);
    }
  } catch (const CGAL_QD::Error& e) {
    std::cerr << "cgal_qd: error: " << e.what() << "\n";
    return e.exit_code();
  } catch (const std::exception& e) {
    std::cerr << "cgal_qd: internal error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
