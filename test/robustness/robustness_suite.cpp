// The robustness suite of issue 13: the cases of robustness_cases.h (seeded random
// planar domains with 1-12 holes: circles, convex polygons, thin rectangles, some
// nearly touching each other or the outer ring, some with vertex noise; and the
// shared meshes perturbed and shuffled), decomposed and optionally planned; prints
// one row per case and a summary against theory.
//
//   robustness_suite [FIRST [COUNT]] [--plan] [--tool-mesh] [--wkt DIR] [--faces N] [--data DIR] [--cpu-seconds S]
//
// --wkt DIR writes each case's input to DIR: a planar case's domain to case_<seed>.wkt,
// a mesh case's perturbed mesh to case_<seed>.off, and the tool radius to
// case_<seed>.radius (to replay it with `cgal_qd plan`). --tool-mesh meshes the planar domains for the tool, as `cgal_qd plan` does (the
// path planner's guarantee assumes edges of about radius/2 along the rings).
//
// Each case runs in a child process, so that a crash is a row of the table (the
// signal named) rather than the end of the suite, and a case that takes more than
// S (default 60) CPU seconds is stopped and counted as a hang (CPU time, not wall
// time: the machine is shared, and a loaded machine must not make hangs).
// Exit status 0 when no case crashed, hung or failed, no planned case missed a
// reachable point, and at least 98 % of them match theory; 1 otherwise.
#include "robustness_cases.h"

#include <CGAL_QD/coverage_path.h>
#include <CGAL_QD/point_coverage.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#ifndef CGAL_QD_TEST_DATA_DIR
#define CGAL_QD_TEST_DATA_DIR "test/data"
#endif

namespace {

// One line of the child's result, read back by the parent.
struct Row {
  int holes = -1, order = -1;
  unsigned long cells = 0;
  double size = 0, coverage = -1;
  long missed = -1;
  int theory = 0;
  char kind[32] = "";
  char expected[32] = "";
  char outcome[200] = "ok";
};

Row run_case(std::uint64_t seed, bool plan, bool tool_mesh, std::size_t faces, const std::string& data,
             const std::string& wkt_dir) {
  using namespace CGAL_QD;
  Row r;
  try {
    const CGAL_QD_robustness::Case c = CGAL_QD_robustness::make_case(seed, data, faces, tool_mesh);
    const std::string replay = wkt_dir + "/case_" + std::to_string(seed);
    if (!wkt_dir.empty() && !c.domain.outer.empty()) write_polygon_domain(c.domain, replay + ".wkt");
    else if (!wkt_dir.empty()) CGAL::IO::write_polygon_mesh(replay + ".off", c.mesh, CGAL::parameters::stream_precision(17));
    if (!wkt_dir.empty()) std::ofstream(replay + ".radius") << std::setprecision(17) << c.radius << "\n";
    std::snprintf(r.kind, sizeof r.kind, "%s", c.kind.c_str());
    std::snprintf(r.expected, sizeof r.expected, "%d/%zu", c.expected_order, c.expected_cells);
    r.holes = c.holes;
    r.size = c.size;
    const auto S = decompose_surface(c.mesh);
    r.order = S.zeros.total_order();
    r.cells = S.cells.cells.size();
    r.theory = CGAL_QD_robustness::matches_theory(c, S);
    std::size_t strips = 0;
    for (const Cell& cell : S.cells.cells) strips += cell.kind == Cell_kind::strip;
    if (!r.theory)
      std::snprintf(r.outcome, sizeof r.outcome, "differs from theory: %zu strips (%zu expected)", strips,
                    c.expected_strips);
    if (plan) {
      Coverage_options co;
      co.radius = c.radius;
      const Coverage_plan P = plan_coverage_path(S, co);
      const Point_coverage pc = check_point_coverage(c.mesh, P.path, co.radius);
      r.coverage = double(pc.covered) / double(std::max<std::size_t>(1, pc.points - pc.unreachable));
      r.missed = long(pc.uncovered_reachable);
    }
  } catch (const std::exception& e) {
    std::snprintf(r.outcome, sizeof r.outcome, "error: %s", e.what());
  }
  if (r.missed > 0 && !std::strcmp(r.outcome, "ok")) std::snprintf(r.outcome, sizeof r.outcome, "missed points");
  else if (r.missed > 0 && std::strncmp(r.outcome, "error", 5))
    std::snprintf(r.outcome + std::strlen(r.outcome), sizeof r.outcome - std::strlen(r.outcome), "; missed points");
  return r;
}

} // namespace

