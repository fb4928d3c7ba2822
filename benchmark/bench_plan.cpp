// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// bench_plan: every stage of `cgal_qd plan`, from 20k to 1M faces, printed as
// Markdown tables on stdout (progress on stderr). Issue 11 asks for the path stage
// to cost at most 3 decompositions, the default measures at most one, the total to
// grow no faster than faces^1.2 from 80k to 1M, and a plan of a square-kilometre
// field in under 30 s and 2 GB.
//
// Domains:
//   donut  the paper's three-hole donut (three_hole_donut(96)), tool radius
//          δ = 0.15 as in the README's example; meshed uniformly by
//          mesh_polygon_domain with target_faces = the size (no hole is small
//          enough to be an island);
//   field  square_kilometre_field() (metres, 20 obstacles, all of them islands
//          under the CLI's default island size), δ = 1.5 m; graded meshes: edges
//          of s/2 within 2s of the boundary and of the islands, growing at half
//          the distance up to 6s inside (Polygon_meshing_options::tool_radius = s,
//          max_edge = 6s), s interpolated per size (log-log) between meshes
//          at s = 32, 8, 2, 1 m made first (the actual face count is printed).
// The size "cli" meshes as `cgal_qd plan FILE --radius δ` does by default (tool
// radius δ, target_faces 20000): for the field that is the plan the issue's
// "< 30 s, < 2 GB" target is about.
//
// Per case, as `cgal_qd plan` (src/plan_command.cpp) does: split_islands (a tenth
// of the outer diameter), mesh the domain with the islands meshed through (the
// decomposed mesh) and, if there are islands, the domain with its holes (the
// measured mesh); decompose_surface; plan_coverage_path with Coverage_options{δ,
// islands} (lanes auto: the path is planned twice, see coverage_path.h); the
// default report measures, measure_coverage(..., report_measure_options(δ)). The
// plan exposes no per-stage timings, so the path stage is one number. Columns:
// seconds per stage, total (their sum), path / decompose, measures / decompose, and
// the peak RSS of the case (wait4 ru_maxrss of its child process). A second table
// has the counts (islands, zeros, cells, lanes, path points, coverage), a third the
// exponents log(t2/t1)/log(f2/f1) between consecutive sizes of a domain, a fourth
// decompose_surface's own stages.
//
// Each case runs in a forked child process that streams its results to the parent
// as each stage ends; with --timeout S the parent kills a child after S seconds
// and the table says "timeout" for the stage that was running (the stages before
// it keep their times). --no-fork runs everything in this process (no timeout,
// cumulative peak memory).
//
// Usage: bench_plan [--sizes a,b,...|cli] [--domain donut|field|all] [--quick]
//                   [--no-fork] [--timeout S] [--max-faces N]

#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/coverage_path.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/default_types.h>
#include <CGAL_QD/islands.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/synthetic_domains.h>

#include "bench_common.h"

#include <malloc.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

// the tables' number formats, shared with the other benchmark
using bench::fmt;
using bench::fmt_fixed;

constexpr std::size_t cli_size = 0; // the size "cli": the mesh of `cgal_qd plan`
constexpr double field_interior_ratio = 6; // field meshes: interior edge = 6 s, boundary edge s / 2

std::string size_label(std::size_t target) { return target == cli_size ? "cli" : std::to_string(target); }

double tool_radius_of(const std::string& domain) { return domain == "donut" ? 0.15 : 1.5; }

CGAL_QD::Polygon_domain domain_of(const std::string& domain) {
  return domain == "donut" ? CGAL_QD::three_hole_donut(96) : CGAL_QD::square_kilometre_field();
}

// The stages in the order they run; the child announces each ("begin NAME") and
// reports its time ("t NAME seconds") when it ends.
const char* const stage_names[] = {"mesh", "decompose", "path", "measures"};

struct Result {
  std::string domain;
  std::size_t target = 0;
  double scale = -1; ///< field: the mesh size parameter s; -1: none (uniform mesh)
  std::map<std::string, double> t; ///< stage -> seconds
  std::map<std::string, double> n; ///< counts and measures
  std::vector<std::pair<std::string, double>> decompose_stages;
  std::string running;  ///< the stage announced last
  bool timed_out = false;
  double peak_mb = -1;
  std::string error;

