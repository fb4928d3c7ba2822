// The cases of the robustness suite (issue 13), shared by the full suite
// (robustness_suite.cpp, 200 cases) and the quick slice CTest runs
// (test_decomposition.cpp). Case k is
//   - k % 10 == 9: a perturbed shared mesh of test/data (vertex noise of 1 % of the
//     mean edge, vertex and face order shuffled, each face's corners rotated);
//   - k % 10 == 4 or 7: random_holed_domain(k) with vertex noise;
//   - otherwise random_holed_domain(k) as drawn.
// What theory predicts: with an SPD C a planar domain with h >= 2 holes has zeros of
// total order 2h - 2 and 3h - 3 strip cells (h = 1: one ring or cylinder, no zero);
// a perturbed mesh has the zeros and cells of the mesh it was made from (they are
// topological: noise and vertex order must not change them).
#ifndef CGAL_QD_ROBUSTNESS_CASES_H
#define CGAL_QD_ROBUSTNESS_CASES_H

#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/default_types.h>
#include <CGAL_QD/mesh_io.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/remesh_for_tool.h>
#include <CGAL_QD/synthetic_domains.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL_QD_robustness {

using CGAL_QD::Point_3;
using CGAL_QD::Surface_mesh;

/// The shared meshes of test/data that the method supports (sphere.off is refused).
inline const std::vector<std::string>& shared_meshes() {
  static const std::vector<std::string> names = {"plane.off", "blade.off", "three_peaks.off", "torus.obj",
                                                 "eight.off", "mech-holes-shark.off"};
  return names;
}

struct Case {
  std::uint64_t seed = 0;
  std::string kind;        ///< "domain", "noisy domain" or the mesh file's name
  Surface_mesh mesh;       ///< what the suite decomposes and plans on
  CGAL_QD::Polygon_domain domain; ///< planar cases: the domain meshed
  int holes = -1;          ///< planar domains: the holes; meshes: boundary loops - 1
  double size = 0;         ///< the bounding box's largest extent
  double radius = 0;       ///< the tool radius the suite plans with
  int expected_order = 0;  ///< the zeros' total order theory predicts
  std::size_t expected_cells = 0;
  std::size_t expected_strips = 0;
  bool strips_known = true; ///< h = 1: a ring or a cylinder, either is right
};

/// The generator of random_holed_domain(), on its own stream: the same numbers on
/// every platform.
struct Splitmix : CGAL_QD::internal::Splitmix64 {
  explicit Splitmix(std::uint64_t seed) : Splitmix64{seed * 0xD1B54A32D192ED03ull + 1} {}
  std::size_t below(std::size_t n) { return std::min(n - 1, std::size_t(uniform(0, 1) * double(n))); }
};

/// `m` with every vertex moved by up to `noise` times the mean edge length in each
/// coordinate, and vertices, faces and each face's corners in a shuffled order
/// (orientation kept).
inline Surface_mesh perturbed(const Surface_mesh& m, double noise, std::uint64_t seed) {
  Splitmix rng(seed);
  double mean_edge = 0;
  for (auto e : m.edges()) mean_edge += std::sqrt(CGAL::squared_distance(m.point(m.vertex(e, 0)), m.point(m.vertex(e, 1))));
  mean_edge /= double(std::max<std::size_t>(1, m.number_of_edges()));
  const double e = noise * mean_edge;
  std::vector<Point_3> points;
  for (auto v : m.vertices()) points.push_back(m.point(v));
  std::vector<std::size_t> order(points.size()); // order[new index] = old index
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]); // Fisher-Yates
  std::vector<std::size_t> new_index(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) new_index[order[i]] = i;
  std::vector<std::vector<std::size_t>> faces;
  for (auto f : m.faces()) {
    std::vector<std::size_t> c;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m)) c.push_back(new_index[std::size_t(v)]);
    std::rotate(c.begin(), c.begin() + std::ptrdiff_t(rng.below(c.size())), c.end());
    faces.push_back(std::move(c));
  }
  for (std::size_t i = faces.size(); i > 1; --i) std::swap(faces[i - 1], faces[rng.below(i)]);
  Surface_mesh out;
  std::vector<Surface_mesh::Vertex_index> vs;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Point_3& p = points[order[i]];
    vs.push_back(out.add_vertex(
        Point_3(p.x() + rng.uniform(-e, e), p.y() + rng.uniform(-e, e), p.z() + rng.uniform(-e, e))));
  }
  for (const auto& f : faces) {
    std::vector<Surface_mesh::Vertex_index> c;
    for (std::size_t i : f) c.push_back(vs[i]);
    if (out.add_face(c) == Surface_mesh::null_face())
      throw CGAL_QD::invalid_input("perturbed mesh: a face could not be added");
  }
  return out;
}

