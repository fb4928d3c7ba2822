// Stages 9-11: Euler tour, lanes, one continuous coverage path, measured on the output.
#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/coverage_path.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/default_types.h>
#include <CGAL_QD/euler_tour.h>
#include <CGAL_QD/boustrophedon.h>
#include <CGAL_QD/flat_differential.h>
#include <CGAL_QD/internal/run_order.h>
#include <CGAL_QD/internal/sub_strips.h>
#include <CGAL_QD/islands.h>
#include <CGAL_QD/mesh_io.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/path_io.h>
#include <CGAL_QD/point_coverage.h>
#include <CGAL_QD/polygon_domain.h>
#include <CGAL_QD/synthetic_domains.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/box_intersection_d.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <gtest/gtest.h>

#include <numeric>
#include <random>

#include "test_data.h"
#include "robustness/robustness_cases.h"

using namespace CGAL_QD;

namespace {

using CGAL_QD_test::data;
using CGAL_QD_test::mesh_file;

// A mesh whose edges are longer than the tool radius does not resolve the tool's
// clearance curve or its lanes' spacing; such inputs are remeshed first.
Surface_mesh remeshed(Surface_mesh m, double edge) {
  CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(m), edge, m);
  m.collect_garbage();
  return m;
}

struct Expectation {
  double min_coverage;     // measured on the output path (DESIGN.md §4)
  bool flat_projection;    // the xy projection is injective (planar domain or height field)
  // fraction of the length where the tool disk leaves the domain by more than 1e-3 delta;
  // measured up to 8e-5 (hops between a lane end and a mesh vertex of a routed turn)
  double max_tool_outside = 2e-4;
  // closest approach to the boundary allowed, as a fraction of the clearance below it.
  // Curved surfaces: the straight hop between a point on the clearance curve and the
  // mesh vertex a routed turn starts from cuts the corner of one face (measured on the
  // shark: 0.989 of the clearance at one turn, 1e-5 of the length).
  double clearance_tolerance = 0.01;
  // issue 10: the spacing was kept everywhere and no lane end was joined straight
  bool no_spacing_warnings = false;
};

// Smallest distance from the path to the boundary edges, relative to the clearance,
// and the fraction of the length closer than clearance·(1 − tol). Independent of the
// planner's distance code: a CGAL AABB tree of the border edges.
template <class Mesh>
void expect_clearance(const Mesh& m, const Coverage_path& path, double clearance, double tol, const char* name) {
  using Segment = Kernel::Segment_3;
  std::vector<Segment> border;
  for (auto h : halfedges(m))
    if (is_border(h, m)) border.emplace_back(get(CGAL::vertex_point, m, source(h, m)), get(CGAL::vertex_point, m, target(h, m)));
  if (border.empty()) return;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_segment_primitive<Kernel, std::vector<Segment>::const_iterator>>>;
  Tree tree(border.begin(), border.end());
  tree.accelerate_distance_queries();
  double worst = 1e300, short_length = 0, total = 0;
  std::size_t worst_at = 0;
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
    if (!path.has_segment(i)) continue;
    const auto& a = path.points[i];
    const auto& b = path.points[i + 1];
    const double len = std::sqrt(CGAL::squared_distance(a, b));
    const int n = std::max(1, int(std::ceil(len / (0.05 * clearance))));
    for (int k = 0; k <= n; ++k) {
      const double d = std::sqrt(tree.squared_distance(a + (double(k) / n) * (b - a)));
      if (d < worst) { worst = d; worst_at = i; }
      if (k < n && d < clearance * (1 - tol)) short_length += len / n;
    }
    total += len;
  }
  std::cout << name << ": closest approach " << worst / clearance << " x clearance, "
            << 100 * short_length / total << " % of the length closer than (1 - " << tol << ") x clearance; closest on a "
            << to_string(path.tags[worst_at]) << " at point " << worst_at << "\n";
  EXPECT_GE(worst, clearance * (1 - tol)) << name;
}

// Lane runs longer than ten tool radii that lie (95 % of their length) within c + delta
// of the boundary: the perimeter pass sweeps that band, so such a lane is redundant
// (once, a field got a last lane all along its side there).
template <class Mesh>
std::size_t lanes_inside_the_perimeter_band(const Mesh& m, const Coverage_path& path, double radius) {
  using Segment = Kernel::Segment_3;
  std::vector<Segment> border;
  for (auto h : halfedges(m))
    if (is_border(h, m)) border.emplace_back(get(CGAL::vertex_point, m, source(h, m)), get(CGAL::vertex_point, m, target(h, m)));
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_segment_primitive<Kernel, std::vector<Segment>::const_iterator>>>;
  Tree tree(border.begin(), border.end());
  tree.accelerate_distance_queries();
  const double band = 2 * radius; // clearance (= radius) + radius
  std::size_t hugging = 0;
  double run = 0, inside = 0;
  auto close_run = [&] {
    if (run > 10 * radius && inside > 0.95 * run) ++hugging;
    run = inside = 0;
  };
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
    if (path.tags[i] != Path_tag::lane || path.tags[i + 1] != Path_tag::lane || !path.has_segment(i)) { close_run(); continue; }
    const auto& a = path.points[i];
    const auto& b = path.points[i + 1];
    const double len = std::sqrt(CGAL::squared_distance(a, b));
    run += len;
    if (std::sqrt(tree.squared_distance(CGAL::midpoint(a, b))) < band) inside += len;
  }
  close_run();
  return hugging;
}

// No two lane segments cross (exact predicates on the xy projection); segments that
// share an end point (consecutive ones, the closing point of a loop) do not count.
void expect_lanes_do_not_cross(const Coverage_path& path, const char* name) {
  using P2 = Kernel::Point_2;
  using Box = CGAL::Box_intersection_d::Box_with_handle_d<double, 2, std::size_t, CGAL::Box_intersection_d::ID_EXPLICIT>;
  std::vector<Box> boxes;
  auto p2 = [&](std::size_t i) { return P2(path.points[i].x(), path.points[i].y()); };
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i)
    if (path.has_segment(i) && path.tags[i] == Path_tag::lane && p2(i) != p2(i + 1))
      boxes.emplace_back(p2(i).bbox() + p2(i + 1).bbox(), i);
  std::size_t crossings = 0;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
    const std::size_t i = a.handle(), j = b.handle();
    const P2 a0 = p2(i), a1 = p2(i + 1), b0 = p2(j), b1 = p2(j + 1);
    if (a0 == b0 || a0 == b1 || a1 == b0 || a1 == b1) return;
    if (CGAL::do_intersect(Kernel::Segment_2(a0, a1), Kernel::Segment_2(b0, b1))) {
      if (crossings < 5) std::cout << name << ": lanes cross at segments " << i << " and " << j << " near " << a0 << "\n";
      ++crossings;
    }
  });
  EXPECT_EQ(crossings, 0u) << name << ": lane segments that cross";
}

// Consecutive points lie on one face or on two faces sharing a vertex.
template <class Mesh>
void expect_steps_on_adjacent_faces(const Mesh& m, const Coverage_path& path, const char* name) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;
  Tree tree;
  PMP::build_AABB_tree(m, tree);
  std::vector<typename boost::graph_traits<Mesh>::face_descriptor> face(path.points.size());
  for (std::size_t i = 0; i < path.points.size(); ++i) face[i] = PMP::locate_with_AABB_tree(path.points[i], tree, m).first;
  // p may sit on an edge or a vertex of its located face, so the next point must lie
  // on a face sharing a vertex with it (within rounding)
  double scale = 0;
  for (auto v : vertices(m)) scale = std::max(scale, std::abs(get(CGAL::vertex_point, m, v).x()) + std::abs(get(CGAL::vertex_point, m, v).y()) + std::abs(get(CGAL::vertex_point, m, v).z()));
  const double eps2 = 1e-16 * scale * scale;
  auto triangle = [&](auto g) {
    auto h = halfedge(g, m);
    return Kernel::Triangle_3(get(CGAL::vertex_point, m, source(h, m)), get(CGAL::vertex_point, m, target(h, m)),
                              get(CGAL::vertex_point, m, target(next(h, m), m)));
  };
  auto next_point_nearby = [&](std::size_t i) {
    for (auto v : vertices_around_face(halfedge(face[i], m), m))
      for (auto g : faces_around_target(halfedge(v, m), m))
        if (g != boost::graph_traits<Mesh>::null_face() && CGAL::squared_distance(path.points[i + 1], triangle(g)) <= eps2)
          return true;
    return false;
  };
  std::size_t jumps = 0;
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i)
    if (path.has_segment(i) && !next_point_nearby(i)) {
      if (jumps < 3) std::cout << name << ": jump at point " << i << " (" << to_string(path.tags[i]) << ")\n";
      ++jumps;
    }
  EXPECT_EQ(jumps, 0u) << name << ": steps between faces that share no vertex";
}

