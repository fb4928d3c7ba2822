// Stages 4-8: quadratic differential, zeros, natural coordinates, critical graph, cells.
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/default_types.h>
#include <CGAL_QD/internal/level_set_tracer.h>
#include <CGAL_QD/mesh_io.h>
#include <CGAL_QD/mesh_islands.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/polygon_domain.h>
#include <CGAL_QD/remesh_for_tool.h>
#include <CGAL_QD/synthetic_domains.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <gtest/gtest.h>

#include "robustness/robustness_cases.h"
#include "test_data.h"

#include <random>

using namespace CGAL_QD;

namespace {

using CGAL_QD_test::data;
using CGAL_QD_test::mesh_file;

Surface_mesh donut(std::size_t faces) {
  Polygon_meshing_options o;
  o.target_faces = faces;
  return mesh_polygon_domain(three_hole_donut(), o);
}

template <class Mesh>
void expect_strip_decomposition(const Surface_decomposition<Mesh>& S, std::size_t zeros, std::size_t cells) {
  EXPECT_EQ(S.zeros.zeros.size(), zeros);
  for (const Zero& z : S.zeros.zeros) EXPECT_EQ(z.order, 1);
  EXPECT_EQ(S.critical.trajectories.size(), 3 * zeros);
  for (int p : S.critical.prongs_per_zero) EXPECT_EQ(p, 3);
  for (const auto& T : S.critical.trajectories) EXPECT_EQ(T.leaf.end, Leaf_end::boundary);
  EXPECT_EQ(S.cells.cells.size(), cells);
  for (const Cell& c : S.cells.cells) EXPECT_EQ(c.kind, Cell_kind::strip);
  EXPECT_NEAR(S.cells.total_area, S.topology.area, 1e-9 * S.topology.area);
}

} // namespace

TEST(Decomposition, ThreeHoleDonutAtTwoResolutions) {
  std::vector<double> areas[2];
  int i = 0;
  for (std::size_t faces : {20000, 40000}) {
    Surface_mesh m = donut(faces);
    auto S = decompose_surface(m);
    expect_strip_decomposition(S, 4, 6);
    // dual graph: 3-regular on 4 vertices
    EXPECT_EQ(boost::num_vertices(S.cells.dual), 4u);
    EXPECT_EQ(boost::num_edges(S.cells.dual), 6u);
    for (std::size_t v = 0; v < 4; ++v) EXPECT_EQ(boost::degree(v, S.cells.dual), 3u);
    for (const Cell& c : S.cells.cells) areas[i].push_back(c.area);
    std::sort(areas[i].begin(), areas[i].end());
    ++i;
  }
  for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(areas[0][k], areas[1][k], 0.01 * areas[1][k]) << k;
}

TEST(Decomposition, FourAndFiveHoles) {
  {
    Surface_mesh m = mesh_polygon_domain(four_hole_domain());
    expect_strip_decomposition(decompose_surface(m), 6, 9);
  }
  {
    Surface_mesh m = mesh_polygon_domain(five_hole_domain());
    expect_strip_decomposition(decompose_surface(m), 8, 12);
  }
}

TEST(Decomposition, PolygonWithCornersHasExactlyFourZeros) {
  Surface_mesh m = mesh_polygon_domain(read_polygon_domain(data("pgn_holes.dat")));
  auto S = decompose_surface(m);
  expect_strip_decomposition(S, 4, 6);
}

TEST(Decomposition, SharkOpenSurfaceIn3D) {
  Surface_mesh m = mesh_file("mech-holes-shark.off");
  auto S = decompose_surface(m);
  EXPECT_EQ(S.zeros.zeros.size(), 4u);
  EXPECT_EQ(S.cells.cells.size(), 6u);
  EXPECT_NEAR(S.cells.total_area, S.topology.area, 1e-9 * S.topology.area);
}

TEST(Decomposition, SameOnPolyhedron) {
  using Polyhedron = CGAL::Polyhedron_3<Kernel>;
  Surface_mesh s = donut(20000);
  Polyhedron p;
  CGAL::copy_face_graph(s, p);
  auto Sp = decompose_surface(p);
  expect_strip_decomposition(Sp, 4, 6);
}

