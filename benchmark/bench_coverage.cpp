// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// bench_coverage: coverage quality of the planned paths, printed as two
// Markdown tables on stdout (progress on stderr).
//
// Table 1 (the paper's Figure 12): on the three-hole donut (square 10x10),
// coverage % / overlap % for tool radius delta in {0.1, 0.2}, in step mode with
// eps = 4 delta, 2 delta, 1 delta (lanes every eps of transversal length in
// each cell) and in guaranteed mode (step = 0).
//
// Table 2 (QD vs BCD): on the donut and the four-hole domain, delta = 0.15, the
// QD planner in guaranteed mode against the boustrophedon decomposition (with
// its default perimeter pass): cells, path length, length ratio
// (length / (A / 2 delta)), turns, coverage %, overlap %, plan time (s). The
// time covers planning only (plan_coverage_path, or boustrophedon_coverage),
// not the decomposition (computed once per domain and timed separately on
// stderr) nor the measures.
//
// Usage: bench_coverage

#include <CGAL_QD/boustrophedon.h>
#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/coverage_path.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/synthetic_domains.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string pct_pair(const CGAL_QD::Coverage_measures& M) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f / %.2f", 100 * M.coverage_rate, 100 * M.overlap_rate);
  return buf;
}

struct Row {
  std::string domain, method;
  std::size_t cells;
  CGAL_QD::Coverage_measures M;
  double time;
};

} // namespace

int main() {
  // ---------------------------------------------------------------- Table 1
  const CGAL_QD::Polygon_domain donut = CGAL_QD::three_hole_donut();
  std::cerr << "meshing the donut...\n";
  const CGAL_QD::Surface_mesh donut_mesh = CGAL_QD::mesh_polygon_domain(donut);
  auto t0 = Clock::now();
  const auto donut_S = CGAL_QD::decompose_surface(donut_mesh);
  std::cerr << "donut: " << num_faces(donut_mesh) << " faces, decomposition "
            << seconds_since(t0) << " s, " << donut_S.cells.cells.size() << " cells\n";

  const std::vector<double> radii = {0.1, 0.2};
  const std::vector<double> factors = {4, 2, 1};  // eps = factor * delta; then guaranteed
  std::vector<std::vector<std::string>> t1(radii.size());
  for (std::size_t i = 0; i < radii.size(); ++i) {
    const double delta = radii[i];
    for (std::size_t j = 0; j <= factors.size(); ++j) {
      CGAL_QD::Coverage_options o;
      o.radius = delta;
      o.step = j < factors.size() ? factors[j] * delta : 0.0;
      std::cerr << "table 1: delta " << delta << " step " << o.step << "...\n";
      const CGAL_QD::Coverage_plan P = CGAL_QD::plan_coverage_path(donut_S, o);
      const auto M = CGAL_QD::measure_coverage(donut_mesh, P.path, delta);
      t1[i].push_back(pct_pair(M));
    }
  }

  std::cout << "## Coverage % / overlap % on the three-hole donut (paper, Fig. 12)\n\n"
            << "| delta | eps = 4 delta | eps = 2 delta | eps = delta | guaranteed |\n"
            << "|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < radii.size(); ++i) {
    std::cout << "| " << radii[i];
    for (const auto& c : t1[i]) std::cout << " | " << c;
    std::cout << " |\n";
  }
  std::cout << "\n";

  // ---------------------------------------------------------------- Table 2
  const double delta = 0.15;
  const CGAL_QD::Polygon_domain four = CGAL_QD::four_hole_domain();
  std::cerr << "meshing the four-hole domain...\n";
  const CGAL_QD::Surface_mesh four_mesh = CGAL_QD::mesh_polygon_domain(four);
  t0 = Clock::now();
  const auto four_S = CGAL_QD::decompose_surface(four_mesh);
  std::cerr << "four-hole: " << num_faces(four_mesh) << " faces, decomposition "
            << seconds_since(t0) << " s, " << four_S.cells.cells.size() << " cells\n";

  std::vector<Row> rows;
  auto run = [&](const std::string& name, const CGAL_QD::Polygon_domain& d, const CGAL_QD::Surface_mesh& m,
                 const CGAL_QD::Surface_decomposition<CGAL_QD::Surface_mesh>& S) {
    std::cerr << "table 2: " << name << " QD...\n";
    CGAL_QD::Coverage_options o;
    o.radius = delta;
    o.step = 0;
    auto t = Clock::now();
    const CGAL_QD::Coverage_plan P = CGAL_QD::plan_coverage_path(S, o);
    const double tq = seconds_since(t);
    rows.push_back({name, "QD (guaranteed)", S.cells.cells.size(), CGAL_QD::measure_coverage(m, P.path, delta), tq});

    std::cerr << "table 2: " << name << " BCD...\n";
    t = Clock::now();
    const auto B = CGAL_QD::boustrophedon_coverage(d.outer, d.holes, delta);
    const double tb = seconds_since(t);
    rows.push_back({name, "BCD (boustrophedon + perimeter)", B.bcd_cell_count,
                    CGAL_QD::measure_coverage(m, B.path, delta), tb});
  };
  run("three-hole donut", donut, donut_mesh, donut_S);
  run("four-hole domain", four, four_mesh, four_S);

  std::cout << "## QD vs BCD, delta = 0.15\n\n"
            << "| domain | method | cells | path length | length ratio | turns | coverage % | overlap % | plan time (s) |\n"
            << "|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "| %s | %s | %zu | %.1f | %.3f | %zu | %.2f | %.2f | %.3f |\n",
                  r.domain.c_str(), r.method.c_str(), r.cells, r.M.length, r.M.length_ratio, r.M.turns,
                  100 * r.M.coverage_rate, 100 * r.M.overlap_rate, r.time);
    std::cout << buf;
  }
  return 0;
}