  double time(const std::string& s) const {
    auto it = t.find(s);
    return it == t.end() ? -1 : it->second;
  }
  double count(const std::string& s) const {
    auto it = n.find(s);
    return it == n.end() ? -1 : it->second;
  }
  bool complete() const {
    for (const char* s : stage_names)
      if (time(s) < 0) return false;
    return true;
  }
  double total() const {
    if (!complete()) return -1;
    double sum = 0;
    for (const char* s : stage_names) sum += time(s);
    return sum;
  }
};

// ------------------------------------------------------------------ streaming

// The child writes lines "key ..." to `out` (a pipe, or nothing with --no-fork),
// flushed at once, so that a killed child leaves what it had finished.
struct Reporter {
  int fd = -1;
  Result* local = nullptr; // --no-fork: filled directly
  void line(const std::string& text) {
    if (fd >= 0) bench::write_all(fd, text + "\n");
  }
  template <class T> void value(const std::string& key, T v) {
    std::ostringstream s;
    s << std::setprecision(17) << v;
    line("n " + key + " " + s.str());
    if (local) local->n[key] = double(v);
  }
  void begin(Result& r, const std::string& stage) {
    std::cerr << "[bench_plan] " << r.domain << " " << size_label(r.target) << ": " << stage << std::endl;
    line("begin " + stage);
    if (local) local->running = stage;
  }
  void end(const std::string& stage, double seconds) {
    std::ostringstream s;
    s << std::setprecision(17) << seconds;
    line("t " + stage + " " + s.str());
    if (local) local->t[stage] = seconds;
  }
};

// ------------------------------------------------------------------ field mesh size

// The face count of the decomposed field (islands meshed through) at a few scales s,
// interpolated (and beyond them extrapolated) linearly in log s / log faces. A
// model faces ≈ a/s² + b/s does not fit: the small rings (1.5 m poles) are refined
// below any coarse s, which adds a nearly constant count.
struct Size_fit {
  std::vector<std::pair<double, double>> points; ///< (log faces, log s), faces increasing
  double scale_for(double faces) const {
    if (points.size() < 2) return 1;
    const double lf = std::log(faces);
    std::size_t k = 0;
    while (k + 2 < points.size() && lf > points[k + 1].first) ++k;
    const auto &p = points[k], &q = points[k + 1];
    return std::exp(p.second + (lf - p.first) * (q.second - p.second) / (q.first - p.first));
  }
};

CGAL_QD::Polygon_meshing_options field_mesh_options(double s, const CGAL_QD::Island_split& split, bool with_islands) {
  CGAL_QD::Polygon_meshing_options mo;
  mo.tool_radius = s;
  mo.max_edge = field_interior_ratio * s;
  if (with_islands) mo.constraint_rings = split.islands;
  return mo;
}

Size_fit fit_field_sizes() {
  const CGAL_QD::Polygon_domain field = CGAL_QD::square_kilometre_field();
  const CGAL_QD::Island_split split = CGAL_QD::split_islands(field, 0.1 * CGAL_QD::outer_diameter(field));
  Size_fit fit;
  std::cerr << "[bench_plan] field mesh sizes:";
  for (double s : {32.0, 8.0, 2.0, 1.0}) {
    const double f = double(num_faces(CGAL_QD::mesh_polygon_domain(split.domain, field_mesh_options(s, split, true))));
    fit.points.emplace_back(std::log(f), std::log(s));
    std::cerr << " s = " << s << ": " << f << " faces;";
  }
  std::cerr << std::endl;
  std::sort(fit.points.begin(), fit.points.end());
  malloc_trim(0); // give the calibration meshes back before the children are forked
  return fit;
}

// ------------------------------------------------------------------ one case