// Plans, measures and checks what must hold on every domain.
// With islands, `decomposed` is the domain with the islands meshed through and `m`
// the domain itself; otherwise both are the same mesh.
template <class Mesh>
Coverage_measures plan_and_check(const Mesh& m, double radius, Expectation e, const char* name,
                                 Lane_direction direction = Lane_direction::automatic,
                                 Lane_density density = Lane_density::need, const Mesh* decomposed = nullptr,
                                 const std::vector<std::vector<Point_2>>& islands = {},
                                 Strip_sweep sweep = Strip_sweep::automatic,
                                 const Decomposition_options& decomposition = {},
                                 const std::vector<std::size_t>& island_faces = {}, Coverage_plan* plan = nullptr) {
  auto S = decompose_surface(decomposed ? *decomposed : m, decomposition);
  Coverage_options o;
  o.radius = radius;
  o.strip_sweep = sweep;
  o.lane_direction = direction;
  o.lane_density = density;
  o.islands = islands;
  o.island_faces = island_faces;
  if (decomposed) // the safety net checks the points the coverage is checked on
    for (auto v : vertices(m)) o.check_points.push_back(get(CGAL::vertex_point, m, v));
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
  const Point_coverage pc = check_point_coverage(m, P.path, radius, 0.01);
  std::cout << name << ": " << P.lanes << " lanes, " << P.lane_direction << "; coverage " << M.coverage_rate << " overlap " << M.overlap_rate << " length ratio "
            << M.length_ratio << " turns " << M.turns << " tool outside " << M.length_tool_outside / M.length
            << "; points " << pc.points << " unreachable " << pc.unreachable << " missed " << pc.uncovered_reachable
            << " worst gap " << pc.worst_reachable_gap / radius << " delta\n";
  for (const auto& w : P.warnings) std::cout << name << ": warning: " << w << "\n";
  for (std::size_t c = 0; c < P.cells.size(); ++c)
    std::cout << name << ": cell " << c << " kind " << int(P.cells[c].kind) << " lanes " << P.cells[c].lanes << " transversal "
              << P.cells[c].transversal_length << (P.cells[c].closed_transversal ? " closed" : "") << " visits " << P.cells[c].visits << "\n";
  if (const char* dir = std::getenv("CGAL_QD_TEST_DUMP")) { // for looking at a failure
    write_path(std::string(dir) + "/" + name + ".csv", P.path);
    Coverage_path missed;
    for (const auto& q : pc.missed) missed.push_back(q);
    if (!missed.empty()) write_path(std::string(dir) + "/" + name + "_missed.csv", missed);
  }
  EXPECT_GE(M.coverage_rate, e.min_coverage) << name;
  EXPECT_EQ(pc.uncovered_reachable, 0u) << name;
  if (e.no_spacing_warnings) {
    for (const std::string& w : P.warnings) {
      EXPECT_TRUE(w.find("could not be kept") == std::string::npos && w.find("joined straight") == std::string::npos)
          << name << ": " << w;
    }
  }
  EXPECT_LT(M.length_outside_domain, 1e-3 * M.length) << name;
  EXPECT_LE(M.length_tool_outside, e.max_tool_outside * M.length) << name;
  expect_clearance(m, P.path, radius, e.clearance_tolerance, name);
  expect_steps_on_adjacent_faces(m, P.path, name);
  if (e.flat_projection) expect_lanes_do_not_cross(P.path, name);
  if (plan) *plan = std::move(P);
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
  auto M = plan_and_check(m, 0.15, {0.995, true, 2e-4, 0.01, true}, "donut");
  EXPECT_LT(M.length_ratio, 2.5);
}

// The plan is a property of the domain and the tool, not of the mesh: the donut meshed
// for the tool with three interior densities gives lengths within 5 % of each other.
// Before the transversal of a strip had to join its two zeros (lanes.h), the middle
// mesh took one that ran into the outer boundary short of a side, the safety net
// filled the band left between that side and the first lane, and the path was 2.14
// times the lower bound against 1.66 on the others.
TEST(CoveragePath, TheDonutsPlanDoesNotDependOnTheMesh) {
  std::vector<double> ratios;
  for (const std::size_t faces : {6000u, 8613u, 20000u}) {
    Polygon_meshing_options mo;
    mo.tool_radius = 0.15;
    mo.target_faces = faces;
    const Surface_mesh m = mesh_polygon_domain(three_hole_donut(), mo);
    const auto S = decompose_surface(m);
    Coverage_options o;
    o.radius = 0.15;
    const Coverage_plan P = plan_coverage_path(S, o);
    ratios.push_back(measure_coverage(m, P.path, 0.15).length_ratio);
    // the whole strips' lanes (interlaced: no sub-strips, whose windows may leave the
    // net a part to fill, as on the 8613-face mesh swept once)
    o.strip_sweep = Strip_sweep::interlaced;
    std::size_t extra = 0;
    for (const Cell_plan& c : plan_coverage_path(S, o).cells) extra += c.extra_transversals;
    EXPECT_EQ(extra, 0u) << faces << " faces: the safety net had to add lanes";
  }
  const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
  EXPECT_LT(*hi, 1.05 * *lo) << "length ratios " << ratios[0] << ", " << ratios[1] << ", " << ratios[2];
}

// Partial lanes (DESIGN.md §3b, remedy 1): where the leaves of a strip converge, a
// lane is kept only where its neighbours leave a gap above 2 delta (1 - m). Every
// guarantee of plan_and_check still holds (no reachable point missed), and the path
// is shorter with less overlap than with whole leaves.
TEST(CoveragePath, NeedBasedDensityIsShorterWithTheSameGuarantee) {
  Surface_mesh m = mesh_polygon_domain(three_hole_donut());
  const Surface_mesh* same = nullptr;
  const auto full = plan_and_check(m, 0.15, {0.995, true}, "donut full density", Lane_direction::horizontal,
                                   Lane_density::full, same, {}, Strip_sweep::interlaced);
  const auto need = plan_and_check(m, 0.15, {0.995, true}, "donut need density", Lane_direction::horizontal,
                                   Lane_density::need, same, {}, Strip_sweep::interlaced);
  EXPECT_LT(need.length, 0.95 * full.length);
  // Swept once, whole leaves gain more (their turns become one gap long, where the
  // partial lanes' ends already were): with the sweep chosen, 483 against 474.
  const auto full_once = plan_and_check(m, 0.15, {0.995, true}, "donut full density, swept once",
                                        Lane_direction::horizontal, Lane_density::full, same, {}, Strip_sweep::once);
  const auto need_once = plan_and_check(m, 0.15, {0.995, true}, "donut need density, swept once",
                                        Lane_direction::horizontal, Lane_density::need, same, {}, Strip_sweep::once);
  EXPECT_LT(need_once.length, full_once.length);
  // The overlap stays as it was (measured 58.67 % both ways): the dropped parts
  // overlapped, but so do the turns at the new lane ends.
  EXPECT_LT(need.overlap_rate, full.overlap_rate + 0.005);
  auto S = decompose_surface(m);
  Coverage_options o;
  o.radius = 0.15;
  o.lane_direction = Lane_direction::horizontal;
  const Coverage_plan P = plan_coverage_path(S, o);
  std::size_t partial = 0;
  for (const Cell_plan& c : P.cells) {
    partial += c.partial_lanes;
    EXPECT_LE(c.lane_length_kept, 1.0);
  }
  EXPECT_GT(partial, 0u); // the donut's strips converge at the holes
}

// Lane ends at the inner edge of the perimeter pass's swath (Coverage_options::
// short_lane_ends): the band between the clearance curve and that edge is swept
// once, by the pass, not again by every lane end. Every guarantee of plan_and_check
// holds with it (the default, ThreeHoleDonut), no reachable point is missed, and the
// path is shorter (measured: 8.7 %, 1.812 -> 1.655 x the lower bound).
TEST(CoveragePath, ShortLaneEndsLeaveTheBandToThePass) {
  Surface_mesh m = mesh_polygon_domain(three_hole_donut());
  const auto S = decompose_surface(m);
  Coverage_options o;
  o.radius = 0.15;
  const Coverage_plan short_ends = plan_coverage_path(S, o);
  o.short_lane_ends = false;
  const Coverage_plan long_ends = plan_coverage_path(S, o);
  const double a = measure_coverage(m, short_ends.path, 0.15).length, b = measure_coverage(m, long_ends.path, 0.15).length;
  std::cout << "short lane ends " << a << ", ends on the clearance curve " << b << "\n";
  EXPECT_LT(a, 0.95 * b);
  EXPECT_EQ(check_point_coverage(m, short_ends.path, 0.15, 0.01).uncovered_reachable, 0u);
  EXPECT_EQ(check_point_coverage(m, long_ends.path, 0.15, 0.01).uncovered_reachable, 0u);
}

TEST(CoveragePath, LaneDirections) {
  Surface_mesh m = mesh_polygon_domain(three_hole_donut());
  const auto h = plan_and_check(m, 0.15, {0.995, true}, "donut horizontal", Lane_direction::horizontal);
  const auto v = plan_and_check(m, 0.15, {0.995, true}, "donut vertical", Lane_direction::vertical);
  const auto a = plan_and_check(m, 0.15, {0.995, true}, "donut automatic", Lane_direction::automatic);
  std::cout << "turns: horizontal " << h.turns << ", vertical " << v.turns << ", automatic " << a.turns << "\n";
  // the automatic choice keeps the shorter plan
  EXPECT_LE(a.length, std::min(h.length, v.length) * (1 + 1e-9));
  // On the four-hole domain vertical lanes pay off in turns in some strips (measured:
  // 346 turns against 490 with horizontal lanes everywhere), but the path is longer
  // (2.22 against 2.01 times the bound): the default objective keeps the horizontal
  // plan, `Path_objective::turns` the mixed one.
  Surface_mesh f = mesh_polygon_domain(four_hole_domain());
  auto S = decompose_surface(f);
  Coverage_options o;
  o.radius = 0.15;
  o.lane_direction = Lane_direction::horizontal;
  const Coverage_plan H = plan_coverage_path(S, o);
  o.lane_direction = Lane_direction::automatic;
  const Coverage_plan L = plan_coverage_path(S, o);
  EXPECT_LE(L.path.length(), H.path.length() * (1 + 1e-9));
  o.objective = Path_objective::turns;
  const Coverage_plan T = plan_coverage_path(S, o);
  EXPECT_EQ(T.lane_direction, "mixed");
  EXPECT_LT(measure_coverage(f, T.path, 0.15).turns, 0.8 * measure_coverage(f, H.path, 0.15).turns);
}