int main(int argc, char** argv) {
  std::uint64_t first = 0, count = 200;
  bool plan = false, tool_mesh = false;
  std::size_t faces = 20000;
  std::string data = CGAL_QD_TEST_DATA_DIR, wkt_dir;
  long cpu_seconds = 60;
  int positional = 0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--plan")) plan = true;
    else if (!std::strcmp(argv[i], "--tool-mesh")) tool_mesh = true;
    else if (!std::strcmp(argv[i], "--faces") && i + 1 < argc) faces = std::strtoul(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--data") && i + 1 < argc) data = argv[++i];
    else if (!std::strcmp(argv[i], "--wkt") && i + 1 < argc) wkt_dir = argv[++i];
    else if (!std::strcmp(argv[i], "--cpu-seconds") && i + 1 < argc) cpu_seconds = std::strtol(argv[++i], nullptr, 10);
    else if (positional++ == 0) first = std::strtoull(argv[i], nullptr, 10);
    else count = std::strtoull(argv[i], nullptr, 10);
  }
  std::printf("%6s %-20s %5s %9s %7s %6s %6s %8s %9s %7s %s\n", "seed", "kind", "holes", "size", "time_s", "zeros",
              "cells", "theory", "coverage", "missed", "outcome");
  std::fflush(stdout);
  std::size_t ran = 0, matched = 0, errors = 0, crashes = 0, hangs = 0, planned = 0, with_misses = 0;
  double slowest = 0;
  for (std::uint64_t seed = first; seed < first + count; ++seed) {
    const auto t0 = std::chrono::steady_clock::now();
    int fds[2];
    if (pipe(fds) != 0) { std::perror("pipe"); return 2; }
    const pid_t pid = fork();
    if (pid < 0) { std::perror("fork"); return 2; }
    if (pid == 0) {
      close(fds[0]);
      // The hang bound: SIGXCPU after the soft limit, SIGKILL a little later.
      struct rlimit lim = {rlim_t(cpu_seconds), rlim_t(cpu_seconds + 5)};
      setrlimit(RLIMIT_CPU, &lim);
      const Row r = run_case(seed, plan, tool_mesh, faces, data, wkt_dir);
      const ssize_t w = write(fds[1], &r, sizeof r);
      _exit(w == ssize_t(sizeof r) ? 0 : 3);
    }
    close(fds[1]);
    Row r;
    std::size_t got = 0;
    while (got < sizeof r) { // reads until the child ends (EOF) or has written its row
      const ssize_t n = read(fds[0], reinterpret_cast<char*>(&r) + got, sizeof r - got);
      if (n <= 0) break;
      got += std::size_t(n);
    }
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    slowest = std::max(slowest, seconds);
    if (got != sizeof r || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      r = Row{};
      const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
      if (sig == SIGXCPU || sig == SIGKILL) {
        std::snprintf(r.outcome, sizeof r.outcome, "HANG: more than %ld CPU seconds", cpu_seconds);
        ++hangs;
      } else {
        std::snprintf(r.outcome, sizeof r.outcome, "CRASH: %s", sig ? strsignal(sig) : "no result");
        ++crashes;
      }
    } else if (!std::strncmp(r.outcome, "error", 5)) {
      ++errors;
    }
    ++ran;
    matched += r.theory;
    if (r.missed >= 0) ++planned;
    with_misses += r.missed > 0;
    std::printf("%6llu %-20s %5d %9.3g %7.2f %6d %6lu %8s %9.4f %7ld %s\n", (unsigned long long)seed, r.kind, r.holes,
                r.size, seconds, r.order, r.cells, r.expected, r.coverage, r.missed, r.outcome);
    std::fflush(stdout);
  }
  std::printf("\n%zu cases: %zu match theory (%.1f %%), %zu errors, %zu crashes, %zu hangs; slowest %.1f s",
              ran, matched, 100.0 * double(matched) / double(std::max<std::size_t>(1, ran)), errors, crashes, hangs,
              slowest);
  if (plan) std::printf("; %zu planned, %zu with missed points", planned, with_misses);
  std::printf("\n");
  return errors == 0 && crashes == 0 && hangs == 0 && with_misses == 0 && double(matched) >= 0.98 * double(ran) ? 0
                                                                                                                : 1;
}