// Regular leaves of one cell, traced from many starts, pairwise never intersect.
TEST(Decomposition, RegularLeavesNeverCross) {
  Surface_mesh m = donut(20000);
  auto S = decompose_surface(m);
  const auto& A = S.arrays();
  std::vector<char> is_zero(A.num_vertices(), 0);
  internal::Level_set_tracer tracer(A, S.coordinates, is_zero);
  tracer.snap_to_zeros = false;
  using EK = CGAL::Exact_predicates_exact_constructions_kernel;
  for (const Cell& c : S.cells.cells) {
    // starts: points on the chords through 200 evenly spread pieces of the cell
    std::vector<std::vector<EK::Segment_2>> leaves;
    std::size_t stride = std::max<std::size_t>(1, c.pieces.size() / 200);
    for (std::size_t i = 0; i < c.pieces.size() && leaves.size() < 200; i += stride) {
      Leaf leaf;
      if (!leaf_through_piece(tracer, S.coordinates, S.cells.pieces[c.pieces[i]], leaf)) continue;
      std::vector<EK::Segment_2> segs;
      for (std::size_t k = 0; k + 1 < leaf.points.size(); ++k)
        segs.emplace_back(EK::Point_2(leaf.points[k].x(), leaf.points[k].y()),
                          EK::Point_2(leaf.points[k + 1].x(), leaf.points[k + 1].y()));
      leaves.push_back(std::move(segs));
    }
    ASSERT_GE(leaves.size(), 20u);
    std::size_t crossings = 0;
    for (std::size_t a = 0; a < leaves.size(); ++a)
      for (std::size_t b = a + 1; b < leaves.size(); ++b) {
        CGAL::Bbox_2 ba, bb;
        for (auto& s : leaves[a]) ba += s.bbox();
        for (auto& s : leaves[b]) bb += s.bbox();
        if (!CGAL::do_overlap(ba, bb)) continue;
        // Proper (transversal) crossings, decided exactly. Two starts may lie on one
        // leaf, so traces may share points or pieces; distinct level sets never cross.
        for (auto& sa : leaves[a])
          for (auto& sb : leaves[b]) {
            if (!CGAL::do_overlap(sa.bbox(), sb.bbox())) continue;
            auto o1 = CGAL::orientation(sa.source(), sa.target(), sb.source());
            auto o2 = CGAL::orientation(sa.source(), sa.target(), sb.target());
            auto o3 = CGAL::orientation(sb.source(), sb.target(), sa.source());
            auto o4 = CGAL::orientation(sb.source(), sb.target(), sa.target());
            if (o1 * o2 < 0 && o3 * o4 < 0) ++crossings;
          }
      }
    EXPECT_EQ(crossings, 0u);
  }
}

TEST(Decomposition, OffDiagonalCoefficientsGiveHorizontalBoundaries) {
  Surface_mesh m = donut(20000);
  Decomposition_options o;
  o.phi.coefficients = Eigen::MatrixXd::Zero(3, 3);
  o.phi.coefficients(0, 1) = o.phi.coefficients(1, 0) = 1; // the paper's zeta_1 zeta_2
  auto S = decompose_surface(m, o);
  EXPECT_FALSE(S.phi.positive_definite);
  EXPECT_NEAR(S.cells.total_area, S.topology.area, 1e-9 * S.topology.area);
  // the loops where u_1 and u_2 sit at opposite extremes turn horizontal: closed
  // leaves circle them, in ring cells
  std::size_t rings = 0;
  for (const Cell& c : S.cells.cells) rings += c.kind == Cell_kind::ring;
  EXPECT_GE(rings, 1u);
  // with the SPD default there are none
  for (const Cell& c : decompose_surface(m).cells.cells) EXPECT_EQ(c.kind, Cell_kind::strip);
}