// Strips on the tour swept once (every lane on the first crossing, the second a
// transfer) or interlaced (the paper's): both keep every guarantee of plan_and_check,
// and the automatic choice keeps the shorter path.
TEST(CoveragePath, StripsSweptOnceOrInterlaced) {
  Surface_mesh m = mesh_polygon_domain(three_hole_donut());
  for (const Strip_sweep sweep : {Strip_sweep::interlaced, Strip_sweep::once})
    plan_and_check(m, 0.15, {0.995, true}, sweep == Strip_sweep::once ? "donut swept once" : "donut interlaced",
                   Lane_direction::automatic, Lane_density::need, static_cast<const Surface_mesh*>(nullptr), {}, sweep);
  auto S = decompose_surface(m);
  Coverage_options o;
  o.radius = 0.15;
  double length[3];
  const Strip_sweep sweeps[3] = {Strip_sweep::interlaced, Strip_sweep::once, Strip_sweep::automatic};
  std::string kept;
  for (int k = 0; k < 3; ++k) {
    o.strip_sweep = sweeps[k];
    const Coverage_plan P = plan_coverage_path(S, o);
    length[k] = P.path.length();
    if (k < 2) {
      EXPECT_EQ(P.strip_sweep, k == 0 ? "interlaced" : "once");
    } else {
      kept = P.strip_sweep;
    }
    // swept once: every lane of a strip on the tour is driven on its first crossing
    if (k == 1) {
      for (int pass : P.segment_pass) EXPECT_NE(pass, 1);
    }
  }
  EXPECT_DOUBLE_EQ(length[2], std::min(length[0], length[1]));
  EXPECT_EQ(kept, length[1] < length[0] ? "once" : "interlaced");
  std::cout << "donut: interlaced " << length[0] << ", once " << length[1] << "\n";
}

// The mesh without the faces `dropped` (indices in faces(mesh)): the same
// triangulation as the decomposed mesh, so that the path's steps can be checked face
// by face.
Surface_mesh without_faces(const Surface_mesh& filled, const std::vector<std::size_t>& dropped) {
  std::vector<char> drop(filled.number_of_faces(), 0);
  for (std::size_t f : dropped) drop[f] = 1;
  std::vector<Point_3> points;
  std::vector<std::size_t> index(filled.number_of_vertices(), std::size_t(-1)); // only the vertices of kept faces
  std::vector<std::array<std::size_t, 3>> triangles;
  std::size_t face_index = 0;
  for (auto f : filled.faces()) {
    if (drop[face_index++]) continue;
    std::array<std::size_t, 3> t;
    int k = 0;
    for (auto v : vertices_around_face(filled.halfedge(f), filled)) t[k++] = v.idx();
    for (std::size_t& v : t) {
      if (index[v] == std::size_t(-1)) {
        index[v] = points.size();
        points.push_back(filled.point(Surface_mesh::Vertex_index(Surface_mesh::size_type(v))));
      }
      v = index[v];
    }
    triangles.push_back(t);
  }
  Surface_mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, m);
  return m;
}

// The domain without the faces inside the islands.
Surface_mesh without_islands(const Surface_mesh& filled, const std::vector<std::vector<Point_2>>& islands) {
  std::vector<std::size_t> dropped;
  std::size_t index = 0;
  for (auto f : filled.faces()) {
    double x = 0, y = 0;
    for (auto v : vertices_around_face(filled.halfedge(f), filled)) {
      x += filled.point(v).x() / 3;
      y += filled.point(v).y() / 3;
    }
    bool inside = false;
    for (const auto& ring : islands)
      inside = inside || CGAL::bounded_side_2(ring.begin(), ring.end(), Point_2(x, y), Kernel()) == CGAL::ON_BOUNDED_SIDE;
    if (inside) dropped.push_back(index);
    ++index;
  }
  return without_faces(filled, dropped);
}

// Small obstacles as islands (DESIGN.md §3b, remedy 3) on the two real fields: the
// obstacles no longer draw the leaves, the field is one disk whose rectangle-map
// corners are chosen for even lanes, and the path goes round the islands. Every
// guarantee of plan_and_check holds on the domain with its obstacles.
// A real field with its small obstacles as islands, meshed for a tool radius of 1.5:
// the domain with the islands meshed through (what is decomposed) and without them.
struct Field {
  Island_split split;
  Surface_mesh filled, domain;
};
Field field_with_islands(const char* file) {
  const Polygon_domain d = read_polygon_domain(data(file));
  Field F;
  F.split = split_islands(d, 0.1 * outer_diameter(d));
  Polygon_meshing_options mo;
  mo.constraint_rings = F.split.islands;
  mo.tool_radius = 1.5; // edges of 0.75 near the boundary and the islands
  F.filled = mesh_polygon_domain(F.split.domain, mo);
  F.domain = without_islands(F.filled, F.split.islands);
  return F;
}

// The rectangle map across nl_field_188's C, whose leaves fan out of the notch: the
// corners chosen until session 16, now the candidate with the second-least lane
// excess (the map along the C has the least). The tests of layouts on a fanning
// field pin it.
Decomposition_options fan_across_the_c(const Surface_mesh& filled) {
  const Harmonic_one_forms H = decompose_surface(filled).harmonic;
  std::vector<std::size_t> order(H.disk_corner_spreads.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return H.disk_corner_spreads[a] < H.disk_corner_spreads[b];
  });
  Decomposition_options d;
  if (order.size() >= 2) d.forms.disk_corners.assign(H.disk_corner_sets[order[1]].begin(), H.disk_corner_sets[order[1]].end());
  EXPECT_EQ(d.forms.disk_corners.size(), 4u);
  return d;
}

// The flat foliation (flat_differential.h) on nl_field_188, the C-shaped field whose
// harmonic lanes follow the C: the field inside a rectangle along the sweep
// direction, its outside and its obstacles islands. The rectangle holds the field
// with the margin, the faces kept are the field (their area is the field's, on two
// mesh types), every lane is straight across the sweep, every guarantee of
// plan_and_check holds, and the path is within 5 % of the boustrophedon baseline's
// (measured: 3301 against 3258 m at 0 degrees, 1.24 x the lower bound; the harmonic
// foliation's best is 1.39).
TEST(FlatFoliation, StraightLanesAcrossTheSweepOnARealField) {
  const Polygon_domain field = read_polygon_domain(data("nl_field_188_obstacles.wkt"));
  const double delta = 1.5;
  const std::vector<double> angles = flat_sweep_angles(field, delta, delta, 2);
  ASSERT_EQ(angles.size(), 2u);
  EXPECT_GE(internal::bcd_angle_gap(angles[0], angles[1]), 5.0);
  double area = std::abs(CGAL::polygon_area_2(field.outer.begin(), field.outer.end(), Kernel()));
  for (const auto& h : field.holes) area -= std::abs(CGAL::polygon_area_2(h.begin(), h.end(), Kernel()));
  Polygon_meshing_options mo;
  mo.tool_radius = delta;
  const double bcd = boustrophedon_coverage(field.outer, field.holes, delta).path.length();
  double best = 1e300;
  for (double angle : angles) {
    const std::string name = "nl flat " + std::to_string(angle);
    const Flat_enclosure E = flat_enclosure(field, angle, 2 * delta);
    ASSERT_EQ(E.rings.size(), 1 + field.holes.size());
    const double pi = 3.14159265358979323846, a = angle * pi / 180;
    const Kernel::Vector_2 along(std::cos(a), std::sin(a));
    const auto& R = E.rectangle.outer;
    ASSERT_EQ(R.size(), 4u);
    EXPECT_NEAR(std::abs((R[1] - R[0]) * along) / std::sqrt(CGAL::to_double((R[1] - R[0]).squared_length())), 1, 1e-12);
    for (const Point_2& p : field.outer) { // every point 2 delta inside every side
      for (int k = 0; k < 4; ++k) {
        const Kernel::Vector_2 side = R[(k + 1) % 4] - R[k], to_p = p - R[k];
        const double inside = (side.x() * to_p.y() - side.y() * to_p.x()) / std::sqrt(side.squared_length());
        EXPECT_GE(inside, 2 * delta - 1e-9) << name;
      }
    }
    Polygon_meshing_options ro = mo;
    ro.constraint_rings = E.rings;
    const Surface_mesh rect = mesh_polygon_domain(E.rectangle, ro);
    const std::vector<std::size_t> outside = faces_outside_domain(rect, field);
    std::vector<char> is_outside(rect.number_of_faces(), 0);
    for (std::size_t f : outside) is_outside[f] = 1;
    double kept = 0;
    std::size_t index = 0;
    for (auto f : faces(rect)) {
      if (!is_outside[index++]) kept += CGAL::Polygon_mesh_processing::face_area(f, rect);
    }
    EXPECT_NEAR(kept, area, 1e-6 * area) << name;
    CGAL::Polyhedron_3<Kernel> poly; // the same faces through another FaceGraph
    CGAL::copy_face_graph(rect, poly);
    EXPECT_EQ(faces_outside_domain(poly, field), outside) << name;

    // (checked on the free space: the same triangulation as the plan's, so that its
    // steps can be checked face by face; the field's own mesh is another)
    const Surface_mesh free_space = without_faces(rect, outside);
    Coverage_plan plan;
    const auto M = plan_and_check(free_space, delta, {0.995, true, 2e-4, 0.01, true}, name.c_str(), Lane_direction::automatic,
                                  Lane_density::need, &rect, {}, Strip_sweep::automatic, {}, outside, &plan);
    const Kernel::Vector_2 lane(-std::sin(a), std::cos(a));
    std::size_t lane_segments = 0, bent = 0;
    for (std::size_t i = 0; i + 1 < plan.path.points.size(); ++i) {
      if (!plan.path.has_segment(i) || plan.path.tags[i] != Path_tag::lane) continue;
      const Point_3 &p = plan.path.points[i], &q = plan.path.points[i + 1];
      const double dx = q.x() - p.x(), dy = q.y() - p.y(), l = std::hypot(dx, dy);
      if (l < 0.1 * delta) continue; // (a lane's last piece to its cut point)
      ++lane_segments;
      if (std::abs(dx * lane.y() - dy * lane.x()) / l > std::sin(pi / 180)) ++bent;
    }
    EXPECT_GT(lane_segments, 100u) << name;
    EXPECT_EQ(bent, 0u) << name << ": lane segments more than a degree off the lane direction";
    best = std::min(best, M.length);
  }
  EXPECT_LE(best, 1.05 * bcd) << "flat foliation " << best << " against the boustrophedon's " << bcd;
}

