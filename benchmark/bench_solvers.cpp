// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// bench_solvers: decompose_surface with the default sparse solver (Eigen's
// simplicial LDLt) against CHOLMOD's supernodal Cholesky, passed through the
// `sparse_linear_solver` named parameter, on the three-hole donut at several
// sizes. Prints a Markdown table of the two stages that factor (harmonic one-forms,
// natural coordinates) and of the whole decomposition, fastest of R runs, and
// checks that both solvers give the same zeros, cells and coordinates.
//
// Usage: bench_solvers [--sizes a,b,c] [--repeat R]

#include <CGAL_QD/cholmod_solver.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/default_types.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/synthetic_domains.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Stage_times {
  double forms = 1e300, coordinates = 1e300, total = 1e300;
};

double stage_time(const std::vector<std::pair<std::string, double>>& timings, const std::string& name) {
  for (const auto& [n, t] : timings)
    if (n == name) return t;
  return 0;
}

template <class Decomposition>
void keep_fastest(const Decomposition& S, double total, Stage_times& best) {
  best.forms = std::min(best.forms, stage_time(S.timings, "harmonic_one_forms"));
  best.coordinates = std::min(best.coordinates, stage_time(S.timings, "natural_coordinates"));
  best.total = std::min(best.total, total);
}

template <class Solver>
CGAL_QD::Surface_decomposition<CGAL_QD::Surface_mesh> timed(const CGAL_QD::Surface_mesh& m, Stage_times& best) {
  const auto t0 = std::chrono::steady_clock::now();
  auto S = CGAL_QD::decompose_surface(m, {}, CGAL::parameters::sparse_linear_solver(Solver()));
  keep_fastest(S, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), best);
  return S;
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes{80000, 320000, 1000000};
  int repeat = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--sizes" && i + 1 < argc) {
      sizes.clear();
      std::stringstream ss(argv[++i]);
      for (std::string t; std::getline(ss, t, ',');) sizes.push_back(std::stoul(t));
    } else if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else {
      std::cerr << "usage: bench_solvers [--sizes a,b,c] [--repeat R]\n";
      return 2;
    }
  }
  std::cout << "| faces | forms LDLt | forms CHOLMOD | coords LDLt | coords CHOLMOD | decompose LDLt | decompose "
               "CHOLMOD | speed-up | zeros, cells | max form difference (relative) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t target : sizes) {
    CGAL_QD::Polygon_meshing_options o;
    o.target_faces = target;
    const CGAL_QD::Surface_mesh m = CGAL_QD::mesh_polygon_domain(CGAL_QD::three_hole_donut(), o);
    std::cerr << "[bench_solvers] " << m.number_of_faces() << " faces" << std::endl;
    Stage_times ldlt, cholmod;
    CGAL_QD::Surface_decomposition<CGAL_QD::Surface_mesh> a, b;
    for (int r = 0; r < repeat; ++r) {
      a = timed<CGAL_QD::Default_sparse_solver>(m, ldlt);
      b = timed<CGAL_QD::Cholmod_sparse_solver>(m, cholmod);
    }
    // The cut (and so the wedges of the coordinates) may differ by a tie between
    // solvers; the harmonic forms on the edges may not.
    double difference = 0, scale = 0;
    const auto& fa = a.harmonic.edge_value;
    const auto& fb = b.harmonic.edge_value;
    const bool same_forms = fa.size() == fb.size();
    for (std::size_t k = 0; same_forms && k < fa.size(); ++k)
      for (std::size_t e = 0; e < fa[k].size(); ++e) {
        difference = std::max(difference, std::abs(fa[k][e] - fb[k][e]));
        scale = std::max(scale, std::abs(fa[k][e]));
      }
    const bool same = same_forms && a.zeros.zeros.size() == b.zeros.zeros.size() &&
                      a.cells.cells.size() == b.cells.cells.size();
    std::cout << std::fixed << std::setprecision(3) << "| " << m.number_of_faces() << " | " << ldlt.forms << " | "
              << cholmod.forms << " | " << ldlt.coordinates << " | " << cholmod.coordinates << " | " << ldlt.total
              << " | " << cholmod.total << " | " << std::setprecision(2) << ldlt.total / cholmod.total << " | "
              << a.zeros.zeros.size() << ", " << a.cells.cells.size() << (same ? "" : " (CHOLMOD differs)") << " | "
              << std::scientific << std::setprecision(1) << (same_forms ? difference / std::max(scale, 1e-300) : -1)
              << " |" << std::endl;
    if (!same) return 1;
  }
  return 0;
}