void run_case(const std::string& domain, std::size_t target, const Size_fit& fit, Reporter& rep, Result& r) {
  const double delta = tool_radius_of(domain);
  const CGAL_QD::Polygon_domain poly = domain_of(domain);
  r.domain = domain;
  r.target = target;

  rep.begin(r, "mesh");
  auto t0 = bench::Clock::now();
  // as cgal_qd plan: small holes become islands, meshed through for the decomposition
  const CGAL_QD::Island_split split = CGAL_QD::split_islands(poly, 0.1 * CGAL_QD::outer_diameter(poly));
  const bool has_islands = !split.islands.empty();
  CGAL_QD::Polygon_meshing_options with_holes, through;
  if (target == cli_size) {
    with_holes.tool_radius = delta; // target_faces 20000, as Input_options
  } else if (domain == "field") {
    r.scale = fit.scale_for(double(target));
    with_holes = field_mesh_options(r.scale, split, false);
  } else {
    with_holes.target_faces = target;
  }
  through = with_holes;
  through.constraint_rings = split.islands;
  CGAL_QD::Surface_mesh measured = CGAL_QD::mesh_polygon_domain(poly, with_holes);
  CGAL_QD::Surface_mesh filled;
  if (has_islands) filled = CGAL_QD::mesh_polygon_domain(split.domain, through);
  const CGAL_QD::Surface_mesh& decomposed = has_islands ? filled : measured;
  rep.end("mesh", bench::seconds_since(t0));
  rep.value("faces", num_faces(decomposed));
  rep.value("vertices", num_vertices(decomposed));
  rep.value("measured_faces", num_faces(measured));
  rep.value("islands", split.islands.size());
  rep.value("holes", split.domain.holes.size());
  if (r.scale > 0) rep.value("scale", r.scale);
  std::cerr << "[bench_plan]   " << num_faces(decomposed) << " faces decomposed, " << num_faces(measured)
            << " measured" << std::endl;

  rep.begin(r, "decompose");
  CGAL_QD::Decomposition_options dopt;
  t0 = bench::Clock::now();
  const auto S = CGAL_QD::decompose_surface(decomposed, dopt);
  rep.end("decompose", bench::seconds_since(t0));
  rep.value("zeros", S.zeros.zeros.size());
  rep.value("cells", S.cells.cells.size());
  for (const auto& st : S.timings) {
    std::ostringstream s;
    s << std::setprecision(17) << "d " << st.second << " " << st.first;
    rep.line(s.str());
    if (rep.local) rep.local->decompose_stages.push_back(st);
  }
  rep.value("peak_after_decompose_mb", bench::peak_rss_mb());

  rep.begin(r, "path");
  CGAL_QD::Coverage_options copt;
  copt.radius = delta;
  copt.islands = split.islands;
  t0 = bench::Clock::now();
  const CGAL_QD::Coverage_plan plan = CGAL_QD::plan_coverage_path(S, copt);
  rep.end("path", bench::seconds_since(t0));
  rep.value("lanes", plan.lanes);
  rep.value("path_points", plan.path.points.size());
  rep.value("warnings", plan.warnings.size());
  rep.value("peak_after_path_mb", bench::peak_rss_mb());

  rep.begin(r, "measures");
  t0 = bench::Clock::now();
  const CGAL_QD::Coverage_measures M =
      CGAL_QD::measure_coverage(measured, plan.path, delta, CGAL_QD::report_measure_options(delta));
  rep.end("measures", bench::seconds_since(t0));
  rep.value("length_ratio", M.length_ratio);
  rep.value("coverage", 100 * M.coverage_rate);
  rep.value("bound", 100 * M.coverage_error_bound / M.domain_area);
  rep.value("overlap", 100 * M.overlap_rate);
  rep.value("sample_cap", M.sample_cap_reached ? 1 : 0);
  rep.value("peak_mb", bench::peak_rss_mb());
  rep.line("done");
}

void parse_line(const std::string& line, Result& r) {
  std::istringstream l(line);
  std::string key;
  l >> key;
  if (key == "begin") l >> r.running;
  else if (key == "t") {
    std::string stage;
    double s = -1;
    l >> stage >> s;
    r.t[stage] = s;
  } else if (key == "n") {
    std::string name;
    double v = -1;
    l >> name >> v;
    r.n[name] = v;
    if (name == "scale") r.scale = v;
  } else if (key == "d") {
    double s = -1;
    std::string name;
    l >> s >> name;
    r.decompose_stages.emplace_back(name, s);
  } else if (key == "error") {
    std::getline(l >> std::ws, r.error);
  } else if (key == "done") {
    r.running.clear();
  }
}