TEST(CoveragePath, FieldsWithIslands) {
  struct Case { const char* file; std::size_t islands; double max_ratio; };
  // (measured at session 7: 1.30 and 1.60; at session 6: 1.37 and 1.78)
  for (const Case& c : {Case{"ee_field_103_obstacles.wkt", 3, 1.40}, Case{"nl_field_188_obstacles.wkt", 2, 1.72}}) {
    const Field F = field_with_islands(c.file);
    const Island_split& split = F.split;
    const Surface_mesh& filled = F.filled;
    const Surface_mesh& m = F.domain;
    ASSERT_EQ(split.islands.size(), c.islands) << c.file;
    EXPECT_TRUE(split.domain.holes.empty()) << c.file;
    ASSERT_EQ(compute_topology(m).holes(), c.islands) << c.file;
    const auto M = plan_and_check(m, 1.5, {0.995, true, 2e-4, 0.01, true}, c.file, Lane_direction::automatic,
                                  Lane_density::need, &filled, split.islands);
    EXPECT_LT(M.length_ratio, c.max_ratio) << c.file;
  }
}

// Sub-strips (DESIGN.md §3b, remedy 1): a field whose leaves fan out from a notch (the
// rectangle map across nl_field_188's C, pinned: the map along it is chosen now) is
// split along Re xi where the lanes it needs change, each part spaced on its own. The
// guarantees of plan_and_check hold; the path is shorter than with partial lanes
// alone (measured: 5.4 % at session 7; 2.1 % at session 9, since the lanes of both
// end short of the clearance curve and the split saves less lane than it did); and
// no lane runs inside the band the perimeter pass sweeps.
TEST(CoveragePath, SubStripsShortenAFanningField) {
  const Field F = field_with_islands("nl_field_188_obstacles.wkt");
  const Island_split& split = F.split;
  const Surface_mesh& filled = F.filled;
  const Surface_mesh& m = F.domain;
  const Decomposition_options fan = fan_across_the_c(filled);
  const auto partial = plan_and_check(m, 1.5, {0.995, true, 2e-4, 0.01, true}, "nl partial lanes",
                                      Lane_direction::horizontal, Lane_density::partial, &filled, split.islands,
                                      Strip_sweep::automatic, fan);
  const auto need = plan_and_check(m, 1.5, {0.995, true, 2e-4, 0.01, true}, "nl sub-strips",
                                   Lane_direction::horizontal, Lane_density::need, &filled, split.islands,
                                   Strip_sweep::automatic, fan);
  EXPECT_LT(need.length, 0.99 * partial.length);
  Coverage_options o;
  o.radius = 1.5;
  o.islands = split.islands;
  o.lane_direction = Lane_direction::horizontal;
  const auto S = decompose_surface(filled, fan);
  const Coverage_plan P = plan_coverage_path(S, o);
  ASSERT_EQ(P.cells.size(), 1u); // a disk: the obstacles are islands
  EXPECT_GE(P.cells[0].sub_strips, 2u);
  EXPECT_EQ(lanes_inside_the_perimeter_band(m, P.path, 1.5), 0u);
  o.objective = Path_objective::turns; // fewer turns asked: the strip stays whole
  EXPECT_EQ(plan_coverage_path(S, o).cells[0].sub_strips, 1u);
}

// The turn cost (Coverage_options::turn_cost) decides between the layouts the plan
// tries (lane directions, strip sweeps, sub-strips, run orders). On nl_field_188, with
// the rectangle map across its C, the length alone keeps a layout with many more
// turns than a cost of the radius per turn does (measured with the CLI: 428 against 254 turns, 1.45 against 1.53 times the
// lower bound); the default, a tenth of the radius, is a tie-break.
TEST(CoveragePath, TurnCostDecidesBetweenLayouts) {
  const Field F = field_with_islands("nl_field_188_obstacles.wkt");
  const auto S = decompose_surface(F.filled, fan_across_the_c(F.filled));
  Coverage_options o;
  o.radius = 1.5;
  o.islands = F.split.islands;
  o.turn_cost = 0;
  const Coverage_plan by_length = plan_coverage_path(S, o);
  o.turn_cost = 1.5;
  const Coverage_plan by_cost = plan_coverage_path(S, o);
  const std::size_t turns_by_length = internal::path_turns(by_length.path), turns_by_cost = internal::path_turns(by_cost.path);
  std::cout << "turn cost 0: " << by_length.path.length() << " long, " << turns_by_length << " turns; turn cost 1.5: "
            << by_cost.path.length() << " long, " << turns_by_cost << " turns\n";
  EXPECT_LT(double(turns_by_cost), 0.8 * double(turns_by_length));
  EXPECT_LT(by_length.path.length(), by_cost.path.length());
  o.turn_cost = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(plan_coverage_path(S, o), Error);
}

// The first and last lanes leave the band along the boundary to the perimeter pass:
// on a long field whose sides cross the leaves at a slant, the last lane once ran all
// along the side inside that band.
TEST(CoveragePath, NoLaneInsideThePerimeterBand) {
  const Field F = field_with_islands("ee_field_103_obstacles.wkt");
  const Island_split& split = F.split;
  const Surface_mesh& filled = F.filled;
  const Surface_mesh& m = F.domain;
  Coverage_options o;
  o.radius = 1.5;
  o.islands = split.islands;
  const Coverage_plan P = plan_coverage_path(decompose_surface(filled), o);
  EXPECT_EQ(lanes_inside_the_perimeter_band(m, P.path, 1.5), 0u);
  EXPECT_EQ(check_point_coverage(m, P.path, 1.5, 0.01).uncovered_reachable, 0u);
}

// The same field in slightly different units (scaled by 1.003, as between a lon/lat
// projection and a surveyed metric outline) gets the same plan up to a few percent:
// once it was 91 % coverage at one scale and a full path 55 % longer at the other.
TEST(CoveragePath, FieldPlanIsStableUnderASmallRescaling) {
  const Polygon_domain d = read_polygon_domain(data("ee_field_103_obstacles.wkt"));
  std::vector<double> lengths;
  for (double scale : {1.0, 1.003}) {
    Polygon_domain s = d;
    for (auto& p : s.outer) p = Point_2(scale * p.x(), scale * p.y());
    for (auto& h : s.holes)
      for (auto& p : h) p = Point_2(scale * p.x(), scale * p.y());
    const Island_split split = split_islands(s, 0.1 * outer_diameter(s));
    Polygon_meshing_options mo;
    mo.constraint_rings = split.islands;
    mo.tool_radius = 1.5;
    const Surface_mesh filled = mesh_polygon_domain(split.domain, mo);
    Coverage_options o;
    o.radius = 1.5;
    o.islands = split.islands;
    const Coverage_plan P = plan_coverage_path(decompose_surface(filled), o);
    const Coverage_measures M = measure_coverage(without_islands(filled, split.islands), P.path, 1.5);
    std::cout << "ee field scaled by " << scale << ": length " << M.length << " ratio " << M.length_ratio
              << " coverage " << M.coverage_rate << "\n";
    EXPECT_GE(M.coverage_rate, 0.995);
    lengths.push_back(M.length);
  }
  // Session 7 measured 2934 and 3060 (4.3 %): the lanes are the same up to scale, but
  // the runs that the islands cut are driven in another order, with one long transfer
  // across the field at one scale (the order of a cell's runs round its islands is
  // greedy, not a tour). Session 6 had 1.374 at both scales, with a lane along each
  // side inside the band the perimeter pass sweeps.
  EXPECT_LT(std::abs(lengths[1] / lengths[0] - 1), 0.05);
}

TEST(CoveragePath, FourHoleDomain) {
  Surface_mesh m = mesh_polygon_domain(four_hole_domain());
  plan_and_check(m, 0.15, {0.995, true, 2e-4, 0.01, true}, "four holes");
}

TEST(CoveragePath, TerrainWithThreeLakes) {
  Surface_mesh m = terrain_with_three_lakes(20000);
  plan_and_check(m, 1.5, {0.9, true}, "terrain");
}

TEST(CoveragePath, SharkOpenSurface) {
  // The part's edges (mean 0.032, up to 0.12) are longer than the tool radius; on
  // faces that long the clearance curve leaves and re-enters a face between its
  // corners (measured: the path came within 0.73 delta of the boundary).
  const double delta = 0.03;
  plan_and_check(remeshed(mesh_file("mech-holes-shark.off"), delta / 2), delta, {0.99, false, 2e-4, 0.015}, "shark");
}

TEST(CoveragePath, DiskAnnulusTorusGenusTwo) {
  plan_and_check(mesh_file("plane.off"), 0.03, {0.99, false}, "disk");
  plan_and_check(mesh_file("blade.off"), 1.0, {0.99, false}, "annulus");
  plan_and_check(mesh_file("torus.obj"), 0.1, {0.99, false}, "torus");
  plan_and_check(remeshed(mesh_file("eight.off"), 0.015), 0.03, {0.99, false}, "genus 2");
}

