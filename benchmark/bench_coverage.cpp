// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// bench_coverage: coverage quality of the planned paths, printed as Markdown
// tables on stdout (progress on stderr).
//
// Domains: the three-hole donut (square 10 x 10) and the four-hole domain
// (L-shape 12 x 10), meshed by mesh_polygon_domain with its default options
// (about 20k faces), and the terrain with three lakes (100 m x 80 m, lifted by
// terrain_three_lakes_height; terrain_with_three_lakes(20000)). The terrain is
// ten times larger, so its tool radii are ten times larger: delta in {1, 2}
// instead of {0.1, 0.2}, and 1.5 instead of 0.15; its meshes have about the same
// number of faces, so the ratio of delta to the edge length is the same too.
//
// Table 1 (the paper's Figure 12): per domain and tool radius delta, coverage %
// / overlap % in step mode with eps = 4 delta, 2 delta, 1 delta (lanes every eps
// of transversal length in each cell) and in guaranteed mode (step = 0), all with
// horizontal lanes (level sets of Im xi, the paper's); last column: guaranteed
// mode with the default Lane_direction::automatic.
//
// Table 2 (QD vs BCD): the QD planner in guaranteed mode (horizontal lanes, and
// the default automatic lane direction) against the boustrophedon decomposition
// (with its default perimeter pass) at delta = 0.15 (terrain: 1.5, QD only:
// boustrophedon_coverage takes planar polygons): cells, path length, length
// ratio (length / (A / 2 delta)), turns, coverage %, overlap %, the share of the
// path length on perimeter passes (QD: segments tagged perimeter; BCD, which tags
// its perimeter pass as lanes: the length the pass adds, against the same plan
// without it), the length where the tool disk leaves the domain, the point check
// (check_point_coverage: vertices and face centroids farther than delta (1 + 1 %)
// from the path although a disk inside the domain reaches them, and those no such
// disk reaches), plan time (s). The time covers planning only
// (plan_coverage_path, which in automatic mode plans twice, or
// boustrophedon_coverage), not the decomposition (computed once per domain and
// timed on stderr) nor the measures.
//
// Usage: bench_coverage   (arguments are ignored, so that benchmark/run_all.sh can
//                          pass bench_pipeline's arguments to every benchmark)

#include <CGAL_QD/boustrophedon.h>
#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/coverage_path.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/point_coverage.h>
#include <CGAL_QD/synthetic_domains.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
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

struct Domain {
  std::string name;
  std::optional<CGAL_QD::Polygon_domain> polygon;  // planar domains only (for BCD)
  CGAL_QD::Surface_mesh mesh;
  CGAL_QD::Surface_decomposition<CGAL_QD::Surface_mesh> S;
  std::vector<double> fig12_radii;
  double compare_radius;
};

struct Row {
  std::string domain, method;
  double delta;
  std::size_t cells;
  CGAL_QD::Coverage_measures M;
  CGAL_QD::Point_coverage P;
  double time;
  double perimeter_length;
};

void report_plan(const std::string& what, const CGAL_QD::Coverage_plan& P) {
  int extra = 0;
  for (const auto& c : P.cells) extra += c.extra_transversals;
  std::cerr << "  " << what << ": " << P.lanes << " lanes (" << P.lane_direction << "), " << extra << " extra transversals, "
            << P.warnings.size() << " warnings\n";
  for (const std::string& w : P.warnings) std::cerr << "  " << what << ": warning: " << w << "\n";
}

} // namespace