Result run_in_process(const std::string& domain, std::size_t target, const Size_fit& fit) {
  Result r;
  Reporter rep;
  rep.local = &r;
  try {
    run_case(domain, target, fit, rep, r);
    r.running.clear();
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  r.peak_mb = bench::peak_rss_mb();
  return r;
}

Result run_forked(const std::string& domain, std::size_t target, const Size_fit& fit, double timeout) {
  Result r;
  r.domain = domain;
  r.target = target;
  const bench::Child child = bench::fork_child([&](int fd) {
    Reporter rep;
    rep.fd = fd;
    Result mine;
    try {
      run_case(domain, target, fit, rep, mine);
    } catch (const std::exception& e) {
      std::string m = e.what();
      std::replace(m.begin(), m.end(), '\n', ' ');
      rep.line("error " + m);
    }
  });
  if (child.pid < 0) return run_in_process(domain, target, fit);
  const auto start = bench::Clock::now();
  std::string buffer;
  for (;;) {
    int wait_ms = -1;
    if (timeout > 0) {
      const double left = timeout - bench::seconds_since(start);
      if (left <= 0) {
        kill(child.pid, SIGKILL);
        r.timed_out = true;
        std::cerr << "[bench_plan] " << domain << " " << size_label(target) << ": timeout after " << timeout
                  << " s, child killed" << std::endl;
        break;
      }
      wait_ms = int(std::min(left * 1000 + 1, 3.6e6));
    }
    pollfd p{child.fd, POLLIN, 0};
    const int ready = poll(&p, 1, wait_ms);
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) continue; // the deadline check above ends it
    if (bench::read_some(child.fd, buffer) <= 0) break; // end of file: the child is done (or died)
  }
  // whatever the killed child had written is still in the pipe
  bench::read_all(child.fd, buffer);
  close(child.fd);
  int status = 0;
  rusage ru{};
  wait4(child.pid, &status, 0, &ru);
  r.peak_mb = bench::maxrss_mb(ru);
  std::istringstream in(buffer);
  for (std::string line; std::getline(in, line);) parse_line(line, r);
  if (!r.timed_out && r.error.empty()) r.error = bench::child_failure(status);
  if (!r.timed_out && r.error.empty() && !r.running.empty()) r.error = "child ended during " + r.running;
  return r;
}

// ------------------------------------------------------------------ tables

std::string count(double x) { return x < 0 ? "–" : std::to_string(static_cast<long long>(std::llround(x))); }

// A stage's cell: its time, "timeout" for the stage the child was killed in,
// "failed" for the one that threw, "–" for those that did not run.
std::string stage_cell(const Result& r, const std::string& s) {
  if (r.time(s) >= 0) return fmt(r.time(s));
  if (r.running == s) return r.timed_out ? "**timeout**" : "failed";
  return "–";
}

std::string total_cell(const Result& r, double timeout) {
  if (r.complete()) return fmt(r.total());
  if (r.timed_out) return "> " + fmt(timeout);
  return "–";
}

// A stage the child was killed in ran at least the timeout minus the stages before it.
double killed_stage_lower_bound(const Result& r, const std::string& s, double timeout) {
  double t = timeout;
  for (const char* s2 : stage_names) {
    if (s2 == s) break;
    t -= std::max(0.0, r.time(s2));
  }
  return t;
}

std::string ratio(const Result& r, const std::string& num, double timeout) {
  const double a = r.time(num), d = r.time("decompose");
  if (!(d > 0)) return "–";
  if (a >= 0) return fmt_fixed(a / d, 2);
  if (r.timed_out && r.running == num) return "> " + fmt_fixed(killed_stage_lower_bound(r, num, timeout) / d, 1);
  return "–";
}