// Partial lanes on curved surfaces (open leaves: the terrain; closed leaves round the
// tubes of the genus-2 surface, thinned as the open lane round them): every guarantee
// of plan_and_check holds, and the path is shorter than with whole leaves (measured
// on these meshes: terrain 1.84 -> 1.65 x the lower bound, genus 2 4.35 -> 2.57).
TEST(CoveragePath, PartialLanesOnCurvedSurfaces) {
  const Surface_mesh terrain = terrain_with_three_lakes(20000);
  const Surface_mesh eight = remeshed(mesh_file("eight.off"), 0.015);
  const Surface_mesh* same = nullptr;
  struct Case { const Surface_mesh& m; double radius; Expectation e; const char* name; };
  for (const Case& c : {Case{terrain, 1.5, {0.9, true}, "terrain"}, Case{eight, 0.03, {0.99, false}, "genus 2"}}) {
    const auto full = plan_and_check(c.m, c.radius, c.e, c.name, Lane_direction::automatic, Lane_density::full, same);
    const auto need = plan_and_check(c.m, c.radius, c.e, c.name, Lane_direction::automatic, Lane_density::need, same);
    EXPECT_LT(need.length, 0.95 * full.length) << c.name;
    Coverage_options o;
    o.radius = c.radius;
    const Coverage_plan P = plan_coverage_path(decompose_surface(c.m), o);
    std::size_t partial = 0;
    for (const Cell_plan& cp : P.cells) partial += cp.partial_lanes;
    EXPECT_GT(partial, 0u) << c.name;
  }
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
    EXPECT_NEAR(l, whole / 3, 0.05 * whole / 3); // the issue allows 10 % between robots
  }
  EXPECT_NEAR(sum, whole, 1e-9 * whole);
  // the union is the one-robot path: robot r + 1 starts where robot r stopped; the
  // progress counts every cell, in order, then (automatic direction) the strips that
  // prefer vertical lanes once more, and ends with the lanes of the kept plan (the
  // mixed one, or the horizontal)
  o.robots = 1;
  std::vector<std::array<std::size_t, 3>> calls;
  o.progress = [&](std::size_t done, std::size_t cells, std::size_t lanes) { calls.push_back({done, cells, lanes}); };
  const Coverage_plan one_plan = plan_coverage_path(S, o);
  const Coverage_path& one = one_plan.path;
  const std::size_t nc = S.cells.cells.size();
  std::size_t strips = 0;
  for (const Cell& c : S.cells.cells) strips += c.kind == Cell_kind::strip;
  ASSERT_GE(calls.size(), nc);
  ASSERT_LE(calls.size(), nc + strips);
  for (std::size_t k = 0; k < calls.size(); ++k) {
    EXPECT_EQ(calls[k][0], k + 1);
    EXPECT_EQ(calls[k][1], k < nc ? nc : calls.size());
  }
  EXPECT_TRUE(calls.back()[2] == one_plan.lanes || calls[nc - 1][2] == one_plan.lanes);
  std::vector<Point_3> joined;
  for (std::size_t r = 0; r < 3; ++r) {
    const auto [b, e] = P.path.robot_range(r);
    if (r > 0) {
      EXPECT_EQ(P.path.points[b], joined.back());
    }
    joined.insert(joined.end(), P.path.points.begin() + b + (r > 0 ? 1 : 0), P.path.points.begin() + e);
  }
  EXPECT_EQ(joined, one.points);
}

// The lanes run on two threads (cells side by side; a field's single strip and its
// sub-strips), the measures too (bands of the sample grid): the results must be those
// of one thread, bit for bit, or the same input would give different files.
TEST(CoveragePath, ThreadsDoNotChangeThePlanOrItsMeasures) {
  Surface_mesh donut = mesh_polygon_domain(three_hole_donut());
  const auto D = decompose_surface(donut);
  const Field F = field_with_islands("nl_field_188_obstacles.wkt");
  const auto S = decompose_surface(F.filled);
  struct Case { const Surface_decomposition<Surface_mesh>* S; const Surface_mesh* mesh; double radius;
                std::vector<std::vector<Point_2>> islands; };
  for (const Case& c : {Case{&D, &donut, 0.2, {}}, Case{&S, &F.domain, 1.5, F.split.islands}}) {
    Coverage_options o;
    o.radius = c.radius;
    o.islands = c.islands;
    o.threads = 1;
    const Coverage_plan one = plan_coverage_path(*c.S, o);
    o.threads = 2;
    const Coverage_plan two = plan_coverage_path(*c.S, o);
    ASSERT_GT(one.path.points.size(), 100u);
    EXPECT_EQ(one.path.points, two.path.points);
    EXPECT_EQ(one.path.tags, two.path.tags);
    EXPECT_EQ(one.lanes, two.lanes);
    EXPECT_EQ(one.warnings, two.warnings);
    Measure_options mo = report_measure_options(c.radius);
    mo.threads = 1;
    const Coverage_measures m1 = measure_coverage(*c.mesh, one.path, c.radius, mo);
    mo.threads = 2;
    const Coverage_measures m2 = measure_coverage(*c.mesh, one.path, c.radius, mo);
    EXPECT_GT(m1.sample_count, 20000u); // enough for two bands
    EXPECT_EQ(m1.covered_area, m2.covered_area);
    EXPECT_EQ(m1.overlap_area, m2.overlap_area);
    EXPECT_EQ(m1.coverage_error_bound, m2.coverage_error_bound);
    EXPECT_EQ(m1.leaf_count, m2.leaf_count);
  }
}

// Cases of the robustness suite (meshed for the tool as `cgal_qd plan` does) that
// missed points. Seed 0 (7 holes): a pocket between the critical leaves at a zero,
// which no lane spaced along the transversal through it reached, so the safety net
// gave up ("part of the cell is farther than delta from its lanes"); it now takes the
// leaf through the point itself. Seeds 0 and 176 (9 holes) then kept one vertex each
// 1.013 and 1.018 delta from the path: slivers the lane thinning left between piece
// centroids, its only check points; the pieces' corners are check points now. Seed 79
// (blade.off perturbed and shuffled, one annular cell) missed 58 points when eight
// rounds of extra lanes ran out.
TEST(CoveragePath, TheSafetyNetCoversTheRobustnessCasesThatMissedPoints) {
  for (std::uint64_t seed : {0, 176, 79}) {
    const CGAL_QD_robustness::Case c = CGAL_QD_robustness::make_case(seed, CGAL_QD_TEST_DATA_DIR, 20000, true);
    const auto S = decompose_surface(c.mesh);
    Coverage_options o;
    o.radius = c.radius;
    const Coverage_plan P = plan_coverage_path(S, o);
    for (const std::string& w : P.warnings) EXPECT_EQ(w.find("farther than delta"), std::string::npos) << seed << ": " << w;
    const Point_coverage pc = check_point_coverage(c.mesh, P.path, o.radius);
    EXPECT_EQ(pc.uncovered_reachable, 0u) << "seed " << seed;
    EXPECT_LE(pc.worst_reachable_gap, 1.01 * o.radius) << "seed " << seed;
  }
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
  // On the terrain one transversal does not cross a whole cell (measured: 713 m² of a
  // 2727 m² cell left without lanes, 90 % coverage at eps = 2 delta); the extra
  // transversals of the missed part fill it in step mode too.
  Surface_mesh t = terrain_with_three_lakes(20000);
  o.radius = 1.5;
  o.step = 2 * o.radius;
  const Coverage_plan P = plan_coverage_path(decompose_surface(t), o);
  EXPECT_EQ(P.lane_direction, "horizontal"); // step mode reproduces the paper
  EXPECT_GT(measure_coverage(t, P.path, 1.5).coverage_rate, 0.97);
}

TEST(CoveragePath, CoarseMeshIsReported) {
  // eight.off's mean edge is 0.071: too coarse for a radius of 0.03, fine for 0.2
  auto S = decompose_surface(mesh_file("eight.off"));
  Coverage_options o;
  auto coarse = [&](double r) {
    o.radius = r;
    const auto w = plan_coverage_path(S, o).warnings;
    return std::any_of(w.begin(), w.end(), [](const std::string& s) { return s.find("remesh") != std::string::npos; });
  };
  EXPECT_TRUE(coarse(0.03));
  EXPECT_FALSE(coarse(0.2));
}

// The lanes' margin below 2 delta (Coverage_options::margin): straight lanes in the
// plane have exact gaps, so the flat foliation's take flat_lane_margin, 0.01 (the
// point check's tolerance); the default stays 0.05 (chords on curved surfaces, curved
// lanes sampled). A rectangle of 120 x 80 radii, whose rectangle map's lanes are
// straight: at 0.01 fewer lanes than at 0.05 (one in 20 across it), a shorter path,
// and the same guarantee, measured by the point check on the output.
TEST(CoveragePath, StraightLanesTakeTheSmallMargin) {
  EXPECT_EQ(Coverage_options().margin, 0.05);
  EXPECT_EQ(flat_lane_margin, 0.01);
  const double delta = 0.5;
  Polygon_domain rect;
  rect.outer = {Point_2(0, 0), Point_2(60, 0), Point_2(60, 40), Point_2(0, 40)};
  Polygon_meshing_options mo;
  mo.tool_radius = delta;
  const Surface_mesh m = mesh_polygon_domain(rect, mo);
  const auto S = decompose_surface(m);
  Coverage_options wide;
  wide.radius = delta;
  Coverage_options narrow = wide;
  narrow.margin = flat_lane_margin;
  const Coverage_plan a = plan_coverage_path(S, narrow), b = plan_coverage_path(S, wide);
  EXPECT_EQ(a.margin, 0.01);
  EXPECT_EQ(b.margin, 0.05);
  EXPECT_LT(a.lanes, b.lanes) << a.lanes << " lanes against " << b.lanes;
  EXPECT_LT(a.path.length(), 0.985 * b.path.length());
  for (const Coverage_plan* p : {&a, &b}) {
    const Point_coverage pc = check_point_coverage(m, p->path, delta);
    EXPECT_EQ(pc.uncovered_reachable, 0u) << "margin " << p->margin << ", worst gap " << pc.worst_reachable_gap;
  }
}

TEST(CoveragePath, BadRadiusIsRefused) {
  Polygon_meshing_options coarse;
  coarse.target_faces = 4000;
  Surface_mesh m = mesh_polygon_domain(three_hole_donut(), coarse);
  auto S = decompose_surface(m);
  Coverage_options o;
  for (double r : {0.0, -1.0, std::nan(""), 100.0}) {
    o.radius = r;
    EXPECT_THROW(plan_coverage_path(S, o), Error) << r;
  }
  o.radius = 0.15;
  for (double margin : {0.5, 0.9, -0.1, std::nan("")}) {
    o.margin = margin;
    EXPECT_THROW(plan_coverage_path(S, o), Error) << "margin " << margin;
  }
}