TEST(Decomposition, TerrainWithThreeLakesAndFineDonut) {
  for (std::size_t faces : {20000, 30000}) {
    Surface_mesh t = terrain_with_three_lakes(faces);
    expect_strip_decomposition(decompose_surface(t), 4, 6);
  }
  expect_strip_decomposition(decompose_surface(donut(100000)), 4, 6);
}

// The terrain's lakes filled as islands (mesh_islands.h): the lakes are 20, 16.5
// and 22 m across, the outline 128 m, so a tenth of it keeps them as holes and the
// second automatic split fills all three. Each patch fills its lake exactly: its
// projection onto the ground is the lake's polygon (the patch is a disk on the
// shore, no fold), and the filled terrain is a disk, decomposed by the rectangle map.
// The same on a Polyhedron_3.
template <class Mesh>
void check_terrain_islands(const Mesh& terrain) {
  const Mesh_loop_diameters D = mesh_loop_diameters(terrain);
  ASSERT_EQ(D.holes.size(), 3u);
  // the outline's diagonal, in 3D: its corners are up to the relief (about 25 m) apart in height
  EXPECT_GE(D.outer, std::sqrt(100.0 * 100 + 80 * 80) - 1e-9);
  EXPECT_LE(D.outer, std::sqrt(100.0 * 100 + 80 * 80 + 25 * 25));
  const std::vector<double> sizes = automatic_island_sizes(D.outer, D.holes, 0.5);
  ASSERT_EQ(sizes.size(), 2u);
  EXPECT_EQ(fill_mesh_islands(terrain, sizes[0]).island_faces.size(), 0u);
  EXPECT_EQ(fill_mesh_islands(terrain, 17.0).island_hole.size(), 1u); // the lobed lake only
  const Mesh_island_fill F = fill_mesh_islands(terrain, sizes[1]);
  ASSERT_EQ(F.island_hole.size(), 3u);
  EXPECT_EQ(F.island_faces.size(), F.filled.number_of_faces() - std::size_t(num_faces(terrain)));
  auto projected_area = [](const Point_3& a, const Point_3& b, const Point_3& c) {
    return 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y()));
  };
  double patches = 0;
  for (std::size_t f : F.island_faces) {
    const auto fd = Surface_mesh::Face_index(static_cast<Surface_mesh::size_type>(f));
    std::vector<Point_3> p;
    for (auto v : vertices_around_face(F.filled.halfedge(fd), F.filled)) p.push_back(F.filled.point(v));
    const double a = projected_area(p[0], p[1], p[2]);
    EXPECT_GT(a, 0) << "a patch triangle folds over";
    patches += a;
  }
  double lakes = 0;
  for (const auto& lake : terrain_three_lakes_domain().holes) lakes += std::abs(internal::signed_ring_area(lake));
  EXPECT_NEAR(patches, lakes, 1e-3 * lakes);
  const auto S = decompose_surface(F.filled);
  EXPECT_EQ(S.topology.boundary_loops.size(), 1u);
  EXPECT_EQ(S.zeros.zeros.size(), 0u);
  EXPECT_EQ(S.cells.cells.size(), 1u);
  EXPECT_THROW(fill_mesh_islands(terrain, -1.0), Error);
}

TEST(MeshIslands, TerrainLakesFilledOnTwoMeshTypes) {
  const Surface_mesh terrain = terrain_with_three_lakes(8000);
  check_terrain_islands(terrain);
  CGAL::Polyhedron_3<Kernel> poly;
  CGAL::copy_face_graph(terrain, poly);
  check_terrain_islands(poly);
}

// Of the regular leaves through every seventh piece of S's cells: how many close, and
// how many were traced.
template <class TM>
std::pair<int, int> closed_sampled_leaves(const Surface_decomposition<TM>& S) {
  const auto& A = S.arrays();
  std::vector<char> none(A.num_vertices(), 0);
  internal::Level_set_tracer tracer(A, S.coordinates, none);
  tracer.snap_to_zeros = false;
  int closed = 0, total = 0;
  for (std::size_t i = 0; i < S.cells.pieces.size(); i += 7) {
    Leaf leaf;
    if (!leaf_through_piece(tracer, S.coordinates, S.cells.pieces[i], leaf)) continue;
    ++total;
    closed += leaf.end == Leaf_end::closed;
  }
  return {closed, total};
}