void print_tables(const std::vector<Result>& results, double timeout) {
  std::cout << "### Stage times (seconds, wall clock)\n\n"
            << "| domain | δ | size | faces | vertices | mesh | decompose_surface | path stage | measures | total "
               "| path / decompose | measures / decompose | peak RSS (MB) |\n"
            << "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Result& r : results) {
    std::cout << "| " << r.domain << " | " << tool_radius_of(r.domain) << " | " << size_label(r.target) << " | "
              << count(r.count("faces")) << " | " << count(r.count("vertices")) << " | " << stage_cell(r, "mesh")
              << " | " << stage_cell(r, "decompose") << " | " << stage_cell(r, "path") << " | "
              << stage_cell(r, "measures") << " | " << total_cell(r, timeout) << " | " << ratio(r, "path", timeout)
              << " | " << ratio(r, "measures", timeout) << " | " << fmt_fixed(r.peak_mb, 0) << " |\n";
  }
  std::cout << "\n";

  std::cout << "### Meshes, plans and measures\n\n"
            << "| domain | size | mesh | faces decomposed | faces measured | islands | holes | zeros | cells | lanes "
               "| path points | warnings | length ratio | coverage % | bound % | overlap % | RSS after decompose / "
               "path (MB) |\n"
            << "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Result& r : results) {
    std::string mesh;
    if (r.target == cli_size) mesh = "tool-graded, δ/2 at rings, target 20000 inside (cgal_qd plan)";
    else if (r.scale > 0)
      mesh = "graded, " + fmt(r.scale / 2) + " at rings, " + fmt(field_interior_ratio * r.scale) + " inside";
    else mesh = "uniform, target_faces " + std::to_string(r.target);
    std::string cov = fmt_fixed(r.count("coverage"), 4);
    if (r.count("sample_cap") > 0) cov += " (sample cap)";
    std::cout << "| " << r.domain << " | " << size_label(r.target) << " | " << mesh << " | " << count(r.count("faces"))
              << " | " << count(r.count("measured_faces")) << " | " << count(r.count("islands")) << " | "
              << count(r.count("holes")) << " | " << count(r.count("zeros")) << " | " << count(r.count("cells"))
              << " | " << count(r.count("lanes")) << " | " << count(r.count("path_points")) << " | "
              << count(r.count("warnings")) << " | " << fmt_fixed(r.count("length_ratio"), 3) << " | " << cov
              << " | " << fmt_fixed(r.count("bound"), 3) << " | " << fmt_fixed(r.count("overlap"), 2) << " | "
              << fmt_fixed(r.count("peak_after_decompose_mb"), 0) << " / " << fmt_fixed(r.count("peak_after_path_mb"), 0)
              << " |\n";
  }
  std::cout << "\n";

  // Growth exponents between consecutive numeric sizes of a domain (by face count).
  std::cout << "### Growth exponents log(t2/t1) / log(f2/f1) between consecutive sizes\n\n"
            << "| domain | faces from | faces to | mesh | decompose_surface | path stage | measures | total |\n"
            << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  std::vector<std::string> domains;
  for (const Result& r : results)
    if (std::find(domains.begin(), domains.end(), r.domain) == domains.end()) domains.push_back(r.domain);
  for (const std::string& d : domains) {
    std::vector<const Result*> rows;
    for (const Result& r : results)
      if (r.domain == d && r.target != cli_size && r.count("faces") > 0) rows.push_back(&r);
    std::sort(rows.begin(), rows.end(), [](const Result* a, const Result* b) { return a->count("faces") < b->count("faces"); });
    for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
      const Result &a = *rows[k], &b = *rows[k + 1];
      const double lf = std::log(b.count("faces") / a.count("faces"));
      auto e = [&](double t1, double t2, bool lower_bound) -> std::string {
        if (!(t1 > 0) || lf == 0) return "–";
        if (lower_bound) return "> " + fmt_fixed(std::log(t2 / t1) / lf, 2);
        if (!(t2 > 0)) return "–";
        std::ostringstream s;
        s << std::fixed << std::setprecision(2) << std::log(t2 / t1) / lf;
        return s.str();
      };
      std::cout << "| " << d << " | " << count(a.count("faces")) << " | " << count(b.count("faces")) << " |";
      for (const char* s : stage_names) {
        const bool killed_here = b.timed_out && b.running == s;
        // a stage killed at the timeout ran at least (timeout - earlier stages)
        const double t2 = killed_here ? killed_stage_lower_bound(b, s, timeout) : b.time(s);
        std::cout << " " << e(a.time(s), t2, killed_here) << " |";
      }
      const bool total_bound = b.timed_out && a.complete();
      std::cout << " " << e(a.total(), total_bound ? timeout : b.total(), total_bound) << " |\n";
    }
  }
  std::cout << "\n";

  // decompose_surface's own stages, for the cases that got that far
  std::vector<bench::Stage_row> stage_rows;
  for (const Result& r : results)
    if (!r.decompose_stages.empty())
      stage_rows.push_back({r.domain, count(r.count("faces")), &r.decompose_stages, r.time("decompose")});
  bench::print_decompose_stages(stage_rows);

  std::vector<std::string> problems;
  for (const Result& r : results) {
    std::string what;
    if (!r.error.empty()) what = "error" + (r.running.empty() ? std::string() : " in " + r.running) + ": " + r.error;
    else if (r.timed_out) what = "timeout after " + fmt(timeout) + " s in " + r.running;
    if (!what.empty()) problems.push_back(r.domain + " " + size_label(r.target) + ": " + what);
  }
  bench::print_problems(problems);
  std::cout.flush();
}