// ---- pieces of the path stage

namespace {
// An n x n grid of unit squares, each split along the same diagonal: straight moves
// along the diagonals and through grid points pass exactly through mesh vertices.
Surface_mesh diagonal_grid(int n) {
  Surface_mesh m;
  std::vector<Surface_mesh::Vertex_index> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.push_back(m.add_vertex(Point_3(i, j, 0)));
  auto at = [&](int i, int j) { return v[std::size_t(j * (n + 1) + i)]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}
} // namespace

// The sub-strip chooser on lanes drawn by hand: lanes along x, their gaps shrinking
// from the target at x = 0 to 0.4 of it at x = 20 (a fan), are split; lanes at a
// constant gap are not.
TEST(PathPieces, SubStripChooserSplitsAFanOnly) {
  auto lanes_with_gap = [](auto gap_at) {
    std::vector<internal::Lane> lanes;
    for (int k = 0; k < 12; ++k) {
      internal::Lane l;
      for (int i = 0; i <= 200; ++i) {
        const double x = 0.1 * i;
        l.points.push_back(internal::Vec3(x, k * gap_at(x), 0));
        l.faces.push_back(0);
        l.abscissa.push_back(x);
      }
      lanes.push_back(l);
    }
    return lanes;
  };
  internal::Sub_strip_options so;
  so.target = 1;
  const auto fan = internal::choose_sub_strips(lanes_with_gap([](double x) { return 1 - 0.03 * x; }), so);
  ASSERT_GE(fan.size(), 2u);
  for (std::size_t k = 1; k < fan.size(); ++k) EXPECT_DOUBLE_EQ(fan[k].lo, fan[k - 1].hi); // adjacent windows
  EXPECT_LT(fan.front().lo, 0);
  EXPECT_GT(fan.back().hi, 20);
  EXPECT_TRUE(internal::choose_sub_strips(lanes_with_gap([](double) { return 0.97; }), so).empty());
}

// Runs nearest first: whole lanes at y = 0, 2, 4, 6 over [0, 20] and partial ones at
// y = 1, 3, 5 over [12, 20] (where the leaves diverge). In the lanes' order every
// partial run ends at x = 12 and the next whole lane is entered from x = 0 or 20;
// nearest first pairs the partial runs with each other and is shorter, each run once.
TEST(PathPieces, RunsNearestFirstPairThePartialLanes) {
  auto run = [](double y, double x0, double x1) {
    internal::Lane l;
    for (int i = 0; i <= 10; ++i) {
      l.points.push_back(internal::Vec3(x0 + (x1 - x0) * i / 10.0, y, 0));
      l.faces.push_back(0);
    }
    return std::vector<internal::Lane>{l};
  };
  std::vector<std::vector<internal::Lane>> lanes;
  for (int k = 0; k < 7; ++k) lanes.push_back(k % 2 == 0 ? run(k, 0, 20) : run(k, 12, 20));
  const auto nearest = internal::nearest_run_order(lanes);
  ASSERT_EQ(nearest.size(), lanes.size());
  double total = 0, in_order = 0;
  for (const auto& l : lanes) in_order += l.front().length();
  for (const auto& l : nearest) { ASSERT_EQ(l.size(), 1u); total += l.front().length(); }
  EXPECT_NEAR(total, in_order, 1e-9); // the same runs
  EXPECT_LT(internal::driving_length(nearest), internal::driving_length(lanes) - 15); // joins of 15 against 35
}

// The run order is the open tour of open_tour.h (the boustrophedon planner's cell
// order): lanes at y = 0..5 over [0, 10] listed 0, 1, 2, 5, 4, 3 with 1 and 4
// backwards (an order with crossing joins, 8.4 long). From lane 0's start the tour is
// the boustrophedon, whose joins are the 5 unit steps; every run is kept once, each
// driven one way or the other with its faces.
TEST(PathPieces, RunOrderIsAShortTourOverTheRuns) {
  auto run = [](double y, bool backwards) {
    internal::Lane l;
    for (int i = 0; i <= 10; ++i) {
      l.points.push_back(internal::Vec3(backwards ? 10 - i : i, y, 0));
      l.faces.push_back(backwards ? 10 - i : i);
    }
    return std::vector<internal::Lane>{l};
  };
  std::vector<std::vector<internal::Lane>> order = {run(0, false), run(1, true), run(2, false),
                                                     run(5, false), run(4, true), run(3, false)};
  auto joins = [](const std::vector<std::vector<internal::Lane>>& o) {
    double sum = 0;
    for (std::size_t i = 1; i < o.size(); ++i) sum += (o[i].front().points.front() - o[i - 1].front().points.back()).norm();
    return sum;
  };
  EXPECT_GT(joins(order), 8);
  order = internal::nearest_run_order(order);
  ASSERT_EQ(order.size(), 6u);
  EXPECT_NEAR(joins(order), 5, 1e-9);
  for (std::size_t i = 0; i < order.size(); ++i) {
    EXPECT_DOUBLE_EQ(order[i].front().points.front().y(), double(i));
    // the faces follow their points
    EXPECT_EQ(order[i].front().faces.front(), int(order[i].front().points.front().x()));
  }
}

// Re xi along the leaves of the donut's strips (Lane_builder::abscissa), the
// coordinate by which the sub-strips compare the lanes of a strip. A leaf that crosses
// a cut of the natural coordinates (xi -> +-xi + c: the donut's cuts run from its
// zeros to the holes) gets one too, continued across the cut: monotone along the
// leaf, and as long as the leaf is in xi (|grad Re xi| = |grad Im xi|, the
// coordinates are conformal). Before, such leaves had none, and a strip holding one
// was never split into sub-strips. A trace that is not monotone in Re xi (one on the
// donut turns back on itself at a cut) still has none.
TEST(PathPieces, LeavesAcrossCutsHaveAnAbscissa) {
  Surface_mesh m = mesh_polygon_domain(three_hole_donut());
  const auto S = decompose_surface(m);
  const auto& A = S.arrays();
  const auto& N = S.coordinates;
  internal::Lane_builder B(S);
  auto crosses_cut = [&](const internal::Lane& l) {
    for (std::size_t i = 0; i + 1 < l.faces.size(); ++i)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          if (l.faces[i] != l.faces[i + 1] && A.corner[l.faces[i]][a] == A.corner[l.faces[i + 1]][b] &&
              N.wedge[l.faces[i]][a] != N.wedge[l.faces[i + 1]][b])
            return true;
    return false;
  };
  std::size_t leaves = 0, across_cuts = 0, across_cuts_with = 0, without = 0;
  for (const Cell& c : S.cells.cells) {
    if (c.kind != Cell_kind::strip) continue;
    const std::size_t stride = std::max<std::size_t>(1, c.pieces.size() / 40);
    for (std::size_t i = 0; i < c.pieces.size(); i += stride) {
      const Face_piece& piece = S.cells.pieces[c.pieces[i]];
      const internal::Lane leaf = B.leaf_through({piece.face, piece.centroid()});
      if (leaf.points.size() < 2 || leaf.closed) continue;
      ++leaves;
      const bool cut = crosses_cut(leaf);
      across_cuts += cut;
      const std::vector<double> r = B.abscissa(leaf, piece.centroid());
      if (r.empty()) { ++without; continue; }
      ASSERT_EQ(r.size(), leaf.points.size());
      across_cuts_with += cut;
      double up = 0, down = 0, in_xi = 0;
      for (std::size_t k = 0; k + 1 < r.size(); ++k) {
        (r[k + 1] > r[k] ? up : down) += std::abs(r[k + 1] - r[k]);
        in_xi += B.level_gradient(leaf.faces[k]).norm() * (leaf.points[k + 1] - leaf.points[k]).norm();
      }
      EXPECT_LT(std::min(up, down), 1e-3 * (up + down));
      EXPECT_NEAR(up + down, in_xi, 0.05 * in_xi);
      EXPECT_LE(*std::min_element(r.begin(), r.end()), 1e-9);  // 0 at the origin
      EXPECT_GE(*std::max_element(r.begin(), r.end()), -1e-9);
    }
  }
  std::cout << leaves << " leaves, " << across_cuts << " across a cut (" << across_cuts_with << " with an abscissa), "
            << without << " without an abscissa\n";
  EXPECT_GT(leaves, 100u);
  EXPECT_GT(across_cuts, 5u);  // what the test is about
  EXPECT_GE(double(across_cuts_with), 0.9 * double(across_cuts));
  // (measured: 1 of about 250, a trace that turns back on itself at a cut: not a leaf)
  EXPECT_LE(50 * without, leaves);
}

// The safety net's pieces (internal/coverage_safety_net.h) on a quadrilateral:
// a part of a guide keeps the guide's points and arc length; a guide window holds
// every lane that comes within its pad of a missed point (a leaf just outside the
// window is farther than that from it); the missed points kept up lane by lane are
// those measured against all the lanes at once.
TEST(PathPieces, SafetyNetGuideWindowsAndMissedPoints) {
  using internal::Vec3;
  // a convex quadrilateral: a disk, one strip, no cut (across a cut the levels of
  // the two sheets differ)
  Polygon_domain quad;
  quad.outer = {{0, 0}, {4, 0}, {3, 2}, {0, 1.5}};
  Polygon_meshing_options mo;
  mo.target_faces = 6000;
  Surface_mesh m = mesh_polygon_domain(quad, mo);
  const auto S = decompose_surface(m);
  internal::Lane_builder B(S);
  // the gradient line through the piece nearest the middle, as the net's guides
  int cell = -1, face = -1;
  Vec3 middle(2, 0.9, 0), start = middle;
  double nearest = 1e300;
  for (std::size_t c = 0; c < S.cells.cells.size(); ++c)
    for (int pi : S.cells.cells[c].pieces) {
      const Face_piece& piece = S.cells.pieces[pi];
      if ((piece.centroid() - middle).norm() < nearest) {
        nearest = (piece.centroid() - middle).norm();
        cell = int(c); face = piece.face; start = piece.centroid();
      }
    }
  ASSERT_GE(cell, 0);
  const internal::Transversal T = B.transversal_through(cell, face, start);
  ASSERT_GT(T.points.size(), 10u);
  const double L = T.length();

  const internal::Transversal part = internal::sub_transversal(T, 0.25 * L, 0.75 * L);
  ASSERT_EQ(part.faces.size() + 1, part.points.size());
  EXPECT_NEAR(part.length(), 0.5 * L, 1e-12 * L);
  EXPECT_LT((part.points.front() - T.at(0.25 * L).p).norm(), 1e-12 * L);
  EXPECT_LT((part.points.back() - T.at(0.75 * L).p).norm(), 1e-12 * L);
  EXPECT_EQ(part.zero_at_start, 0); // (inside the cell: a side, not the boundary)
  const internal::Transversal head = internal::sub_transversal(T, 0, 0.5 * L);
  EXPECT_EQ(head.zero_at_start, T.zero_at_start);

  // the cell's piece centroids, and the middle of the guide: missed
  std::vector<std::pair<int, Vec3>> points;
  double gradient_bound = 0;
  for (int pi : S.cells.cells[cell].pieces) {
    const Face_piece& piece = S.cells.pieces[pi];
    points.push_back({piece.face, piece.centroid()});
    gradient_bound = std::max(gradient_bound, B.level_gradient(piece.face).norm());
  }
  const std::size_t q = points.size();
  points.push_back({T.at(0.5 * L).face, T.at(0.5 * L).p});
  // (a pad of a twentieth of the level range over the steepest gradient)
  double lowest = 1e300, highest = -1e300;
  for (std::size_t k = 0; k + 1 < T.points.size(); ++k) {
    lowest = std::min(lowest, B.level_at(T.faces[k], T.points[k]));
    highest = std::max(highest, B.level_at(T.faces[k], T.points[k]));
  }
  const double range = highest - lowest;
  const double pad = 0.05 * range / gradient_bound;
  std::cout << "guide " << L << " long, levels " << range << " apart, gradient bound " << gradient_bound << ", pad " << pad << "\n";
  const auto windows = internal::guide_windows(B, T, points, {{1.0, q}}, pad, gradient_bound);
  ASSERT_EQ(windows.size(), 1u);
  const auto [a, b] = windows.front();
  EXPECT_LT(b - a, 0.5 * L);
  const Vec3& p = points[q].second;
  auto leaf_distance = [&](double s) {
    const internal::Lane leaf = B.leaf_through(T.at(s));
    double d = 1e300;
    for (std::size_t k = 0; k + 1 < leaf.points.size(); ++k) {
      const Vec3 u = leaf.points[k + 1] - leaf.points[k];
      const double t = std::clamp((p - leaf.points[k]).dot(u) / std::max(u.squaredNorm(), 1e-300), 0.0, 1.0);
      d = std::min(d, (leaf.points[k] + t * u - p).norm());
    }
    return d;
  };
  EXPECT_LE(a, 0.5 * L); // the leaf through the point is in the window
  EXPECT_GE(b, 0.5 * L);
  EXPECT_LT(leaf_distance(0.5 * L), 1e-6 * L);
  for (const double s : {a - 0.01 * L, b + 0.01 * L}) {
    if (s > 0 && s < L) EXPECT_GT(leaf_distance(s), pad) << "s = " << s;
  }

  // lanes: the leaves through every 7th point of the guide
  std::vector<internal::Lane> lanes;
  for (std::size_t k = 0; k < T.points.size(); k += 7) lanes.push_back(B.leaf_through(T.at(T.s[k])));
  internal::Miss_rule rule;
  rule.miss_distance = 0.02;
  rule.reach_distance = 0.02;
  rule.grid_cell = 0.2;
  const auto box = internal::bounding_box(S.arrays());
  internal::Missed_points at_once(points, rule, box), lane_by_lane(points, rule, box);
  at_once.add_lanes(lanes);
  for (std::size_t k = 0; k < lanes.size(); k += 3) {
    const std::vector<internal::Lane> some(lanes.begin(), lanes.begin() + std::min(lanes.size(), k + 3));
    lane_by_lane.add_lanes(some, k);
  }
  ASSERT_FALSE(at_once.empty());
  EXPECT_LT(at_once.farthest_first().size(), points.size());
  EXPECT_EQ(at_once.farthest_first(), lane_by_lane.farthest_first());
  for (std::size_t k = 0; k + 1 < at_once.farthest_first().size(); ++k)
    EXPECT_GE(at_once.farthest_first()[k].first, at_once.farthest_first()[k + 1].first);
}

TEST(PathPieces, StraightWalkPassesThroughVertices) {
  const Surface_mesh m = diagonal_grid(8);
  const auto M = internal::index_mesh(m, get(CGAL::vertex_point, m));
  const internal::Mesh_arrays& A = M.A();
  auto face_of = [&](const internal::Vec3& p) {
    for (int f = 0; f < A.num_faces(); ++f)
      if (internal::point_in_face(A, f, p)) return f;
    return -1;
  };
  auto shares_a_face = [&](const internal::Vec3& a, const internal::Vec3& b) {
    for (int f = 0; f < A.num_faces(); ++f)
      if (internal::point_in_face(A, f, a) && internal::point_in_face(A, f, b)) return true;
    return false;
  };
  // along the diagonals (mesh edges end to end), through grid points at slope 1/2, and
  // a generic segment for comparison
  const std::vector<std::pair<internal::Vec3, internal::Vec3>> moves = {
      {{0, 0, 0}, {8, 8, 0}}, {{0, 0, 0}, {8, 4, 0}}, {{0.3, 0.2, 0}, {7.1, 6.6, 0}}, {{8, 0, 0}, {0, 8, 0}}};
  for (const auto& [p, q] : moves) {
    std::vector<internal::Vec3> way;
    ASSERT_TRUE(internal::walk_segment(A, face_of(p), p, q, way)) << p.transpose() << " -> " << q.transpose();
    std::vector<internal::Vec3> all{p};
    all.insert(all.end(), way.begin(), way.end());
    all.push_back(q);
    for (std::size_t i = 0; i + 1 < all.size(); ++i) {
      EXPECT_TRUE(shares_a_face(all[i], all[i + 1])) << "piece " << i;
      // the crossings lie on the segment, in order
      EXPECT_NEAR((all[i] - p).cross(q - p).norm(), 0, 1e-9);
      EXPECT_LE((all[i] - p).dot(q - p), (all[i + 1] - p).dot(q - p) + 1e-12);
    }
  }
  // a move that leaves the mesh is refused
  std::vector<internal::Vec3> way;
  EXPECT_FALSE(internal::walk_segment(A, face_of({1, 1, 0}), {1, 1, 0}, {9, 3, 0}, way));
}

// The short moves of curved surfaces, walked face by face and aimed at their end: on
// a flat mesh the straight segment; on a cylinder close to its geodesic (the segment
// of the unrolled cylinder), every point on an edge of the mesh and sharing a face
// with the next; a move whose walk would be longer than 1.5 times its chord refused.
TEST(PathPieces, SurfaceWalkFollowsTheSurface) {
  using internal::Vec3;
  { // flat: the same crossings as the straight walk
    const Surface_mesh m = diagonal_grid(8);
    const auto M = internal::index_mesh(m, get(CGAL::vertex_point, m));
    const internal::Mesh_arrays& A = M.A();
    const Vec3 p(0.3, 0.2, 0), q(7.1, 6.6, 0);
    int fp = -1, fq = -1;
    for (int f = 0; f < A.num_faces(); ++f) {
      if (internal::point_in_face(A, f, p)) fp = f;
      if (internal::point_in_face(A, f, q)) fq = f;
    }
    std::vector<Vec3> straight, walked;
    ASSERT_TRUE(internal::walk_segment(A, fp, p, q, straight));
    ASSERT_TRUE(internal::walk_on_surface(A, fp, p, q, fq, walked, [](const Vec3&, const Vec3&) { return true; }));
    ASSERT_EQ(straight.size(), walked.size());
    for (std::size_t i = 0; i < straight.size(); ++i) EXPECT_LT((straight[i] - walked[i]).norm(), 1e-9) << i;
  }
  // half a cylinder of radius 1 and height 2, 64 facets round, 32 rows
  const int na = 64, nz = 32;
  Surface_mesh m;
  std::vector<Surface_mesh::Vertex_index> v;
  for (int j = 0; j <= nz; ++j)
    for (int i = 0; i <= na; ++i) {
      const double a = CGAL_PI * i / na;
      v.push_back(m.add_vertex(Point_3(std::cos(a), std::sin(a), 2.0 * j / nz)));
    }
  auto at = [&](int i, int j) { return v[std::size_t(j * (na + 1) + i)]; };
  for (int j = 0; j < nz; ++j)
    for (int i = 0; i < na; ++i) {
      m.add_face(at(i, j), at(i, j + 1), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i + 1, j));
    }
  const auto M = internal::index_mesh(m, get(CGAL::vertex_point, m));
  const internal::Mesh_arrays& A = M.A();
  auto on_cylinder = [](double a, double z) { return Vec3(std::cos(a), std::sin(a), z); };
  auto face_of = [&](const Vec3& x) {
    int best = -1;
    double d = 1e300;
    for (int f = 0; f < A.num_faces(); ++f) {
      const double e = std::abs((x - A.position[A.corner[f][0]]).dot(A.normal[f]));
      if (internal::point_in_face(A, f, x) && e < d) { d = e; best = f; }
    }
    return best;
  };
  // the start and end on the mesh: facet points (radius cos(pi / 2 na) between vertices)
  auto snap = [&](const Vec3& x) {
    const int f = face_of(x);
    return Vec3(x - (x - A.position[A.corner[f][0]]).dot(A.normal[f]) * A.normal[f]);
  };
  const Vec3 p = snap(on_cylinder(0.3, 0.4)), q = snap(on_cylinder(1.6, 1.5));
  std::vector<Vec3> way;
  const auto any = [](const Vec3&, const Vec3&) { return true; };
  ASSERT_TRUE(internal::walk_on_surface(A, face_of(p), p, q, face_of(q), way, any));
  std::vector<Vec3> all{p};
  all.insert(all.end(), way.begin(), way.end());
  all.push_back(q);
  double length = 0;
  for (std::size_t i = 0; i + 1 < all.size(); ++i) {
    length += (all[i + 1] - all[i]).norm();
    bool shared = false;
    for (int f = 0; f < A.num_faces() && !shared; ++f)
      shared = internal::surface_point_in_face(A, f, all[i]) && internal::surface_point_in_face(A, f, all[i + 1]);
    EXPECT_TRUE(shared) << "piece " << i;
  }
  // the geodesic of the smooth cylinder, and of the facets (unrolled: chords round)
  const double facet = 2 * std::sin(CGAL_PI / (2 * na)) * na / CGAL_PI;
  const double geodesic = std::hypot(1.3 * facet, 1.1);
  std::cout << "surface walk: " << length << " against the geodesic " << geodesic << ", chord " << (q - p).norm() << "\n";
  EXPECT_GE(length, 0.995 * geodesic);
  EXPECT_LE(length, 1.03 * geodesic);
  // half way round (geodesic pi, chord 2): too far for a short move
  way.clear();
  const Vec3 r = snap(on_cylinder(0.02, 1.0)), s = snap(on_cylinder(CGAL_PI - 0.02, 1.0));
  EXPECT_FALSE(internal::walk_on_surface(A, face_of(r), r, s, face_of(s), way, any));
}