TEST(Decomposition, GenusTwoStrebelCylinders) {
  Surface_mesh m = mesh_file("eight.off");
  auto S = decompose_surface(m);
  EXPECT_TRUE(S.phi.closed_leaves_expected);
  EXPECT_EQ(S.zeros.total_order(), 4); // 4g - 4
  for (const auto& T : S.critical.trajectories) EXPECT_EQ(T.leaf.end, Leaf_end::zero);
  EXPECT_EQ(S.cells.cells.size(), 3u); // 3g - 3 cylinders
  for (const Cell& c : S.cells.cells) EXPECT_EQ(c.kind, Cell_kind::cylinder);
  EXPECT_NEAR(S.cells.total_area, S.topology.area, 1e-9 * S.topology.area);
  // every sampled regular leaf closes
  const auto [closed, total] = closed_sampled_leaves(S);
  EXPECT_GT(total, 30);
  EXPECT_EQ(closed, total);
}

// A combination of harmonic basis forms with integer coefficients has integer periods
// too, so its Strebel differential's leaves close as well (eight.off remeshed for a
// tool of radius 0.03, as `cgal_qd plan` does, omega_0 - omega_3: the one it keeps
// there). A unit combination is the basis form.
TEST(Decomposition, StrebelCombinationOfFormsHasClosedLeaves) {
  Surface_mesh m = mesh_file("eight.off");
  ASSERT_TRUE(remesh_for_tool(m, 0.03).done);
  Decomposition_options unit;
  unit.phi.strebel_combination = {0, 0, 0, 1};
  Decomposition_options form3;
  form3.phi.strebel_form = 3;
  const auto U = decompose_surface(m, unit);
  const auto F = decompose_surface(m, form3);
  ASSERT_EQ(U.phi.phi.size(), F.phi.phi.size());
  for (std::size_t f = 0; f < U.phi.phi.size(); ++f) EXPECT_EQ(U.phi.phi[f], F.phi.phi[f]);
  EXPECT_EQ(U.cells.cells.size(), F.cells.cells.size());

  Decomposition_options mixed;
  mixed.phi.strebel_combination = {1, 0, 0, -1};
  const auto S = decompose_surface(m, mixed);
  EXPECT_TRUE(S.phi.closed_leaves_expected);
  EXPECT_EQ(S.phi.construction.find("omega_0 - omega_3") != std::string::npos, true) << S.phi.construction;
  EXPECT_EQ(S.zeros.total_order(), 4); // 4g - 4
  EXPECT_NEAR(S.cells.total_area, S.topology.area, 1e-9 * S.topology.area);
  for (const Cell& c : S.cells.cells) EXPECT_EQ(c.kind, Cell_kind::cylinder);
  const auto [closed, total] = closed_sampled_leaves(S);
  EXPECT_GT(total, 30);
  EXPECT_EQ(closed, total);
  // its leaves are more evenly spaced than either form's (the estimate that ranks them)
  const double e = cell_lane_excess(S.arrays(), S.coordinates, S.cells);
  EXPECT_LT(e, cell_lane_excess(F.arrays(), F.coordinates, F.cells));
  Decomposition_options form0;
  form0.phi.strebel_form = 0;
  const auto F0 = decompose_surface(m, form0);
  EXPECT_LT(e, cell_lane_excess(F0.arrays(), F0.coordinates, F0.cells));

  Decomposition_options bad;
  bad.phi.strebel_combination = {1, -1};
  EXPECT_THROW(decompose_surface(m, bad), Error);
  bad.phi.strebel_combination = {0, 0, 0, 0};
  EXPECT_THROW(decompose_surface(m, bad), Error);
}

