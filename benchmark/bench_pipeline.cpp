// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// bench_pipeline: wall-clock times of the pipeline's stages on the paper's
// three-hole donut (planar) and on the terrain with three lakes (3D), at about
// 10k, 100k and 1M faces, printed as Markdown tables on stdout (progress on
// stderr).
//
// Per domain and size it times
//   1. mesh generation (mesh_polygon_domain / terrain_with_three_lakes),
//   2. internal::index_mesh (the flat arrays every numerical stage runs on),
//   3. cotangent_weights(A), and the Dirichlet_solver constructor (assembly of
//      the Dirichlet Laplacian on the free vertices + sparse LDLt factorization),
//   4. one Dirichlet solve (u = 1 on one hole, 0 on the other boundary loops),
//   5. decompose_surface(tm), with its per-stage timings,
// and reports the ratio decompose_surface / (factorization + one solve), the
// peak resident memory (getrusage ru_maxrss) and the zero and cell counts
// (expected 4 and 6 for both domains: three holes, SPD coefficient matrix).
//
// Each (domain, size) runs in a child process (fork) so that the peak memory is
// that of the case alone; --no-fork runs everything in this process (the peak is
// then cumulative).
//
// Usage: bench_pipeline [--max-faces N] [--quick] [--sizes a,b,c]
//                       [--domain donut|terrain|all] [--segments K] [--no-fork]
//                       [--repeat R]

#include <CGAL_QD/cotangent_laplacian.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/default_types.h>
#include <CGAL_QD/internal/boundary_loops.h>
#include <CGAL_QD/internal/mesh_arrays.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/synthetic_domains.h>

#include "bench_common.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

// the tables' number formats, shared with the other benchmark
using bench::fmt;
using bench::fmt_fixed;

struct Result {
  std::string domain;
  std::size_t target = 0;
  std::size_t faces = 0, vertices = 0, border_vertices = 0;
  double t_mesh = -1, t_index = -1, t_weights = -1, t_factor = -1, t_solve = -1, t_decompose = -1;
  std::size_t zeros = 0, cells = 0;
  double peak_mb = 0;
  std::vector<std::pair<std::string, double>> stages;
  std::string error; // empty if everything ran

  double ratio() const {
    const double d = t_factor + t_solve;
    return (t_decompose > 0 && d > 0) ? t_decompose / d : -1;
  }
};

// ------------------------------------------------------------------ one case

void progress(const Result& r, const std::string& what) {
  std::cerr << "[bench] " << r.domain << " " << r.target << ": " << what << std::endl;
}

CGAL_QD::Surface_mesh make_mesh(const std::string& domain, std::size_t target, std::size_t segments) {
  if (domain == "donut") {
    CGAL_QD::Polygon_meshing_options opts;
    opts.target_faces = target;
    return CGAL_QD::mesh_polygon_domain(CGAL_QD::three_hole_donut(segments), opts);
  }
  return CGAL_QD::terrain_with_three_lakes(target);
}

Result run_case(const std::string& domain, std::size_t target, std::size_t segments) {
  Result r;
  r.domain = domain;
  r.target = target;
  try {
    progress(r, "meshing");
    auto t0 = bench::Clock::now();
    CGAL_QD::Surface_mesh tm = make_mesh(domain, target, segments);
    r.t_mesh = bench::seconds_since(t0);
    r.faces = num_faces(tm);
    r.vertices = num_vertices(tm);
    progress(r, std::to_string(r.faces) + " faces in " + std::to_string(r.t_mesh) + " s; indexing");

    t0 = bench::Clock::now();
    auto M = CGAL_QD::internal::index_mesh(tm, get(CGAL::vertex_point, tm));
    r.t_index = bench::seconds_since(t0);
    const CGAL_QD::internal::Mesh_arrays& A = M.A();

    progress(r, "cotangent weights + factorization");
    t0 = bench::Clock::now();
    CGAL_QD::Cotangent_weights W = CGAL_QD::cotangent_weights(A);
    r.t_weights = bench::seconds_since(t0);

    std::vector<char> fixed(A.on_border.begin(), A.on_border.end());
    for (char c : fixed) r.border_vertices += (c != 0);
    {
      t0 = bench::Clock::now();
      CGAL_QD::Dirichlet_solver<> D(A, W, fixed);
      r.t_factor = bench::seconds_since(t0);

      // u = 1 on the first hole (first non-outer loop), 0 on the other loops.
      std::vector<double> values(A.num_vertices(), 0.0);
      const auto loops = CGAL_QD::internal::boundary_loops(A, domain == "donut");
      for (const auto& L : loops)
        if (!L.is_outer) {
          for (int v : L.vertices) values[v] = 1.0;
          break;
        }
      progress(r, "one solve");
      t0 = bench::Clock::now();
      std::vector<double> u = D.solve(values);
      r.t_solve = bench::seconds_since(t0);
      volatile double sink = u.empty() ? 0.0 : u[u.size() / 2];
      (void)sink;
    }

    progress(r, "decompose_surface");
    CGAL_QD::Decomposition_options opt;
    opt.progress = [&r](const std::string& stage) { progress(r, "  stage " + stage); };
    t0 = bench::Clock::now();
    auto S = CGAL_QD::decompose_surface(tm, opt);
    r.t_decompose = bench::seconds_since(t0);
    r.stages = S.timings;
    r.zeros = S.zeros.zeros.size();
    r.cells = S.cells.cells.size();
    progress(r, "done in " + std::to_string(r.t_decompose) + " s");
  } catch (const std::exception& e) {
    r.error = e.what();
    progress(r, std::string("FAILED: ") + e.what());
  }
  r.peak_mb = bench::peak_rss_mb();
  return r;
}