TEST(PathPieces, SegmentGridListsEveryNearSegmentInSmallAndLargeBoxes) {
  // Small query boxes take the counting sort, large sparse ones the comparison sort:
  // both must list every segment within the margin of a query point.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 10);
  std::vector<internal::Seg3d> segs;
  for (int i = 0; i < 300; ++i) {
    const double x = u(rng), y = u(rng);
    segs.push_back({{x, y, 0}, {x + 0.1 * u(rng), y + 0.1 * u(rng), 0}});
  }
  const double margin = 0.7;
  for (double extent : {10.0, 1e6}) {
    const internal::Segment_grid grid(segs, margin, margin, {0, 0, 0, extent, extent, 0});
    for (int k = 0; k < 500; ++k) {
      const internal::Vec3d q = {u(rng), u(rng), 0};
      std::vector<char> listed(segs.size(), 0);
      grid.for_each_candidate(q, [&](std::uint32_t id) { listed[id] = 1; });
      for (std::size_t id = 0; id < segs.size(); ++id)
        if (internal::sq_dist_point_segment(q, segs[id]) <= margin * margin) {
          ASSERT_TRUE(listed[id]) << "extent " << extent << ": segment " << id << " not listed";
        }
    }
  }
}

// The spur check settles the points beyond its band without computing a distance
// (Boundary_distance::surely_at_least): by the corners of a fine face (the distance
// is 1-Lipschitz) or by an empty grid cell of the boundary (where the faces are
// coarse; asked alone with no face). Neither may claim a point that
// the exact distance puts nearer, and together they settle most far points of a mesh
// graded coarse inside (else they save nothing).
TEST(PathPieces, DistanceBoundsWithoutAQueryNeverOverclaim) {
  Polygon_domain d;
  d.outer = {Point_2(0, 0), Point_2(60, 0), Point_2(60, 40), Point_2(25, 40), Point_2(0, 55)};
  d.holes = {{Point_2(20, 20), Point_2(20, 22), Point_2(22, 22), Point_2(22, 20)}};
  Polygon_meshing_options mo;
  mo.tool_radius = 1.0; // (0.5 at the rings, graded to the interior bound)
  const Surface_mesh m = mesh_polygon_domain(d, mo);
  const internal::Indexed_mesh<Surface_mesh> I = internal::index_mesh_np(m, CGAL::parameters::default_values());
  const internal::Mesh_arrays& A = I.A();
  const double reach = 3 + A.mean_edge_length, band = 3;
  const internal::Boundary_distance dist(A, reach), uncapped(A, 100); // (the domain is 60 x 55)
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> w(0, 1);
  std::size_t far = 0, settled = 0;
  for (int f = 0; f < A.num_faces(); ++f) {
    // a random point of the face
    double a = w(rng), b = w(rng);
    if (a + b > 1) { a = 1 - a; b = 1 - b; }
    const internal::Vec3& p0 = A.position[A.corner[f][0]];
    const internal::Vec3 p = p0 + a * (A.position[A.corner[f][1]] - p0) + b * (A.position[A.corner[f][2]] - p0);
    const double exact = uncapped(p);
    const bool by_corners = dist.surely_at_least(p, f, band), by_grid = dist.surely_at_least(p, -1, reach);
    if (by_corners) {
      ASSERT_GE(exact, band) << "face " << f;
    }
    if (by_grid) {
      ASSERT_GE(exact, reach) << "face " << f;
    }
    if (exact >= reach + A.mean_edge_length) {
      ++far;
      settled += by_corners || by_grid;
    }
  }
  ASSERT_GT(far, 100u);
  EXPECT_GT(double(settled), 0.9 * double(far));
}

