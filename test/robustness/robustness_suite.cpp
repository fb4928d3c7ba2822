// The robustness suite of issue 13: seeded random planar domains (1-12 holes: circles,
// convex polygons, thin rectangles, some nearly touching), decomposed and optionally
// planned; prints one row per case and a summary against theory: with an SPD C a
// domain with h >= 2 holes has zeros of total order 2h - 2 and 3h - 3 strip cells
// (h = 1: one ring or cylinder, no zero).
//
//   robustness_suite [FIRST [COUNT]] [--plan] [--faces N]
//
// Exit status 0 when every case ran without an exception and at least 98 % of them
// match theory; 1 otherwise. The quick slice run by CTest is in test_decomposition.cpp.
#include <CGAL_QD/coverage_path.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/point_coverage.h>
#include <CGAL_QD/synthetic_domains.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

int main(int argc, char** argv) {
  using namespace CGAL_QD;
  std::uint64_t first = 0, count = 200;
  bool plan = false;
  std::size_t faces = 20000;
  int positional = 0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--plan")) plan = true;
    else if (!std::strcmp(argv[i], "--faces") && i + 1 < argc) faces = std::strtoul(argv[++i], nullptr, 10);
    else if (positional++ == 0) first = std::strtoull(argv[i], nullptr, 10);
    else count = std::strtoull(argv[i], nullptr, 10);
  }
  std::printf("%6s %5s %9s %7s %9s %9s %8s %9s %7s %s\n", "seed", "holes", "size", "time_s", "zeros", "cells",
              "theory", "coverage", "missed", "outcome");
  std::size_t ran = 0, matched = 0, failed = 0;
  for (std::uint64_t seed = first; seed < first + count; ++seed) {
    const auto t0 = std::chrono::steady_clock::now();
    std::string outcome = "ok";
    int h = -1, order = -1;
    std::size_t cells = 0, strips = 0;
    double size = 0, coverage = -1;
    long missed = -1;
    bool theory = false;
    try {
      const Polygon_domain d = random_holed_domain(seed);
      h = int(d.holes.size());
      const auto box = CGAL::bbox_2(d.outer.begin(), d.outer.end());
      size = box.xmax() - box.xmin();
      Polygon_meshing_options mo;
      mo.target_faces = faces;
      const Surface_mesh m = mesh_polygon_domain(d, mo);
      const auto S = decompose_surface(m);
      order = S.zeros.total_order();
      cells = S.cells.cells.size();
      for (const Cell& c : S.cells.cells) strips += c.kind == Cell_kind::strip;
      theory = h >= 2 ? (order == 2 * h - 2 && strips == std::size_t(3 * h - 3) && cells == strips)
                      : (order == 0 && cells == 1);
      if (plan) {
        Coverage_options co;
        co.radius = 0.01 * std::hypot(box.xmax() - box.xmin(), box.ymax() - box.ymin());
        const Coverage_plan P = plan_coverage_path(S, co);
        const Point_coverage pc = check_point_coverage(m, P.path, co.radius);
        coverage = double(pc.covered) / double(std::max<std::size_t>(1, pc.points - pc.unreachable));
        missed = long(pc.uncovered_reachable);
      }
    } catch (const std::exception& e) {
      outcome = std::string("error: ") + e.what();
      ++failed;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++ran;
    matched += theory;
    if (outcome == "ok" && !theory) outcome = "differs from theory";
    char expected[32];
    std::snprintf(expected, sizeof expected, "%d/%d", h >= 2 ? 2 * h - 2 : 0, h >= 2 ? 3 * h - 3 : 1);
    std::printf("%6llu %5d %9.3g %7.2f %9d %9zu %8s %9.4f %7ld %s\n", (unsigned long long)seed, h, size, seconds, order,
                cells, expected, coverage, missed, outcome.c_str());
    std::fflush(stdout);
  }
  std::printf("\n%zu cases: %zu match theory (%.1f %%), %zu errors\n", ran, matched, 100.0 * double(matched) / double(ran),
              failed);
  return failed == 0 && double(matched) >= 0.98 * double(ran) ? 0 : 1;
}