// ------------------------------------------------------------------ child -> parent

// A line-based format; stage names and error messages have no newlines in them
// (newlines in an error message are replaced).
std::string serialize(const Result& r) {
  std::ostringstream s;
  s << std::setprecision(17);
  s << "domain " << r.domain << "\n"
    << "target " << r.target << "\nfaces " << r.faces << "\nvertices " << r.vertices << "\nborder "
    << r.border_vertices << "\nt_mesh " << r.t_mesh << "\nt_index " << r.t_index << "\nt_weights " << r.t_weights
    << "\nt_factor " << r.t_factor << "\nt_solve " << r.t_solve << "\nt_decompose " << r.t_decompose << "\nzeros "
    << r.zeros << "\ncells " << r.cells << "\npeak_mb " << r.peak_mb << "\n";
  for (const auto& st : r.stages) s << "stage " << st.second << " " << st.first << "\n";
  if (!r.error.empty()) {
    std::string e = r.error;
    for (char& c : e)
      if (c == '\n') c = ' ';
    s << "error " << e << "\n";
  }
  return s.str();
}

Result deserialize(const std::string& text) {
  Result r;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string key;
    l >> key;
    if (key == "domain") l >> r.domain;
    else if (key == "target") l >> r.target;
    else if (key == "faces") l >> r.faces;
    else if (key == "vertices") l >> r.vertices;
    else if (key == "border") l >> r.border_vertices;
    else if (key == "t_mesh") l >> r.t_mesh;
    else if (key == "t_index") l >> r.t_index;
    else if (key == "t_weights") l >> r.t_weights;
    else if (key == "t_factor") l >> r.t_factor;
    else if (key == "t_solve") l >> r.t_solve;
    else if (key == "t_decompose") l >> r.t_decompose;
    else if (key == "zeros") l >> r.zeros;
    else if (key == "cells") l >> r.cells;
    else if (key == "peak_mb") l >> r.peak_mb;
    else if (key == "stage") {
      double t;
      std::string name;
      l >> t >> name;
      r.stages.emplace_back(name, t);
    } else if (key == "error") {
      std::getline(l >> std::ws, r.error);
    }
  }
  return r;
}

Result run_case_forked(const std::string& domain, std::size_t target, std::size_t segments) {
  // the child sends its whole Result once, at the end
  const bench::Child child =
      bench::fork_child([&](int fd) { bench::write_all(fd, serialize(run_case(domain, target, segments))); });
  if (child.pid < 0) return run_case(domain, target, segments);
  std::string text;
  bench::read_all(child.fd, text);
  close(child.fd);
  int status = 0;
  waitpid(child.pid, &status, 0);
  Result r = deserialize(text);
  if (r.domain.empty()) {
    r.domain = domain;
    r.target = target;
  }
  if (r.error.empty()) r.error = bench::child_failure(status);
  return r;
}

// The fastest of repeated runs, time by time (each stage separately); the peak
// memory is the largest; counts and errors are those of the first run, and a
// differing count in a later run is reported as an error.
Result best_of(const std::vector<Result>& runs) {
  Result b = runs.front();
  auto lower = [](double& x, double y) {
    if (y >= 0 && (x < 0 || y < x)) x = y;
  };
  for (std::size_t k = 1; k < runs.size(); ++k) {
    const Result& r = runs[k];
    lower(b.t_mesh, r.t_mesh);
    lower(b.t_index, r.t_index);
    lower(b.t_weights, r.t_weights);
    lower(b.t_factor, r.t_factor);
    lower(b.t_solve, r.t_solve);
    lower(b.t_decompose, r.t_decompose);
    b.peak_mb = std::max(b.peak_mb, r.peak_mb);
    for (auto& st : b.stages)
      for (const auto& rs : r.stages)
        if (rs.first == st.first) lower(st.second, rs.second);
    if (b.error.empty() && !r.error.empty()) b.error = "run " + std::to_string(k + 1) + ": " + r.error;
    if (b.error.empty() && (r.zeros != b.zeros || r.cells != b.cells || r.faces != b.faces))
      b.error = "runs differ: run 1 gave " + std::to_string(b.zeros) + " zeros / " + std::to_string(b.cells) +
                " cells, run " + std::to_string(k + 1) + " gave " + std::to_string(r.zeros) + " / " +
                std::to_string(r.cells);
  }
  return b;
}