[[noreturn]] void usage(const char* argv0, int code) {
  bench::print_usage(argv0, code, R"( [--sizes a,b,...] [--domain donut|field|all] [--quick] [--no-fork] [--timeout S]
  --sizes LIST   comma-separated target face counts, and/or cli (the mesh of cgal_qd plan)
                 (default 20000,80000,320000,1000000,cli)
  --domain D     donut (three-hole donut, delta 0.15), field (square_kilometre_field, delta 1.5 m) or
                 all (default)
  --quick        sizes 20000,80000 only
  --no-fork      run every case in this process (no timeout; the peak RSS is then cumulative)
  --timeout S    kill a case after S seconds and print timeout for its running stage (default: none)
  --max-faces N  drop the sizes above N (benchmark/run_all.sh passes bench_pipeline's options on;
                 --repeat and --segments are ignored)
)");
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes = {20000, 80000, 320000, 1000000, cli_size};
  std::string domain = "all";
  bool use_fork = true;
  double timeout = 0;
  std::size_t max_faces = 0; // 0: no bound
  bench::parse_options(argc, argv, usage, [&](const std::string& a, auto& next) {
    if (a == "--quick") sizes = {20000, 80000};
    else if (a == "--domain") domain = next();
    else if (a == "--no-fork") use_fork = false;
    else if (a == "--timeout") timeout = std::stod(next());
    else if (a == "--max-faces") max_faces = std::stoull(next()); // as bench_pipeline (benchmark/run_all.sh)
    else if (a == "--repeat" || a == "--segments") {
      next(); // bench_pipeline's, passed on by benchmark/run_all.sh: one run, 96-gon holes here
      std::cerr << "[bench_plan] ignoring " << a << std::endl;
    } else if (a == "--sizes") {
      sizes.clear();
      for (const std::string& item : bench::split_list(next())) {
        if (item == "cli") {
          sizes.push_back(cli_size);
          continue;
        }
        const std::size_t v = std::stoull(item);
        if (v == 0) usage(argv[0], 2);
        sizes.push_back(v);
      }
    } else return false;
    return true;
  });
  const std::vector<std::string> domains = bench::selected_domains(domain, {"donut", "field"});
  if (domains.empty()) usage(argv[0], 2);
  if (!(timeout >= 0)) usage(argv[0], 2);
  if (max_faces > 0)
    sizes.erase(std::remove_if(sizes.begin(), sizes.end(), [&](std::size_t n) { return n != cli_size && n > max_faces; }),
                sizes.end());

  Size_fit fit;
  if (std::find(domains.begin(), domains.end(), "field") != domains.end()) fit = fit_field_sizes();

  std::vector<Result> results;
  for (const std::string& d : domains)
    for (std::size_t n : sizes) {
      results.push_back(use_fork ? run_forked(d, n, fit, timeout) : run_in_process(d, n, fit));
      const Result& r = results.back();
      std::cerr << "[bench_plan] " << d << " " << size_label(n) << ": "
                << (r.complete() ? "total " + fmt(r.total()) + " s" : r.timed_out ? std::string("timeout") : "failed")
                << ", peak " << fmt_fixed(r.peak_mb, 0) << " MB" << std::endl;
    }
  print_tables(results, timeout);
  return bench::exit_status(results);
}