TEST(PathPieces, SplitAmongRobotsGivesContiguousPartsOfNearlyEqualLength) {
  Coverage_path path;
  for (int i = 0; i <= 100; ++i) path.push_back(Point_3(i % 2 ? 10 : 0, i, 0), Path_tag::lane); // zig-zag
  const double total = path.length();
  std::vector<int> attribute(path.size());
  for (std::size_t i = 0; i < attribute.size(); ++i) attribute[i] = int(i);
  split_among_robots(path, 3, &attribute);
  ASSERT_EQ(path.robot_count(), 3u);
  ASSERT_EQ(attribute.size(), path.size());
  double sum = 0;
  for (std::size_t r = 0; r < 3; ++r) {
    sum += path.robot_length(r);
    EXPECT_NEAR(path.robot_length(r), total / 3, 12.0) << "robot " << r; // within one segment
    if (r > 0) { // robot r starts where robot r - 1 ends
      const auto [b, e] = path.robot_range(r);
      EXPECT_EQ(path.points[b], path.points[b - 1]);
      EXPECT_EQ(attribute[b], attribute[b - 1]);
    }
  }
  EXPECT_NEAR(sum, total, 1e-9);
  EXPECT_THROW(split_among_robots(path, 0), Error);
}

// The way along a clearance curve between two of its points (Clearance_curves::arc,
// what the turns, transfers and the return after a perimeter pass follow) is as long
// as the shorter arc between them. Two points at one curve vertex carry different
// segments (the end of one, the start of the next): walking the segment indices from
// one to the other went the whole way round, a second perimeter pass of 517 m on
// nl_field_188 at sweep 8 degrees (3841 m where 3324 m is enough).
TEST(PathPieces, AnArcAlongAClearanceCurveIsTheShorterWay) {
  Polygon_domain d;
  d.outer = {Point_2(0, 0), Point_2(10, 0), Point_2(10, 6), Point_2(4, 6), Point_2(0, 9)};
  const Surface_mesh m = mesh_polygon_domain(d, [] { Polygon_meshing_options o; o.max_edge = 0.4; return o; }());
  const internal::Indexed_mesh<Surface_mesh> I = internal::index_mesh_np(m, CGAL::parameters::default_values());
  const internal::Mesh_arrays& A = I.A();
  const double c = 1.0;
  const internal::Boundary_distance dist(A, 2 * c + A.mean_edge_length);
  const internal::Clearance_curves curves(A, dist, c);
  ASSERT_EQ(curves.size(), 1u);
  const internal::Clearance_curve& C = curves.curves()[0];
  const double L = C.length();
  ASSERT_GT(C.points.size(), 20u);
  auto way_length = [&](const internal::Curve_location& a, const internal::Curve_location& b) {
    std::vector<internal::Vec3> out;
    curves.arc(a, b, out);
    double len = 0;
    internal::Vec3 x = a.point;
    for (const internal::Vec3& y : out) { len += (y - x).norm(); x = y; }
    return len + (b.point - x).norm();
  };
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 11);
  for (int k = 0; k < 200; ++k) {
    const internal::Curve_location a = curves.nearest_on(0, internal::Vec3(u(rng), u(rng), 0));
    const internal::Curve_location b = curves.nearest_on(0, internal::Vec3(u(rng), u(rng), 0));
    EXPECT_NEAR(way_length(a, b), curves.arc_length(a, b), 1e-9 * L) << k;
    EXPECT_LE(curves.arc_length(a, b), 0.5 * L + 1e-12);
  }
  // the two locations of every curve vertex: the end of the segment before it and
  // the start of its own; between them the way is empty (or the vertex itself)
  for (std::size_t i = 1; i < C.points.size(); ++i) {
    internal::Curve_location end_of_before, start_of_own;
    end_of_before.curve = start_of_own.curve = 0;
    end_of_before.segment = int(i) - 1;
    start_of_own.segment = int(i);
    end_of_before.t = start_of_own.t = C.s[i];
    end_of_before.point = start_of_own.point = C.points[i];
    for (const auto& [a, b] : {std::pair(start_of_own, end_of_before), std::pair(end_of_before, start_of_own)}) {
      std::vector<internal::Vec3> out;
      curves.arc(a, b, out);
      EXPECT_LE(out.size(), 1u) << "vertex " << i;
      EXPECT_LT(way_length(a, b), 1e-9 * L) << "vertex " << i;
    }
  }
}