// ------------------------------------------------------------------ tables

void print_tables(const std::vector<Result>& results) {
  std::cout << "### Stage times (seconds, wall clock)\n\n"
            << "| domain | target | faces | vertices | mesh gen | index_mesh | cot weights | factor | 1 solve "
               "| decompose_surface | decompose / (factor+solve) | zeros | cells | peak RSS (MB) |\n"
            << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Result& r : results) {
    std::cout << "| " << r.domain << " | " << r.target << " | " << r.faces << " | " << r.vertices << " | "
              << fmt(r.t_mesh) << " | " << fmt(r.t_index) << " | " << fmt(r.t_weights) << " | " << fmt(r.t_factor)
              << " | " << fmt(r.t_solve) << " | " << fmt(r.t_decompose) << " | " << fmt_fixed(r.ratio(), 1) << " | "
              << r.zeros << " | " << r.cells << " | " << fmt_fixed(r.peak_mb, 0) << " |\n";
  }
  std::cout << "\n";

  // Per-stage timings of decompose_surface.
  std::vector<bench::Stage_row> rows;
  for (const Result& r : results) rows.push_back({r.domain, std::to_string(r.faces), &r.stages, r.t_decompose});
  bench::print_decompose_stages(rows);

  std::vector<std::string> problems;
  for (const Result& r : results) {
    const std::string name = r.domain + " " + std::to_string(r.target);
    if (!r.error.empty()) problems.push_back(name + ": error: " + r.error);
    else if (r.zeros != 4 || r.cells != 6)
      problems.push_back(name + ": " + std::to_string(r.zeros) + " zeros and " + std::to_string(r.cells) +
                         " cells (expected 4 and 6)");
  }
  bench::print_problems(problems);
  std::cout.flush();
}

[[noreturn]] void usage(const char* argv0, int code) {
  bench::print_usage(argv0, code, R"( [--max-faces N] [--quick] [--sizes a,b,...] [--domain donut|terrain|all] [--segments K] [--no-fork] [--repeat R]
  --max-faces N  only sizes with at most N target faces (default 1000000)
  --quick        only the 10k size
  --sizes LIST   explicit comma-separated target face counts (default 10000,100000,1000000)
  --domain D     donut, terrain or all (default all)
  --segments K   sides of each hole polygon of the donut (default 96, the paper's)
  --no-fork      run every case in this process (peak RSS is then cumulative)
  --repeat R     run every case R times and report the fastest time of each stage (default 1)
)");
}

} // namespace

int main(int argc, char** argv) {
  std::size_t max_faces = 1000000;
  std::size_t segments = 96;
  std::vector<std::size_t> sizes = {10000, 100000, 1000000};
  std::string domain = "all";
  bool use_fork = true;
  int repeat = 1;
  bench::parse_options(argc, argv, usage, [&](const std::string& a, auto& next) {
    if (a == "--max-faces") max_faces = std::stoull(next());
    else if (a == "--quick") max_faces = 10000;
    else if (a == "--segments") segments = std::stoull(next());
    else if (a == "--domain") domain = next();
    else if (a == "--no-fork") use_fork = false;
    else if (a == "--repeat") repeat = std::max(1, std::stoi(next()));
    else if (a == "--sizes") {
      sizes.clear();
      for (const std::string& item : bench::split_list(next())) sizes.push_back(std::stoull(item));
    } else return false;
    return true;
  });
  const std::vector<std::string> domains = bench::selected_domains(domain, {"donut", "terrain"});
  if (domains.empty()) usage(argv[0], 2);

  std::vector<Result> results;
  for (const std::string& d : domains)
    for (std::size_t n : sizes) {
      if (n > max_faces) continue;
      std::vector<Result> runs;
      for (int k = 0; k < repeat; ++k)
        runs.push_back(use_fork ? run_case_forked(d, n, segments) : run_case(d, n, segments));
      results.push_back(best_of(runs));
    }
  print_tables(results);
  return bench::exit_status(results);
}
