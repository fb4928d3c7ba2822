// `cgal_qd plan` with the quadratic-differential method: decomposition, lanes, tour,
// one continuous path; writes the path, a picture and a JSON report.
#include "analysis_report.h"
#include "commands.h"
#include "svg_writer.h"

#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/coverage_path.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/path_io.h>
#include <CGAL_QD/report_json.h>

#include <chrono>
#include <fstream>
#include <iostream>

namespace cgal_qd_cli {

namespace {

/// The two coordinates of the view: drop the axis of smallest extent.
struct View {
  int ax = 0, ay = 1;
  template <class P>
  CGAL_QD::Point_2 operator()(const P& p) const {
    const double c[3] = {double(p.x()), double(p.y()), double(p.z())};
    return CGAL_QD::Point_2(c[ax], c[ay]);
  }
};

template <class Mesh>
void write_plan_svg(const std::string& file, const CGAL_QD::Surface_decomposition<Mesh>& S,
                    const CGAL_QD::Coverage_plan& plan, double radius) {
  const auto& A = S.arrays();
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const auto& p : A.position)
    for (int k = 0; k < 3; ++k) { lo[k] = std::min(lo[k], p[k]); hi[k] = std::max(hi[k], p[k]); }
  View view;
  int drop = 0;
  for (int k = 1; k < 3; ++k)
    if (hi[k] - lo[k] < hi[drop] - lo[drop]) drop = k;
  view.ax = drop == 0 ? 1 : 0;
  view.ay = drop == 2 ? 1 : 2;
  Svg_writer svg(file);
  svg.begin({lo[view.ax], lo[view.ay], hi[view.ax], hi[view.ay]});
  for (int f = 0; f < A.num_faces(); ++f) {
    std::vector<CGAL_QD::Point_2> tri;
    for (int k = 0; k < 3; ++k) tri.push_back(view(A.position[A.corner[f][k]]));
    svg.polygon(tri, "#f2f2f2", "#f2f2f2");
  }
  const auto& P = plan.path;
  for (std::size_t r = 0; r < P.robot_count(); ++r) {
    const auto [b, e] = P.robot_range(r);
    std::vector<CGAL_QD::Point_2> pts;
    for (std::size_t i = b; i < e; ++i) pts.push_back(view(P.points[i]));
    svg.swath(pts, r % 2 ? "#9ecae1" : "#a1d99b", 2 * radius, 0.35);
  }
  static const char* colour[] = {"#1f4fd6", "#ff7f0e", "#2ca02c", "#7b3294"}; // lane, turn, transfer, perimeter
  for (std::size_t i = 0; i + 1 < P.points.size(); ++i) {
    if (!P.has_segment(i)) continue;
    svg.line(view(P.points[i]), view(P.points[i + 1]), colour[int(P.tags[i])], 1.0);
  }
  for (int f = 0; f < A.num_faces(); ++f)
    for (int j = 0; j < 3; ++j)
      if (A.neighbor[f][j] < 0)
        svg.line(view(A.position[A.corner[f][j]]), view(A.position[A.corner[f][(j + 1) % 3]]), "black", 1.5);
  for (const auto& z : S.zeros.zeros) svg.circle(view(A.position[z.vertex]), 4, "#d62728");
  if (!P.points.empty()) {
    svg.circle(view(P.points.front()), 5, "#2ca02c", "black");
    svg.circle(view(P.points.back()), 5, "#d62728", "black");
  }
}

} // namespace

int run_plan_qd(const std::string& input, const Input_options& in_opt, const CGAL_QD::Coverage_options& opt,
                const std::string& out_path, const std::string& svg, const std::string& report_file) {
  check_radius(opt.radius);
  auto t0 = std::chrono::steady_clock::now();
  Loaded_domain d = load_domain(input, in_opt);
  CGAL_QD::Decomposition_options dopt;
  dopt.progress = [](const std::string& stage) { std::cerr << "cgal_qd: " << stage << "\n"; };
  auto S = CGAL_QD::decompose_surface(d.mesh, dopt);
  std::cerr << "cgal_qd: lanes and tour\n";
  auto t1 = std::chrono::steady_clock::now();
  CGAL_QD::Coverage_plan plan = CGAL_QD::plan_coverage_path(S, opt);
  auto t2 = std::chrono::steady_clock::now();
  std::cerr << "cgal_qd: measuring the path\n";
  CGAL_QD::Coverage_measures M = CGAL_QD::measure_coverage(d.mesh, plan.path, opt.radius);
  auto t3 = std::chrono::steady_clock::now();

  if (!out_path.empty()) {
    CGAL_QD::Path_write_options w;
    if (d.polygon_projection) {
      auto proj = d.polygon_projection;
      w.to_file = [proj](const CGAL_QD::Point_2& p) { return proj->inverse(p); };
    }
    CGAL_QD::write_path(out_path, plan.path, w);
  }
  if (!svg.empty()) write_plan_svg(svg, S, plan, opt.radius);

  nlohmann::json j = analysis_json(d.mesh, S);
  j["input"] = input;
  j["method"] = "quadratic_differential";
  j["radius"] = opt.radius;
  j["clearance"] = opt.clearance < 0 ? opt.radius : opt.clearance;
  j["spacing"] = plan.spacing;
  if (opt.step > 0) j["step"] = opt.step;
  j["lane_direction"] = plan.lane_direction;
  nlohmann::json cells = nlohmann::json::array();
  for (std::size_t i = 0; i < plan.cells.size(); ++i)
    cells.push_back({{"lanes", plan.cells[i].lanes}, {"visits", plan.cells[i].visits},
                     {"transversal_length", plan.cells[i].transversal_length}});
  j["plan_cells"] = cells;
  j["tour"] = nlohmann::json::array();
  for (const auto& s : plan.tour) j["tour"].push_back({{"cell", s.cell}, {"from_zero", s.from}, {"to_zero", s.to}, {"pass", s.pass}});
  j["path"] = {{"length", M.length}, {"points", plan.path.points.size()}, {"turns", M.turns},
               {"lanes", plan.lanes}, {"per_robot_lengths", M.robot_lengths}};
  if (!out_path.empty()) j["path"]["file"] = out_path;
  j["measures"] = CGAL_QD::to_json(M);
  for (const auto& w : plan.warnings) j["warnings"].push_back(w);
  j["timings"]["plan"] = std::chrono::duration<double>(t2 - t1).count();
  j["timings"]["measure"] = std::chrono::duration<double>(t3 - t2).count();
  j["timings"]["total"] = std::chrono::duration<double>(t3 - t0).count();
  if (!report_file.empty()) {
    std::ofstream os(report_file);
    if (!os) throw CGAL_QD::invalid_argument("cannot write '" + report_file + "'");
    os << j.dump(2) << "\n";
  }
  std::cout << S.zeros.zeros.size() << " zeros, " << S.cells.cells.size() << " cells, " << plan.lanes << " lanes; path "
            << M.length << " long (" << M.length_ratio << " x the lower bound A/2delta), " << M.turns << " turns; coverage "
            << 100 * M.coverage_rate << " %, overlap " << 100 * M.overlap_rate << " %\n";
  return 0;
}

} // namespace cgal_qd_cli