// The genus-4 pillow (holed_pillow over the four-hole domain), Strebel form 5: a leaf
// that crosses a cut near a zero continues at the level read off the other side, and
// some are drawn onto a cycle that misses their start. Every leaf ends within a
// bounded length: closed, or cut on its cycle (Brent's detection in
// Level_set_tracer). Without that, such a leaf ran to the step bound (4 x faces steps):
// `cgal_qd plan` on this surface did not finish, and with form 4 one lane went round
// its loop 550 times.
TEST(Decomposition, LeavesDrawnOntoACycleEndOnIt) {
  const Surface_mesh pillow = holed_pillow(four_hole_domain(), 0.8, 0.4, 20000);
  Decomposition_options opt;
  opt.phi.strebel_form = 5;
  auto S = decompose_surface(pillow, opt);
  EXPECT_EQ(S.topology.genus, 4);
  EXPECT_EQ(S.zeros.total_order(), 12); // 4g - 4
  double critical_length = 0;
  for (const auto& T : S.critical.trajectories) critical_length += T.leaf.length;
  const auto& A = S.arrays();
  std::vector<char> none(A.num_vertices(), 0);
  internal::Level_set_tracer tracer(A, S.coordinates, none);
  tracer.snap_to_zeros = false;
  int total = 0, closed = 0;
  double longest = 0;
  for (std::size_t i = 0; i < S.cells.pieces.size(); i += 3) {
    Leaf leaf;
    if (!leaf_through_piece(tracer, S.coordinates, S.cells.pieces[i], leaf)) continue;
    ++total;
    closed += leaf.end == Leaf_end::closed;
    longest = std::max(longest, leaf.length);
  }
  EXPECT_GT(total, 1000);
  EXPECT_GT(closed, total / 2);
  // a leaf of a cylinder is about as long as the critical loops that bound it
  EXPECT_LT(longest, critical_length) << "critical graph " << critical_length;
}

TEST(Decomposition, TorusAndAnnulusHaveOneClosedLeafCell) {
  Surface_mesh t = mesh_file("torus.obj");
  auto St = decompose_surface(t);
  EXPECT_EQ(St.zeros.zeros.size(), 0u);
  ASSERT_EQ(St.cells.cells.size(), 1u);
  EXPECT_EQ(St.cells.cells[0].kind, Cell_kind::cylinder);
  Surface_mesh b = mesh_file("blade.off");
  auto Sb = decompose_surface(b);
  ASSERT_EQ(Sb.cells.cells.size(), 1u);
  EXPECT_EQ(Sb.cells.cells[0].kind, Cell_kind::ring);
}

TEST(Decomposition, RandomCoefficientsTerminate) {
  Surface_mesh m = donut(8000);
  std::mt19937 rng(7);
  std::normal_distribution<double> N(0, 1);
  for (int trial = 0; trial < 3; ++trial) {
    Decomposition_options o;
    o.phi.coefficients = Eigen::MatrixXd(3, 3);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) o.phi.coefficients(i, j) = N(rng);
    auto S = decompose_surface(m, o); // must return (every trace is bounded)
    EXPECT_NEAR(S.cells.total_area, S.topology.area, 1e-9 * S.topology.area);
  }
}

// The quick slice of the robustness suite (test/robustness/robustness_suite.cpp runs
// 200 cases): the first 20 cases of robustness_cases.h, seeded random domains with
// 1-12 holes (circles, convex polygons, thin rectangles, some nearly touching, four
// with vertex noise) and two perturbed, shuffled shared meshes. Theory with an SPD C:
// zeros of total order 2h - 2 and 3h - 3 strips for h >= 2 holes, one closed-leaf cell
// for h = 1; a perturbed mesh has the zeros and cells of the clean one.
TEST(Decomposition, RandomDomainsMatchTheory) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const CGAL_QD_robustness::Case c = CGAL_QD_robustness::make_case(seed, CGAL_QD_TEST_DATA_DIR);
    const auto S = decompose_surface(c.mesh);
    EXPECT_TRUE(CGAL_QD_robustness::matches_theory(c, S))
        << "seed " << seed << " (" << c.kind << ", " << c.holes << " holes): " << S.zeros.total_order() << " zeros, "
        << S.cells.cells.size() << " cells, theory " << c.expected_order << "/" << c.expected_cells;
    double area = 0, mesh_area = 0;
    for (const Cell& cell : S.cells.cells) area += cell.area;
    for (double a : S.arrays().area) mesh_area += a;
    EXPECT_NEAR(area, mesh_area, 1e-9 * mesh_area) << "seed " << seed; // the cells partition the domain
  }
}

