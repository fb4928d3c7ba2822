// Stages 9-11: Euler tour, lanes, one continuous coverage path, measured on the output.
#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/coverage_path.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/default_types.h>
#include <CGAL_QD/euler_tour.h>
#include <CGAL_QD/mesh_io.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/synthetic_domains.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <gtest/gtest.h>

using namespace CGAL_QD;

namespace {

std::string data(const std::string& f) { return std::string(CGAL_QD_TEST_DATA_DIR) + "/" + f; }

Surface_mesh mesh_file(const std::string& f) {
  Surface_mesh m;
  read_triangle_mesh(data(f), m);
  return m;
}

struct Expectation {
  double min_coverage;     // measured on the output path (DESIGN.md §4)
  double max_tool_outside; // fraction of the path length where the disk sticks out
};

// Plans, measures and checks what must hold on every domain.
template <class Mesh>
Coverage_measures plan_and_check(const Mesh& m, double radius, Expectation e, const char* name) {
  auto S = decompose_surface(m);
  Coverage_options o;
  o.radius = radius;
  Coverage_plan P = plan_coverage_path(S, o);
  EXPECT_GT(P.path.points.size(), 10u) << name;
  EXPECT_EQ(P.path.robot_count(), 1u) << name;
  // every strip of the dual graph is crossed exactly twice, other cells once or twice
  for (std::size_t c = 0; c < P.cells.size(); ++c) {
    bool on_graph = false;
    for (const Tour_step& s : P.tour) on_graph = on_graph || s.cell == int(c);
    if (on_graph && P.cells[c].kind == Cell_kind::strip) EXPECT_EQ(P.cells[c].visits, 2) << name << " cell " << c;
    else EXPECT_GE(P.cells[c].visits, 1) << name << " cell " << c;
  }
  // the tour is a walk on the dual graph: each step starts where the last one ended
  for (std::size_t i = 1; i < P.tour.size(); ++i) EXPECT_EQ(P.tour[i].from, P.tour[i - 1].to) << name;
  Coverage_measures M = measure_coverage(m, P.path, radius);
  std::cout << name << ": coverage " << M.coverage_rate << " overlap " << M.overlap_rate << " length ratio "
            << M.length_ratio << " turns " << M.turns << " tool outside " << M.length_tool_outside / M.length << "\n";
  EXPECT_GE(M.coverage_rate, e.min_coverage) << name;
  EXPECT_LT(M.length_outside_domain, 1e-3 * M.length) << name;
  EXPECT_LE(M.length_tool_outside, e.max_tool_outside * M.length) << name;
  return M;
}

} // namespace

TEST(EulerTour, DoubledDualGraphVisitsEveryEdgeTwice) {
  Dual_graph G(4);
  int cell = 0;
  for (auto [a, b] : std::vector<std::pair<int, int>>{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}})
    boost::add_edge(a, b, cell++, G);
  auto tours = euler_tours_of_doubled_dual(G);
  ASSERT_EQ(tours.size(), 1u);
  ASSERT_EQ(tours[0].size(), 12u);
  std::vector<int> count(6, 0);
  for (const auto& s : tours[0]) ++count[s.cell];
  for (int c : count) EXPECT_EQ(c, 2);
  EXPECT_EQ(tours[0].front().from, tours[0].back().to); // a circuit
}

TEST(CoveragePath, ThreeHoleDonut) {
  Surface_mesh m = mesh_polygon_domain(three_hole_donut());
  auto M = plan_and_check(m, 0.15, {0.99, 0.05}, "donut");
  EXPECT_LT(M.length_ratio, 2.5);
}

TEST(CoveragePath, FourHoleDomain) {
  Surface_mesh m = mesh_polygon_domain(four_hole_domain());
  plan_and_check(m, 0.15, {0.99, 0.05}, "four holes");
}

TEST(CoveragePath, TerrainWithThreeLakes) {
  Surface_mesh m = terrain_with_three_lakes(20000);
  plan_and_check(m, 1.5, {0.75, 0.05}, "terrain");
}

TEST(CoveragePath, SharkOpenSurface) {
  plan_and_check(mesh_file("mech-holes-shark.off"), 0.02, {0.93, 0.05}, "shark");
}

TEST(CoveragePath, DiskAnnulusTorusGenusTwo) {
  plan_and_check(mesh_file("plane.off"), 0.03, {0.9, 0.01}, "disk");
  plan_and_check(mesh_file("blade.off"), 1.0, {0.95, 0.01}, "annulus");
  plan_and_check(mesh_file("torus.obj"), 0.1, {0.99, 0.0}, "torus");
  plan_and_check(mesh_file("eight.off"), 0.03, {0.95, 0.0}, "genus 2");
}

TEST(CoveragePath, PolyhedronGivesTheSamePath) {
  using Polyhedron = CGAL::Polyhedron_3<Kernel>;
  Surface_mesh s = mesh_polygon_domain(three_hole_donut());
  Polyhedron p;
  CGAL::copy_face_graph(s, p);
  Coverage_options o;
  o.radius = 0.2;
  auto Ps = plan_coverage_path(decompose_surface(s), o);
  auto Pp = plan_coverage_path(decompose_surface(p), o);
  // the same decomposition; the transversals start from pieces picked in face order,
  // which differs between the two mesh types, so lanes may shift slightly
  EXPECT_NEAR(double(Ps.lanes), double(Pp.lanes), 0.03 * Ps.lanes);
  EXPECT_NEAR(Ps.path.length(), Pp.path.length(), 0.03 * Ps.path.length());
  EXPECT_GE(measure_coverage(p, Pp.path, 0.2).coverage_rate, 0.99);
}

TEST(CoveragePath, RobotsSplitTheTourIntoEqualParts) {
  Surface_mesh m = mesh_polygon_domain(three_hole_donut());
  auto S = decompose_surface(m);
  Coverage_options o;
  o.radius = 0.2;
  const double whole = plan_coverage_path(S, o).path.length();
  o.robots = 3;
  Coverage_plan P = plan_coverage_path(S, o);
  ASSERT_EQ(P.path.robot_count(), 3u);
  double sum = 0;
  for (std::size_t r = 0; r < 3; ++r) {
    const double l = P.path.robot_length(r);
    sum += l;
    EXPECT_NEAR(l, whole / 3, 0.05 * whole / 3);
  }
  EXPECT_NEAR(sum, whole, 1e-9 * whole);
}

TEST(CoveragePath, StepModeFollowsTheStep) {
  Surface_mesh m = mesh_polygon_domain(three_hole_donut());
  auto S = decompose_surface(m);
  Coverage_options o;
  o.radius = 0.1;
  o.step = 0.6;
  Coverage_plan sparse = plan_coverage_path(S, o);
  o.step = 0.3;
  Coverage_plan dense = plan_coverage_path(S, o);
  EXPECT_EQ(sparse.spacing, "step");
  EXPECT_GT(dense.lanes, 1.7 * sparse.lanes);
  EXPECT_GT(measure_coverage(m, dense.path, 0.1).coverage_rate, measure_coverage(m, sparse.path, 0.1).coverage_rate);
}

TEST(CoveragePath, BadRadiusIsRefused) {
  Surface_mesh m = mesh_polygon_domain(three_hole_donut(), Polygon_meshing_options{0, 4000});
  auto S = decompose_surface(m);
  Coverage_options o;
  for (double r : {0.0, -1.0, std::nan(""), 100.0}) {
    o.radius = r;
    EXPECT_THROW(plan_coverage_path(S, o), Error) << r;
  }
}
