// The `analyze` report (JSON) and picture (SVG) of a surface decomposition.
#ifndef CGAL_QD_SRC_ANALYSIS_REPORT_H
#define CGAL_QD_SRC_ANALYSIS_REPORT_H

#include "report_json.h"

#include <CGAL_QD/decompose_surface.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

namespace cgal_qd_cli {

template <class Mesh>
nlohmann::json analysis_json(const Mesh& m, const CGAL_QD::Surface_decomposition<Mesh>& S) {
  using namespace CGAL_QD;
  const auto& A = S.arrays();
  nlohmann::json j;
  j["topology"] = topology_json(m, S.topology);
  j["holomorphic_forms"] = S.holomorphic.size();
  j["harmonic_forms"] = S.harmonic.size();
  j["quadratic_differential"] = {{"construction", S.phi.construction},
                                 {"positive_definite", S.phi.positive_definite},
                                 {"closed_leaves_expected", S.phi.closed_leaves_expected}};
  auto zero_json = [&](const Zero& z) {
    const auto& p = A.position[z.vertex];
    return nlohmann::json{{"position", {p.x(), p.y(), p.z()}}, {"order", z.order}, {"vertex", z.vertex}};
  };
  j["zeros"] = nlohmann::json::array();
  for (const Zero& z : S.zeros.zeros) j["zeros"].push_back(zero_json(z));
  j["discarded_zeros"] = {{"corner_artefacts", S.zeros.corner_artefacts.size()},
                          {"dipole_artefacts", S.zeros.dipole_artefacts.size()}};
  j["critical_trajectories"] = nlohmann::json::array();
  for (const auto& T : S.critical.trajectories) {
    nlohmann::json t{{"from_zero", T.zero}, {"ends_at", to_string(T.leaf.end)}, {"length", T.leaf.length}};
    if (T.leaf.end == Leaf_end::zero)
      for (std::size_t z = 0; z < S.critical.zeros.size(); ++z)
        if (S.critical.zeros[z].vertex == T.leaf.end_zero) t["to_zero"] = z;
    j["critical_trajectories"].push_back(t);
  }
  j["cells"] = nlohmann::json::array();
  bool rings = false;
  for (const Cell& c : S.cells.cells) {
    j["cells"].push_back({{"kind", to_string(c.kind)},
                          {"area", c.area},
                          {"zeros", std::vector<int>(c.zeros.begin(), c.zeros.end())},
                          {"boundary_loops", std::vector<int>(c.boundary_loops.begin(), c.boundary_loops.end())},
                          {"extent_im_xi", c.h_max - c.h_min}});
    rings = rings || c.kind != Cell_kind::strip;
  }
  j["dual_graph"] = {{"vertices", boost::num_vertices(S.cells.dual)}, {"edges", boost::num_edges(S.cells.dual)}};
  j["natural_coordinates"] = {{"relative_residual", S.coordinates.relative_residual},
                              {"cut_mismatch", S.coordinates.cut_mismatch}};
  if (!S.phi.positive_definite)
    j["warnings"].push_back("C is not positive definite: some boundary loops are not vertical trajectories, "
                            "leaves may close around holes (ring cells) instead of running boundary to boundary");
  nlohmann::json timings;
  for (const auto& t : S.timings) timings[t.first] = t.second;
  j["timings"] = timings;
  return j;
}

/// Orthographic SVG: domain (faces tinted by cell), zeros, critical trajectories.
template <class Mesh>
void write_analysis_svg(const std::string& path, const CGAL_QD::Surface_decomposition<Mesh>& S) {
  using namespace CGAL_QD;
  const auto& A = S.arrays();
  // view along the axis of smallest extent
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const auto& p : A.position)
    for (int k = 0; k < 3; ++k) { lo[k] = std::min(lo[k], p[k]); hi[k] = std::max(hi[k], p[k]); }
  int drop = 0;
  for (int k = 1; k < 3; ++k)
    if (hi[k] - lo[k] < hi[drop] - lo[drop]) drop = k;
  int ax = drop == 0 ? 1 : 0, ay = drop == 2 ? 1 : 2;
  const double W = 900, ext = std::max(hi[ax] - lo[ax], hi[ay] - lo[ay]), s = W / ext;
  const double H = (hi[ay] - lo[ay]) * s;
  auto X = [&](const internal::Vec3& p) { return (p[ax] - lo[ax]) * s + 10; };
  auto Y = [&](const internal::Vec3& p) { return (hi[ay] - p[ay]) * s + 10; };
  std::ofstream os(path);
  if (!os) throw invalid_argument("cannot write '" + path + "'");
  os << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W + 20 << "' height='" << H + 20 << "'>\n"
     << "<rect width='100%' height='100%' fill='white'/>\n";
  static const char* palette[] = {"#8dd3c7", "#ffffb3", "#bebada", "#fb8072", "#80b1d3", "#fdb462",
                                  "#b3de69", "#fccde5", "#d9d9d9", "#bc80bd", "#ccebc5", "#ffed6f"};
  for (const auto& p : S.cells.pieces) {
    os << "<polygon fill='" << palette[p.cell % 12] << "' stroke='" << palette[p.cell % 12]
       << "' stroke-width='0.3' points='";
    for (const auto& q : p.polygon) os << X(q) << "," << Y(q) << " ";
    os << "'/>\n";
  }
  for (int f = 0; f < A.num_faces(); ++f)
    for (int j = 0; j < 3; ++j)
      if (A.neighbor[f][j] < 0) {
        const auto& a = A.position[A.corner[f][j]];
        const auto& b = A.position[A.corner[f][(j + 1) % 3]];
        os << "<line x1='" << X(a) << "' y1='" << Y(a) << "' x2='" << X(b) << "' y2='" << Y(b)
           << "' stroke='black' stroke-width='1.5'/>\n";
      }
  for (const auto& T : S.critical.trajectories) {
    os << "<polyline fill='none' stroke='#1f4fd6' stroke-width='1.6' points='";
    for (const auto& q : T.leaf.points) os << X(q) << "," << Y(q) << " ";
    os << "'/>\n";
  }
  for (const Zero& z : S.zeros.zeros)
    os << "<circle cx='" << X(A.position[z.vertex]) << "' cy='" << Y(A.position[z.vertex])
       << "' r='5' fill='#d62728'/>\n";
  os << "</svg>\n";
}

} // namespace cgal_qd_cli

#endif