int main(int argc, char**) {
  if (argc > 1) std::cerr << "bench_coverage: arguments ignored\n";
  const auto t_all = Clock::now();

  std::vector<Domain> domains;
  auto add = [&](const std::string& name, std::optional<CGAL_QD::Polygon_domain> poly, CGAL_QD::Surface_mesh mesh,
                 std::vector<double> radii, double compare) {
    auto t0 = Clock::now();
    auto S = CGAL_QD::decompose_surface(mesh);
    std::cerr << name << ": " << num_faces(mesh) << " faces, decomposition " << seconds_since(t0) << " s, "
              << S.zeros.zeros.size() << " zeros, " << S.cells.cells.size() << " cells\n";
    domains.push_back({name, std::move(poly), std::move(mesh), std::move(S), std::move(radii), compare});
  };
  std::cerr << "meshing...\n";
  {
    const CGAL_QD::Polygon_domain d = CGAL_QD::three_hole_donut();
    add("three-hole donut", d, CGAL_QD::mesh_polygon_domain(d), {0.1, 0.2}, 0.15);
  }
  {
    const CGAL_QD::Polygon_domain d = CGAL_QD::four_hole_domain();
    add("four-hole domain", d, CGAL_QD::mesh_polygon_domain(d), {0.1, 0.2}, 0.15);
  }
  add("terrain, three lakes", std::nullopt, CGAL_QD::terrain_with_three_lakes(20000), {1.0, 2.0}, 1.5);

  // ---------------------------------------------------------------- Table 1
  // eps = factor * delta, then guaranteed (step 0), all with horizontal lanes (the
  // paper's); last, guaranteed with the default automatic lane direction.
  const std::vector<double> factors = {4, 2, 1, 0, 0};
  std::cout << "## Coverage % / overlap % over the density step eps (paper, Fig. 12)\n\n"
            << "| domain | delta | eps = 4 delta | eps = 2 delta | eps = delta | guaranteed "
               "| guaranteed, lanes auto (default) |\n"
            << "|---|---|---|---|---|---|---|\n";
  for (const Domain& D : domains)
    for (const double delta : D.fig12_radii) {
      std::cout << "| " << D.name << " | " << delta;
      for (std::size_t j = 0; j < factors.size(); ++j) {
        CGAL_QD::Coverage_options o;
        o.radius = delta;
        o.step = factors[j] * delta;
        o.lane_direction =
            j + 1 < factors.size() ? CGAL_QD::Lane_direction::horizontal : CGAL_QD::Lane_direction::automatic;
        std::cerr << "table 1: " << D.name << " delta " << delta << " step " << o.step
                  << (j + 1 < factors.size() ? " horizontal" : " auto") << "...\n";
        const CGAL_QD::Coverage_plan P = CGAL_QD::plan_coverage_path(D.S, o);
        report_plan(D.name, P);
        const auto M = CGAL_QD::measure_coverage(D.mesh, P.path, delta);
        std::cout << " | " << pct_pair(M);
      }
      std::cout << " |\n";
    }
  std::cout << "\n";
  std::cout.flush();

  // ---------------------------------------------------------------- Table 2
  std::vector<Row> rows;
  for (const Domain& D : domains) {
    const double delta = D.compare_radius;
    for (const bool automatic : {false, true}) {
      std::cerr << "table 2: " << D.name << " QD" << (automatic ? " auto" : " horizontal") << "...\n";
      CGAL_QD::Coverage_options o;
      o.radius = delta;
      o.step = 0;
      o.lane_direction = automatic ? CGAL_QD::Lane_direction::automatic : CGAL_QD::Lane_direction::horizontal;
      auto t = Clock::now();
      const CGAL_QD::Coverage_plan P = CGAL_QD::plan_coverage_path(D.S, o);
      const double tq = seconds_since(t);
      report_plan(D.name, P);
      rows.push_back({D.name, automatic ? "QD, lanes auto (default): " + P.lane_direction : "QD, horizontal lanes",
                      delta, D.S.cells.cells.size(), CGAL_QD::measure_coverage(D.mesh, P.path, delta),
                      CGAL_QD::check_point_coverage(D.mesh, P.path, delta), tq, -1});
      rows.back().perimeter_length = rows.back().M.length_perimeter;
    }

    if (!D.polygon) continue;
    std::cerr << "table 2: " << D.name << " BCD...\n";
    auto t = Clock::now();
    const auto B = CGAL_QD::boustrophedon_coverage(D.polygon->outer, D.polygon->holes, delta);
    const double tb = seconds_since(t);
    if (B.unreachable_lanes > 0) std::cerr << "  BCD: " << B.unreachable_lanes << " unreachable lane pieces\n";
    rows.push_back({D.name, "BCD (boustrophedon + perimeter)", delta, B.bcd_cell_count,
                    CGAL_QD::measure_coverage(D.mesh, B.path, delta),
                    CGAL_QD::check_point_coverage(D.mesh, B.path, delta), tb, -1});
    // boustrophedon_coverage tags its perimeter pass as lanes (and the transfers
    // between its loops as transfers), so its share is the length it adds: the
    // difference with the same plan without the pass.
    CGAL_QD::Boustrophedon_options bo;
    bo.perimeter_pass = false;
    const auto B0 = CGAL_QD::boustrophedon_coverage(D.polygon->outer, D.polygon->holes, delta, bo);
    rows.back().perimeter_length = rows.back().M.length - B0.path.length();
  }

  std::cout << "## QD vs BCD (QD in guaranteed mode; delta = 0.15, terrain 1.5)\n\n"
            << "| domain | method | delta | cells | path length | length ratio | turns | coverage % | overlap % "
               "| perimeter % of length | tool outside (length) | points missed / unreachable (of N) "
               "| plan time (s) |\n"
            << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    char buf[768];
    std::snprintf(buf, sizeof buf,
                  "| %s | %s | %g | %zu | %.1f | %.3f | %zu | %.2f | %.2f | %.1f | %.3g | %zu / %zu (of %zu) | %.3f |\n",
                  r.domain.c_str(), r.method.c_str(), r.delta, r.cells, r.M.length, r.M.length_ratio, r.M.turns,
                  100 * r.M.coverage_rate, 100 * r.M.overlap_rate,
                  r.M.length > 0 ? 100 * r.perimeter_length / r.M.length : 0.0, r.M.length_tool_outside,
                  r.P.uncovered_reachable, r.P.unreachable, r.P.points, r.time);
    std::cout << buf;
    if (!r.P.missed.empty()) {
      const auto& p = r.P.missed.front();
      std::cerr << r.domain << " " << r.method << ": first missed point (" << p.x() << ", " << p.y() << ", "
                << p.z() << "), worst reachable gap " << r.P.worst_reachable_gap << "\n";
    }
  }
  for (const Domain& D : domains)
    if (!D.polygon)
      std::cout << "| " << D.name << " | BCD: not run (planar polygons only) | – | – | – | – | – | – | – | – | – | – | – |\n";
  std::cout << "\n";
  std::cerr << "bench_coverage: " << seconds_since(t_all) << " s\n";
  return 0;
}
