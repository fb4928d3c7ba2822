// cgal_qd plan --method boustrophedon: the baseline planner (boustrophedon
// cellular decomposition), its path, picture and report with the same measures as
// the QD planner.
#include "commands.h"
#include "svg_writer.h"

#include <CGAL_QD/boustrophedon.h>
#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/mesh_io.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/path_io.h>
#include <CGAL_QD/polygon_domain.h>
#include <CGAL_QD/report_json.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <vector>

namespace cgal_qd_cli {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// Domain (grey holes), tool swath clipped to the domain (covered area), path
/// coloured by segment tag, start (green) and end (red) of every robot.
void write_plan_svg(const std::string& file, const CGAL_QD::Polygon_domain& poly, const CGAL_QD::Coverage_path& path,
                    double radius) {
  using CGAL_QD::Path_tag;
  std::vector<std::vector<CGAL_QD::Point_2>> rings{poly.outer};
  for (const auto& h : poly.holes) rings.push_back(h);
  auto box = Svg_writer::empty_bbox();
  Svg_writer::extend_bbox(box, poly.outer);
  Svg_writer svg(file);
  svg.begin(box);
  svg.polygon_with_holes(rings, "#f4f4f4", "none");
  svg.begin_clip(rings);
  for (std::size_t r = 0; r < path.robot_count(); ++r) {
    const auto [b, e] = path.robot_range(r);
    std::vector<CGAL_QD::Point_3> pts(path.points.begin() + std::ptrdiff_t(b), path.points.begin() + std::ptrdiff_t(e));
    svg.swath(pts, "#9ecae1", 2 * radius, 0.6);
  }
  svg.end_group();
  for (const auto& h : poly.holes) svg.polygon(h, "#bdbdbd", "none");
  svg.polygon_with_holes(rings, "none", "black", 1.5);
  auto colour = [](Path_tag t) {
    return t == Path_tag::lane ? "#08519c" : t == Path_tag::turn ? "#31a354" : "#e6550d";
  };
  for (std::size_t r = 0; r < path.robot_count(); ++r) {
    const auto [b, e] = path.robot_range(r);
    std::size_t i = b;
    while (i + 1 < e) {  // one polyline per run of segments with the same tag
      std::size_t k = i;
      std::vector<CGAL_QD::Point_3> run{path.points[i]};
      while (k + 1 < e && path.tags[k] == path.tags[i]) run.push_back(path.points[++k]);
      svg.polyline(run, colour(path.tags[i]), path.tags[i] == Path_tag::transfer ? 1.2 : 0.9);
      i = k;
    }
    svg.circle(path.points[b], 4, "#2ca02c");
    svg.circle(path.points[e - 1], 4, "#d62728");
  }
  svg.end();
}

} // namespace

int run_plan_boustrophedon(const std::string& domain_path, const Input_options& in_opt, double radius,
                           double clearance, const std::string& out_path, const std::string& svg,
                           const std::string& report_file) {
  check_radius(radius);
  if (!std::isfinite(clearance))
    throw CGAL_QD::invalid_argument("--clearance must be a finite number (negative: the tool radius)");
  if (CGAL_QD::is_mesh_file(domain_path))
    throw CGAL_QD::invalid_argument("--method boustrophedon plans on planar polygon domains only (WKT, GeoJSON, "
                                    "CGAL polygon-with-holes text); '" + domain_path +
                                    "' is a mesh: use the default method (qd) for meshes and surfaces");
  // fail before the work: unknown path format, unwritable output files
  if (!out_path.empty()) (void)CGAL_QD::path_format_from_filename(out_path);
  for (const std::string* f : {&out_path, &svg, &report_file}) {
    if (f->empty()) continue;
    const bool existed = bool(std::ifstream(*f));
    const bool writable = bool(std::ofstream(*f, std::ios::app));
    if (!existed) std::remove(f->c_str());  // leave no empty file behind
    if (!writable) throw CGAL_QD::invalid_argument("cannot write '" + *f + "'");
  }
  nlohmann::json timings;
  auto t = Clock::now();
  CGAL_QD::Polygon_read_options ro;
  ro.geographic = in_opt.geographic == "yes"  ? CGAL_QD::Polygon_read_options::Geographic::yes
                  : in_opt.geographic == "no" ? CGAL_QD::Polygon_read_options::Geographic::no
                                              : CGAL_QD::Polygon_read_options::Geographic::automatic;
  const CGAL_QD::Polygon_domain poly = CGAL_QD::read_polygon_domain(domain_path, ro);
  timings["read"] = seconds_since(t);

  t = Clock::now();
  CGAL_QD::Boustrophedon_options bo;
  bo.clearance = clearance;
  const CGAL_QD::Boustrophedon_result R = CGAL_QD::boustrophedon_coverage(poly.outer, poly.holes, radius, bo);
  timings["plan"] = seconds_since(t);

  if (!out_path.empty()) {
    CGAL_QD::Path_write_options wo;
    if (poly.projection) {
      const CGAL_QD::Geographic_projection proj = *poly.projection;
      wo.to_file = [proj](const CGAL_QD::Point_2& p) { return proj.inverse(p); };
    }
    CGAL_QD::write_path(out_path, R.path, wo);
  }

  t = Clock::now();
  CGAL_QD::Polygon_meshing_options mo;
  mo.max_edge = in_opt.max_edge;
  mo.target_faces = in_opt.target_faces;
  CGAL_QD::Surface_mesh mesh;
  CGAL_QD::mesh_polygon_domain(poly, mesh, mo);
  timings["mesh_for_measures"] = seconds_since(t);
  t = Clock::now();
  const CGAL_QD::Coverage_measures m = CGAL_QD::measure_coverage(mesh, R.path, radius);
  timings["measure"] = seconds_since(t);

  if (!svg.empty()) {
    t = Clock::now();
    write_plan_svg(svg, poly, R.path, radius);
    timings["svg"] = seconds_since(t);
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
  j["visit_order"] = R.visit_order;
  j["path"] = {{"length", m.length}, {"points", R.path.size()}, {"turns", m.turns}, {"robots", R.path.robot_count()}};
  if (!out_path.empty()) j["path"]["file"] = out_path;
  j["measures"] = CGAL_QD::to_json(m);
  j["timings"] = timings;
  if (!report_file.empty()) {
    std::ofstream os(report_file);
    if (!os) throw CGAL_QD::invalid_argument("cannot write the report '" + report_file + "'");
    os << j.dump(2) << "\n";
    if (!os) throw CGAL_QD::invalid_argument("error while writing the report '" + report_file + "'");
  }

  std::cout << "boustrophedon: " << R.bcd_cell_count << " cells (" << R.trapezoid_count << " trapezoids), "
            << R.lane_count << " lanes, " << R.path.size() << " path points\n";
  if (R.unreachable_lanes > 0)
    std::cout << "warning: " << R.unreachable_lanes
              << " lane pieces cannot be reached while keeping the clearance; they are not on the path\n";
  CGAL_QD::write_measures_text(std::cout, m);
  if (!out_path.empty()) std::cerr << "wrote " << out_path << "\n";
  if (!svg.empty()) std::cerr << "wrote " << svg << "\n";
  return 0;
}

} // namespace cgal_qd_cli