inline double largest_extent(const Surface_mesh& m) {
  const auto b = CGAL::Polygon_mesh_processing::bbox(m);
  return std::max({b.xmax() - b.xmin(), b.ymax() - b.ymin(), b.zmax() - b.zmin()});
}

/// Case `seed` (see the file comment). `data_dir` holds the shared meshes; `faces`
/// is the target face count of the planar domains' meshes; `tool_mesh`: the planar
/// domains are meshed for the tool as `cgal_qd plan` does (edges of radius/2 near the
/// rings, `Polygon_meshing_options::tool_radius`), else uniformly, and the meshes are
/// remeshed if coarser than radius/2 (`remesh_for_tool`). Throws what the
/// readers, the generator and the mesher throw.
inline Case make_case(std::uint64_t seed, const std::string& data_dir, std::size_t faces = 20000,
                      bool tool_mesh = false) {
  using namespace CGAL_QD;
  Case c;
  c.seed = seed;
  if (seed % 10 == 9) {
    const auto& names = shared_meshes();
    c.kind = names[(seed / 10) % names.size()];
    Surface_mesh clean;
    read_triangle_mesh(data_dir + "/" + c.kind, clean);
    c.mesh = perturbed(clean, 0.01, seed);
    // Theory: the clean mesh's zeros and cells (they are topological); its own
    // decomposition is checked against the numbers of the paper by test_decomposition.
    const auto R = decompose_surface(clean);
    c.holes = int(R.topology.boundary_loops.size()) - 1;
    c.expected_order = R.zeros.total_order();
    c.expected_cells = R.cells.cells.size();
    for (const Cell& cell : R.cells.cells) c.expected_strips += cell.kind == Cell_kind::strip;
    c.size = largest_extent(c.mesh);
    // Meshes whose edges are longer than the tool do not resolve the lanes (doc/status.md).
    double mean_edge = 0;
    for (auto e : c.mesh.edges())
      mean_edge += std::sqrt(CGAL::squared_distance(c.mesh.point(c.mesh.vertex(e, 0)), c.mesh.point(c.mesh.vertex(e, 1))));
    mean_edge /= double(c.mesh.number_of_edges());
    c.radius = std::max(0.01 * c.size * std::sqrt(3.0), 2 * mean_edge);
    if (tool_mesh) remesh_for_tool(c.mesh, c.radius); // as `cgal_qd plan` does
    return c;
  }
  Random_domain_options ro;
  const bool noisy = seed % 10 == 4 || seed % 10 == 7;
  c.kind = noisy ? "noisy domain" : "domain";
  if (noisy) ro.vertex_noise = 0.0005;
  c.domain = random_holed_domain(seed, ro);
  const Polygon_domain& d = c.domain;
  c.holes = int(d.holes.size());
  const auto box = CGAL::bbox_2(d.outer.begin(), d.outer.end());
  c.size = std::max(box.xmax() - box.xmin(), box.ymax() - box.ymin());
  c.radius = 0.01 * std::hypot(box.xmax() - box.xmin(), box.ymax() - box.ymin());
  Polygon_meshing_options mo;
  mo.target_faces = faces;
  if (tool_mesh) mo.tool_radius = c.radius;
  c.mesh = mesh_polygon_domain(d, mo);
  const int h = c.holes;
  c.expected_order = h >= 2 ? 2 * h - 2 : 0;
  c.expected_strips = h >= 2 ? std::size_t(3 * h - 3) : 0;
  c.expected_cells = h >= 2 ? c.expected_strips : 1;
  c.strips_known = h >= 2;
  return c;
}

/// Whether a decomposition matches what theory predicts for `c`.
template <class Decomposition>
bool matches_theory(const Case& c, const Decomposition& S) {
  std::size_t strips = 0;
  for (const CGAL_QD::Cell& cell : S.cells.cells) strips += cell.kind == CGAL_QD::Cell_kind::strip;
  return S.zeros.total_order() == c.expected_order && S.cells.cells.size() == c.expected_cells &&
         (!c.strips_known || strips == c.expected_strips);
}

} // namespace CGAL_QD_robustness

#endif // CGAL_QD_ROBUSTNESS_CASES_H