// Robustness seed 141 (5 holes) meshed for the tool: next to a zero, a vertex of
// index -1 beside one of index +2 (a simple zero spread over two vertices). Cancelling
// them as a whole dipole lost the zero (7 of 8, 10 strips of 12); the net order +1
// stays, where the discrete square root branches.
TEST(Decomposition, ADipoleThatOvershootsKeepsItsNetZero) {
  const CGAL_QD_robustness::Case c = CGAL_QD_robustness::make_case(141, CGAL_QD_TEST_DATA_DIR, 20000, true);
  ASSERT_EQ(c.holes, 5);
  const auto S = decompose_surface(c.mesh);
  EXPECT_EQ(S.zeros.total_order(), 8);
  EXPECT_FALSE(S.zeros.dipole_artefacts.empty()); // (the case still has the dipole it tests)
  EXPECT_TRUE(CGAL_QD_robustness::matches_theory(c, S)) << S.cells.cells.size() << " cells";
  for (const Zero& z : S.zeros.zeros) EXPECT_EQ(z.order, 1);
}

namespace {
// A solver of its own type that counts its factorizations: proves that the named
// parameter reaches every stage that factors.
struct Counting_solver {
  using Traits = CGAL::Eigen_solver_traits<Eigen::SimplicialLLT<CGAL::Eigen_sparse_matrix<double>::EigenType>>;
  using Matrix = Traits::Matrix;
  using Vector = Traits::Vector;
  using NT = Traits::NT;
  std::shared_ptr<int> factorizations = std::make_shared<int>(0);
  Traits traits;
  bool factor(const Matrix& A, NT& D) {
    ++*factorizations;
    return traits.factor(A, D);
  }
  bool linear_solver(const Vector& b, Vector& x) { return traits.linear_solver(b, x); }
};
} // namespace

TEST(Decomposition, SparseLinearSolverReachesEveryFactorization) {
  // Another solver (Cholesky LLt instead of LDLt) gives the same decomposition, and
  // each stage that factors (harmonic forms, natural coordinates) used it.
  const Surface_mesh m = donut(8000);
  const auto D = decompose_surface(m);
  Counting_solver solver;
  const auto S = decompose_surface(m, {}, CGAL::parameters::sparse_linear_solver(solver));
  EXPECT_GE(*solver.factorizations, 2);
  expect_strip_decomposition(S, 4, 6);
  ASSERT_EQ(S.harmonic.edge_value.size(), D.harmonic.edge_value.size());
  for (std::size_t k = 0; k < D.harmonic.edge_value.size(); ++k)
    for (std::size_t e = 0; e < D.harmonic.edge_value[k].size(); ++e)
      ASSERT_NEAR(S.harmonic.edge_value[k][e], D.harmonic.edge_value[k][e], 1e-8) << "form " << k << ", edge " << e;
  // The cut follows Phi, which may differ in the last bits; on the same forms, zeros and
  // Phi the coordinates from the other solver agree, and its call is counted.
  const int before = *solver.factorizations;
  const auto N = compute_natural_coordinates(D.arrays(), D.harmonic, D.phi.phi, D.zeros, nullptr, solver);
  EXPECT_EQ(*solver.factorizations, before + 1);
  ASSERT_EQ(N.h.size(), D.coordinates.h.size());
  for (std::size_t w = 0; w < N.h.size(); ++w) {
    ASSERT_NEAR(N.h[w], D.coordinates.h[w], 1e-8) << "wedge " << w;
    ASSERT_NEAR(N.r[w], D.coordinates.r[w], 1e-8) << "wedge " << w;
  }
}
