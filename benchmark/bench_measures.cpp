// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// bench_measures: what the measures cost against the decomposition, printed as a
// Markdown table on stdout (progress on stderr). Issue 11 asks for the default
// measures of `cgal_qd plan` to cost at most one decomposition at every size.
//
// Default: the three-hole donut meshed by mesh_polygon_domain with target_faces
// 20k, 80k, 320k (--faces to change), δ = 0.15: decompose_surface, then
// plan_coverage_path, then measure_coverage with the options `cgal_qd plan` reports
// (report_measure_options) and with the library defaults, the defaults evaluated
// per-sample (--compare: same counts, slower), and the exact point check
// (check_point_coverage, which `plan` only runs with --check). Columns: times (s),
// report measures / decompose, coverage, its stated error bound and overlap (%).
//
// `--input FILE --radius R --path CSV` measures a path file on a polygon domain
// (lon/lat projected as `cgal_qd` does) instead, e.g. a path written by
// `cgal_qd plan -o`, which saves planning when only the measures are of interest.
//
// Usage: bench_measures [--quick] [--faces 20000,80000] [--radius 0.15] [--compare] [--spacing S] [--depth D]
//        bench_measures --input F.wkt --radius R --path P.csv [--faces N] [--compare] ...
// (--spacing, --depth and --overlap-depth set Measure_options::sample_spacing,
// refine_depth and overlap_refine_depth.)

#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/coverage_path.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/path_io.h>
#include <CGAL_QD/point_coverage.h>
#include <CGAL_QD/polygon_domain.h>
#include <CGAL_QD/synthetic_domains.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Args {
  std::vector<std::size_t> faces = {20000, 80000, 320000};
  double radius = 0.15;
  std::string input, path;
  bool compare = false;
  CGAL_QD::Measure_options measure;  ///< --spacing, --depth
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (s == "--faces") {
      a.faces.clear();
      std::stringstream ss(value());
      for (std::string f; std::getline(ss, f, ',');) a.faces.push_back(std::stoul(f));
    } else if (s == "--radius") a.radius = std::stod(value());
    else if (s == "--input") a.input = value();
    else if (s == "--path") a.path = value();
    else if (s == "--compare") a.compare = true;
    else if (s == "--quick") a.faces = {20000};  // as bench_pipeline: the smallest size only
    else if (s == "--spacing") a.measure.sample_spacing = std::stod(value());
    else if (s == "--depth") a.measure.refine_depth = std::stoi(value());
    else if (s == "--overlap-depth") a.measure.overlap_refine_depth = std::stoi(value());
  }
  return a;
}

struct Row {
  std::string domain;
  std::size_t faces = 0, path_points = 0;
  double decompose = -1, plan = -1, report = 0, sweep = 0, per_sample = -1, check = 0;
  CGAL_QD::Coverage_measures R, M, old;
};

/// Times the measures `cgal_qd plan` reports (report_measure_options), the library
/// defaults (or --spacing/--depth), optionally per-sample, and the point check.
void measure(const CGAL_QD::Surface_mesh& mesh, const CGAL_QD::Coverage_path& path, double radius, const Args& a,
             Row& row) {
  row.faces = num_faces(mesh);
  row.path_points = path.points.size();
  auto t = Clock::now();
  row.R = CGAL_QD::measure_coverage(mesh, path, radius, CGAL_QD::report_measure_options(radius));
  row.report = seconds_since(t);
  t = Clock::now();
  row.M = CGAL_QD::measure_coverage(mesh, path, radius, a.measure);
  row.sweep = seconds_since(t);
  if (a.compare) {
    CGAL_QD::Measure_options o = a.measure;
    o.algorithm = CGAL_QD::Measure_algorithm::per_sample;
    t = Clock::now();
    row.old = CGAL_QD::measure_coverage(mesh, path, radius, o);
    row.per_sample = seconds_since(t);
  }
  t = Clock::now();
  CGAL_QD::check_point_coverage(mesh, path, radius);
  row.check = seconds_since(t);
}

void print_header() {
  std::printf("| domain | faces | path points | decompose | plan | report measures | report / decompose | "
              "coverage %% | bound %% | overlap %% | default measures | coverage %% | bound %% | overlap %% | "
              "per-sample | point check |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
}

/// One row, printed as soon as it is measured (the larger sizes take minutes).
void print(const Row& r) {
  auto opt = [](double v, const char* fmt = "%.3g") {
    char b[32];
    if (v < 0) return std::string("–");
    std::snprintf(b, sizeof b, fmt, v);
    return std::string(b);
  };
  auto rates = [](const CGAL_QD::Coverage_measures& m) {
    char b[96];
    std::snprintf(b, sizeof b, "%.4f | %.4f | %.3f", 100 * m.coverage_rate, 100 * m.coverage_error_bound / m.domain_area,
                  100 * m.overlap_rate);
    return std::string(b);
  };
  std::printf("| %s | %zu | %zu | %s | %s | %.3g | %s | %s | %.3g | %s | %s | %.3g |\n", r.domain.c_str(), r.faces,
              r.path_points, opt(r.decompose).c_str(), opt(r.plan).c_str(), r.report,
              r.decompose > 0 ? opt(r.report / r.decompose, "%.2f").c_str() : "–", rates(r.R).c_str(), r.sweep,
              rates(r.M).c_str(), opt(r.per_sample).c_str(), r.check);
  std::fflush(stdout);
}

Row donut_row(std::size_t target, const Args& a) {
  Row row;
  row.domain = "donut";
  CGAL_QD::Polygon_meshing_options mo;
  mo.target_faces = target;
  const CGAL_QD::Surface_mesh mesh = CGAL_QD::mesh_polygon_domain(CGAL_QD::three_hole_donut(), mo);
  std::cerr << "bench_measures: donut, " << num_faces(mesh) << " faces: decomposing\n";
  auto t = Clock::now();
  const auto S = CGAL_QD::decompose_surface(mesh);
  row.decompose = seconds_since(t);
  std::cerr << "bench_measures: planning\n";
  CGAL_QD::Coverage_options o;
  o.radius = a.radius;
  t = Clock::now();
  const CGAL_QD::Coverage_plan P = CGAL_QD::plan_coverage_path(S, o);
  row.plan = seconds_since(t);
  std::cerr << "bench_measures: measuring\n";
  measure(mesh, P.path, a.radius, a, row);
  return row;
}

Row file_row(const Args& a) {
  Row row;
  row.domain = a.input.substr(a.input.find_last_of('/') + 1);
  const CGAL_QD::Polygon_domain poly = CGAL_QD::read_polygon_domain(a.input);
  CGAL_QD::Polygon_meshing_options mo;
  mo.target_faces = a.faces.front();
  const CGAL_QD::Surface_mesh mesh = CGAL_QD::mesh_polygon_domain(poly, mo);
  CGAL_QD::Path_read_options ro;
  if (poly.projection) {
    const CGAL_QD::Geographic_projection proj = *poly.projection;
    ro.from_file = [proj](const CGAL_QD::Point_2& p) { return proj.forward(p); };
  }
  measure(mesh, CGAL_QD::read_path(a.path, ro), a.radius, a, row);
  return row;
}

} // namespace

int main(int argc, char** argv) {
  const Args a = parse(argc, argv);
  print_header();
  if (!a.input.empty()) print(file_row(a));
  else
    for (std::size_t f : a.faces) print(donut_row(f, a));
  return 0;
}
