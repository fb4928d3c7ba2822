// Tests of the boustrophedon cellular decomposition baseline (boustrophedon.h),
// scored with the coverage measures. The domains are triangulated here with a
// constrained Delaunay triangulation, so the test does not depend on the mesher.

#include <CGAL_QD/boustrophedon.h>
#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/point_coverage.h>
#include <CGAL_QD/polygon_domain.h>
#include <CGAL_QD/synthetic_domains.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <string>

using namespace CGAL_QD;

namespace {

const double pi = 3.14159265358979323846;
using Ring = std::vector<Point_2>;

/// A triangle mesh (z = 0) of the polygon with holes: constrained Delaunay
/// triangulation of the rings, keeping the faces whose centroid is in the domain.
Surface_mesh mesh_of(const Ring& outer, const std::vector<Ring>& holes) {
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<Kernel, CGAL::Default, CGAL::Exact_predicates_tag>;
  CDT cdt;
  auto add = [&](const Ring& r) {
    for (std::size_t i = 0; i < r.size(); ++i) cdt.insert_constraint(r[i], r[(i + 1) % r.size()]);
  };
  add(outer);
  for (const auto& h : holes) add(h);
  auto in_domain = [&](const Point_2& p) {
    if (CGAL::bounded_side_2(outer.begin(), outer.end(), p, Kernel()) != CGAL::ON_BOUNDED_SIDE) return false;
    for (const auto& h : holes)
      if (CGAL::bounded_side_2(h.begin(), h.end(), p, Kernel()) != CGAL::ON_UNBOUNDED_SIDE) return false;
    return true;
  };
  Surface_mesh m;
  std::map<CDT::Vertex_handle, Surface_mesh::Vertex_index> vmap;
  auto vid = [&](CDT::Vertex_handle v) {
    auto it = vmap.find(v);
    if (it != vmap.end()) return it->second;
    return vmap[v] = m.add_vertex(Point_3(v->point().x(), v->point().y(), 0));
  };
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    const Point_2 c = CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
    if (!in_domain(c)) continue;
    m.add_face(vid(f->vertex(0)), vid(f->vertex(1)), vid(f->vertex(2)));
  }
  return m;
}

/// Smallest distance from the path (all its segments) to the boundary edges.
double path_clearance(const Coverage_path& p, const Ring& outer, const std::vector<Ring>& holes) {
  std::vector<Kernel::Segment_2> edges;
  auto add = [&](const Ring& r) {
    for (std::size_t i = 0; i < r.size(); ++i) edges.emplace_back(r[i], r[(i + 1) % r.size()]);
  };
  add(outer);
  for (const auto& h : holes) add(h);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    const Point_2 a(p.points[i].x(), p.points[i].y());
    const bool seg = p.has_segment(i);
    const Point_2 b = seg ? Point_2(p.points[i + 1].x(), p.points[i + 1].y()) : a;
    for (const auto& e : edges) {
      const double d = seg && a != b ? CGAL::squared_distance(Kernel::Segment_2(a, b), e) : CGAL::squared_distance(a, e);
      best = std::min(best, std::sqrt(d));
    }
  }
  return best;
}

Ring square(double x0, double y0, double x1, double y1, bool ccw) {
  Ring r = {Point_2(x0, y0), Point_2(x1, y0), Point_2(x1, y1), Point_2(x0, y1)};
  if (!ccw) std::reverse(r.begin(), r.end());
  return r;
}

/// Reads CGAL's polygon-with-holes text (n, n points, h, then each hole).
bool read_pgn(const std::string& fn, Ring& outer, std::vector<Ring>& holes) {
  std::ifstream in(fn);
  if (!in) return false;
  auto ring = [&](Ring& r) {
    std::size_t n;
    in >> n;
    for (std::size_t i = 0; i < n; ++i) { double x, y; in >> x >> y; r.emplace_back(x, y); }
  };
  ring(outer);
  std::size_t h;
  in >> h;
  holes.resize(h);
  for (auto& r : holes) ring(r);
  return bool(in);
}

} // namespace

TEST(Boustrophedon, SquareWithSquareHoleHasFourCells) {
  const Ring outer = square(0, 0, 10, 10, true);
  const std::vector<Ring> holes = {square(4, 4, 6, 6, false)};
  Boustrophedon_options fixed;
  fixed.sweep_angle_deg = 0;  // the cell extents below are in the 0° frame
  const Boustrophedon_result R = boustrophedon_coverage(outer, holes, 0.25, fixed);
  EXPECT_EQ(R.bcd_cell_count, 4u);
  // axis-aligned: the vertical cuts through the hole's corners are its own sides
  EXPECT_EQ(R.trapezoid_count, 4u);
  EXPECT_EQ(R.unreachable_lanes, 0u);
  // the cells left of / below / above / right of the hole
  std::vector<std::pair<double, double>> ext;
  for (const auto& c : R.cells)
    if (c.x_max > c.x_min) ext.emplace_back(c.x_min, c.x_max);
  std::sort(ext.begin(), ext.end());
  ASSERT_EQ(ext.size(), 4u);
  EXPECT_EQ(ext[0], std::make_pair(0.0, 4.0));
  EXPECT_EQ(ext[1], std::make_pair(4.0, 6.0));
  EXPECT_EQ(ext[2], std::make_pair(4.0, 6.0));
  EXPECT_EQ(ext[3], std::make_pair(6.0, 10.0));
  EXPECT_EQ(R.visit_order.size(), 4u);
}

TEST(Boustrophedon, DiamondHoleCellsAndTrapezoids) {
  // the vertical lines through the diamond's four corners cut the square into 6
  // trapezoids; only its left and right corners change the connectivity: 4 cells
  const Ring outer = square(0, 0, 3, 3, true);
  const Ring diamond = {Point_2(1.5, 0.5), Point_2(0.5, 1.5), Point_2(1.5, 2.5), Point_2(2.5, 1.5)};  // CW
  Boustrophedon_options fixed;
  fixed.sweep_angle_deg = 0;  // the counts below are those of the vertical sweep line
  const Boustrophedon_result R = boustrophedon_coverage(outer, {diamond}, 0.1, fixed);
  EXPECT_EQ(R.bcd_cell_count, 4u);
  EXPECT_EQ(R.trapezoid_count, 6u);
  // an outer ring with a notch pointing against the sweep adds a split and a merge
  const Ring notched = {Point_2(0, 0), Point_2(4, 0), Point_2(4, 4), Point_2(0, 4), Point_2(2, 2)};
  const Boustrophedon_result N = boustrophedon_coverage(notched, {}, 0.1, fixed);
  EXPECT_EQ(N.bcd_cell_count, 3u);  // below the notch, above it, right of its tip
}

// A convex polygon, δ = clearance = 0.4. The reachable area is what a disc of
// radius δ whose centre stays at distance ≥ δ from the boundary can sweep: the
// polygon minus, at each corner of interior angle θ, the region between the corner
// and the disc wedged into it, of area δ²(cot(θ/2) − (π − θ)/2).
TEST(Boustrophedon, ConvexPolygonCoverage) {
  const Ring P = {Point_2(0, 0), Point_2(9, -1), Point_2(12, 4), Point_2(8, 9), Point_2(1, 7)};
  const double d = 0.4;
  const Boustrophedon_result R = boustrophedon_coverage(P, {}, d);
  const Surface_mesh dom = mesh_of(P, {});
  const Coverage_measures m = measure_coverage(dom, R.path, d);
  double area = 0, corners = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Point_2 &a = P[(i + P.size() - 1) % P.size()], &v = P[i], &b = P[(i + 1) % P.size()];
    const double th = std::acos(((a - v) * (b - v)) / std::sqrt((a - v).squared_length() * (b - v).squared_length()));
    corners += d * d * (1 / std::tan(th / 2) - (pi - th) / 2);
  }
  area = std::abs(CGAL::polygon_area_2(P.begin(), P.end(), Kernel()));
  const double reachable = area - corners;
  EXPECT_NEAR(m.domain_area, area, 1e-9);
  EXPECT_GE(m.covered_area, 0.99 * reachable);
  EXPECT_LE(m.covered_area, reachable * (1 + 1e-3));
  EXPECT_EQ(R.bcd_cell_count, 1u);
  EXPECT_EQ(m.length_outside_domain, 0.0);
  EXPECT_GE(path_clearance(R.path, P, {}), d - 1e-9);
  EXPECT_NEAR(m.length_tool_outside, 0.0, 1e-6);
  std::cout << "[convex] covered " << m.covered_area << " reachable " << reachable << " ("
            << 100 * m.covered_area / reachable << " %), overlap " << 100 * m.overlap_rate << " %, length ratio "
            << m.length_ratio << ", turns " << m.turns << "\n";
}

TEST(Boustrophedon, PathKeepsClearanceAndStaysInside) {
  const Ring outer = square(0, 0, 10, 10, true);
  const std::vector<Ring> holes = {square(4, 4, 6, 6, false)};
  for (double angle : {0.0, 30.0, 90.0}) {
    Boustrophedon_options opt;
    opt.sweep_angle_deg = angle;
    opt.clearance = 0.3;  // more than the radius: the tool stays off the boundary
    const double d = 0.25;
    const Boustrophedon_result R = boustrophedon_coverage(outer, holes, d, opt);
    const Surface_mesh dom = mesh_of(outer, holes);
    const Coverage_measures m = measure_coverage(dom, R.path, d);
    EXPECT_EQ(m.length_outside_domain, 0.0) << angle;
    EXPECT_GE(path_clearance(R.path, outer, holes), 0.3 - 1e-9) << angle;
    EXPECT_EQ(m.length_tool_outside, 0.0) << angle;
    // the band of width 0.05 along the boundary cannot be reached, the rest is
    // covered: 100 − 4 − 40·0.05 − 8·0.05 = 93.6, less the rounding at the
    // corners and at the hole
    EXPECT_GT(m.coverage_rate, 0.93) << angle;
    EXPECT_EQ(R.bcd_cell_count, angle == 30.0 ? 4u : 4u) << angle;
    std::cout << "[square+hole " << angle << " deg] coverage " << 100 * m.coverage_rate << " %, overlap "
              << 100 * m.overlap_rate << " %, length ratio " << m.length_ratio << ", turns " << m.turns << "\n";
  }
}

TEST(Boustrophedon, ThreeTriangleHoles) {
  Ring outer;
  std::vector<Ring> holes;
  ASSERT_TRUE(read_pgn(std::string(CGAL_QD_TEST_DATA_DIR) + "/pgn_holes.dat", outer, holes));
  const double d = 0.15;
  const Boustrophedon_result R = boustrophedon_coverage(outer, holes, d);
  const Surface_mesh dom = mesh_of(outer, holes);
  const Coverage_measures m = measure_coverage(dom, R.path, d);
  EXPECT_EQ(m.length_outside_domain, 0.0);
  EXPECT_GE(path_clearance(R.path, outer, holes), d - 1e-9);
  EXPECT_EQ(R.unreachable_lanes, 0u);
  EXPECT_GT(m.coverage_rate, 0.95);
  EXPECT_GE(R.trapezoid_count, R.bcd_cell_count);
  std::cout << "[pgn_holes] cells " << R.bcd_cell_count << ", trapezoids " << R.trapezoid_count << ", coverage "
            << 100 * m.coverage_rate << " %, overlap " << 100 * m.overlap_rate << " %, length ratio "
            << m.length_ratio << ", turns " << m.turns << "\n";
}

TEST(Boustrophedon, BadInputThrows) {
  const Ring outer = square(0, 0, 10, 10, true);
  auto kind = [&](auto&& f) {
    try { f(); } catch (const Error& e) { return int(e.kind()); }
    return -1;
  };
  EXPECT_EQ(kind([&] { boustrophedon_coverage(outer, {}, 0.0); }), int(Error_kind::invalid_argument));
  EXPECT_EQ(kind([&] { boustrophedon_coverage({Point_2(0, 0), Point_2(1, 1)}, {}, 0.1); }),
            int(Error_kind::invalid_input));
  EXPECT_EQ(kind([&] { boustrophedon_coverage({Point_2(0, 0), Point_2(1, 1), Point_2(2, 2)}, {}, 0.1); }),
            int(Error_kind::invalid_input));
  // a hole crossing the outer ring
  EXPECT_EQ(kind([&] { boustrophedon_coverage(outer, {square(8, 8, 12, 9, false)}, 0.1); }),
            int(Error_kind::invalid_input));
}

// ------------------------------------------------------------------ issue 12
// The domains of issue 12 at their usual tool radii: the chosen sweep direction is
// never worse than the fixed 0° it replaces, every part of the free space is
// planned (narrow passages join the parts), nothing leaves the domain.

namespace {

struct Issue_domain {
  Polygon_domain d;
  double radius;
};

Issue_domain issue_domain(const std::string& name) {
  const std::string dir = CGAL_QD_TEST_DATA_DIR;
  if (name == "pgn_holes") return {read_polygon_domain(dir + "/pgn_holes.dat"), 0.15};
  if (name == "sample_2") return {read_polygon_domain(dir + "/sample_2.dat"), 1.5};
  if (name == "donut") return {three_hole_donut(), 0.15};
  if (name == "four_hole") return {four_hole_domain(), 0.15};
  if (name == "ee_field") return {read_polygon_domain(dir + "/ee_field_103_obstacles.wkt"), 1.5};
  return {read_polygon_domain(dir + "/nl_field_188_obstacles.wkt"), 1.5};
}

double path_length(const Coverage_path& p) {
  double L = 0;
  for (std::size_t i = 0; i + 1 < p.points.size(); ++i) L += std::sqrt(CGAL::squared_distance(p.points[i], p.points[i + 1]));
  return L;
}

void check_issue_domain(const std::string& name) {
  const Issue_domain D = issue_domain(name);
  const double d = D.radius;
  Boustrophedon_options fixed;
  fixed.sweep_angle_deg = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const Boustrophedon_result R0 = boustrophedon_coverage(D.d.outer, D.d.holes, d, fixed);
  const auto t1 = std::chrono::steady_clock::now();
  const Boustrophedon_result R = boustrophedon_coverage(D.d.outer, D.d.holes, d);
  const auto t2 = std::chrono::steady_clock::now();

  // the choice: never longer than the fixed direction it replaces (0° is a candidate)
  EXPECT_LE(path_length(R.path), path_length(R0.path) * (1 + 1e-12)) << name;
  EXPECT_LE(R.sweep_candidates.size(), 24u) << name;
  EXPECT_TRUE(std::any_of(R.sweep_candidates.begin(), R.sweep_candidates.end(),
                          [](const Boustrophedon_sweep_candidate& c) { return c.angle_deg == 0; }))
      << name;
  // every part planned: nothing dropped, passages measured
  EXPECT_EQ(R.unreachable_lanes, 0u) << name;
  EXPECT_EQ(R0.unreachable_lanes, 0u) << name;
  EXPECT_EQ(R.component_order.size(), R.components.size()) << name;
  for (const auto& p : R.passages) {
    EXPECT_GT(p.length, 0) << name;
    EXPECT_LE(p.length_below_clearance, p.length * (1 + 1e-12)) << name;
  }
  EXPECT_EQ(R.passages.empty(), R.warnings.empty()) << name;

  const Surface_mesh dom = mesh_of(D.d.outer, D.d.holes);
  const Coverage_measures m = measure_coverage(dom, R.path, d, report_measure_options(d));
  const Coverage_measures m0 = measure_coverage(dom, R0.path, d, report_measure_options(d));
  const Point_coverage pc = check_point_coverage(dom, R.path, d);
  EXPECT_EQ(m.length_outside_domain, 0.0) << name;
  // the tool leaves the domain only where a passage squeezes through a neck
  // narrower than 2δ (sample_2.dat: about 34 of 2560)
  double squeezed = 0;
  for (const auto& p : R.passages) squeezed += p.length_below_clearance;
  EXPECT_LE(m.length_tool_outside, 1e-3 * m.length + squeezed) << name;
  // every reachable part covered: no point that a disk of radius δ inside the
  // domain reaches is missed (end lanes at the clearance ends, lanes that run
  // deeper into the headland where they end on slanted edges)
  std::string where;  // the first few, to find them on the picture
  for (std::size_t i = 0; i < pc.missed.size() && i < 8; ++i)
    where += " (" + std::to_string(pc.missed[i].x()) + ", " + std::to_string(pc.missed[i].y()) + ")";
  // sample_2.dat missed 26 of 30927 points in `cgal_qd plan --check` before the
  // headland followed the true erosion round sharp corners, and 7 after, in a
  // sliver between the headland and a lane that a bump of the boundary clips; the
  // safety net drives such pockets at the end
  EXPECT_EQ(pc.uncovered_reachable, 0u) << name << ": worst gap " << pc.worst_reachable_gap << ", at" << where;
  // by area: sample_2.dat has 3 % of its area in tips narrower than 2δ that no tool
  // disk reaches (the points there are counted unreachable above)
  EXPECT_GE(m.coverage_rate, name == "sample_2" ? 0.975 : 0.995) << name;
  EXPECT_GE(m.coverage_rate, m0.coverage_rate - 0.005) << name;  // the angle costs at most half a point
  std::cout << "[" << name << "] angle " << R.sweep_angle_deg << " (" << R.sweep_candidates.size()
            << " tried), parts " << R.components.size() << ", passages " << R.passages.size() << "\n"
            << "  | " << name << " | before (0°) | " << 100 * m0.coverage_rate << " | " << 100 * m0.overlap_rate
            << " | " << m0.length_ratio << " | " << m0.turns << " | 0 | "
            << std::chrono::duration<double>(t1 - t0).count() << " |\n"
            << "  | " << name << " | after | " << 100 * m.coverage_rate << " | " << 100 * m.overlap_rate << " | "
            << m.length_ratio << " | " << m.turns << " | " << R.sweep_angle_deg << " | "
            << std::chrono::duration<double>(t2 - t1).count() << " |\n"
            << "  cell transfers " << R.cell_transfer_length << " (straight " << R.cell_tour_length << ", bound "
            << R.cell_tour_lower_bound << ")\n"
            << "  point check: missed " << pc.uncovered_reachable << ", unreachable " << pc.unreachable << " of "
            << pc.points << "; tool outside " << m.length_tool_outside << " of " << m.length << "\n";
}

} // namespace

TEST(BoustrophedonIssue12, PgnHoles) { check_issue_domain("pgn_holes"); }
TEST(BoustrophedonIssue12, Sample2) { check_issue_domain("sample_2"); }
TEST(BoustrophedonIssue12, ThreeHoleDonut) { check_issue_domain("donut"); }
TEST(BoustrophedonIssue12, FourHoleDomain) { check_issue_domain("four_hole"); }
TEST(BoustrophedonIssue12, EeField) { check_issue_domain("ee_field"); }
TEST(BoustrophedonIssue12, NlField) { check_issue_domain("nl_field"); }

// A thin hole whose tip points into the field (a 5.7° wedge): the mitred offset's
// corner lies twenty clearances beyond the tip, so a headland on it never came near
// the tip; on the true erosion it rounds the tip at the clearance.
TEST(Boustrophedon, HeadlandRoundsTheTipOfAThinHole) {
  const Ring outer = {Point_2(0, 0), Point_2(20, 0), Point_2(20, 20), Point_2(0, 20)};
  const Ring hole = {Point_2(4, 9.5), Point_2(14, 10), Point_2(4, 10.5)};
  const double d = 1;
  Boustrophedon_options opt;
  opt.sweep_angle_deg = 90; // lanes across the wedge
  const Boustrophedon_result R = boustrophedon_coverage(outer, {hole}, d, opt);
  const Point_2 front(15, 10); // the tip (14, 10) plus the clearance along the wedge's axis
  std::vector<CGAL::Segment_2<Kernel>> edges;
  for (const Ring* r : {&outer, &hole})
    for (std::size_t i = 0; i < r->size(); ++i) edges.emplace_back((*r)[i], (*r)[(i + 1) % r->size()]);
  double headland_to_front = 1e300, nearest_boundary = 1e300;
  for (std::size_t i = 0; i < R.path.size(); ++i) {
    const Point_2 p(R.path.points[i].x(), R.path.points[i].y());
    for (const auto& e : edges) nearest_boundary = std::min(nearest_boundary, std::sqrt(CGAL::squared_distance(p, e)));
    if (i + 1 < R.path.size() && R.path.tags[i] == Path_tag::perimeter) {
      const CGAL::Segment_2<Kernel> s(p, Point_2(R.path.points[i + 1].x(), R.path.points[i + 1].y()));
      headland_to_front = std::min(headland_to_front, std::sqrt(CGAL::squared_distance(front, s)));
    }
  }
  // round the tip at the clearance (the mitred loop passed 1.05 away from `front`)
  EXPECT_LE(headland_to_front, 0.02 * d);
  EXPECT_GE(nearest_boundary, d * (1 - 1e-9)); // and never inside the clearance
  const Surface_mesh dom = mesh_of(outer, {hole});
  EXPECT_EQ(check_point_coverage(dom, R.path, d).uncovered_reachable, 0u);
}

// Two rooms joined by a corridor narrower than twice the clearance: the free space
// is in two parts, the path covers both and crosses the corridor by a passage.
TEST(Boustrophedon, NarrowCorridorJoinsTwoParts) {
  const Ring outer = {Point_2(0, 0), Point_2(4, 0), Point_2(4, 1.8), Point_2(6, 1.8), Point_2(6, 0),
                      Point_2(10, 0), Point_2(10, 4), Point_2(6, 4), Point_2(6, 2.2), Point_2(4, 2.2),
                      Point_2(4, 4), Point_2(0, 4)};
  const double d = 0.25;  // corridor 0.4 wide < 2 d
  Boustrophedon_options opt;
  opt.sweep_angle_deg = 0;
  const Boustrophedon_result R = boustrophedon_coverage(outer, {}, d, opt);
  EXPECT_EQ(R.components.size(), 2u);
  ASSERT_EQ(R.passages.size(), 1u);
  EXPECT_GE(R.passages[0].length, 2.0 - 1e-9);  // at least the corridor's length
  EXPECT_GT(R.passages[0].length_below_clearance, 0);
  EXPECT_LT(R.passages[0].clearance_kept, d);
  EXPECT_EQ(R.unreachable_lanes, 0u);
  EXPECT_EQ(R.warnings.size(), 1u);
  std::size_t tagged = 0;
  for (std::size_t i = 0; i + 1 < R.path.size(); ++i) tagged += R.path.tags[i] == Path_tag::passage;
  EXPECT_GT(tagged, 0u);
  for (const auto& c : R.components) EXPECT_GT(c.lane_pieces, 0u);
  const Surface_mesh dom = mesh_of(outer, {});
  const Coverage_measures m = measure_coverage(dom, R.path, d);
  EXPECT_EQ(m.length_outside_domain, 0.0);
  EXPECT_GT(m.length_passage, 0.0);
  const Point_coverage pc = check_point_coverage(dom, R.path, d);
  EXPECT_EQ(pc.uncovered_reachable, 0u);
}

TEST(Boustrophedon, SweepCandidates) {
  // a rectangle rotated by 30°: its edges give lanes at 30° and 120°, i.e. sweeps at 120° and 30°
  const double c = std::cos(pi / 6), s = std::sin(pi / 6);
  Ring r;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0, 0}, {10, 0}, {10, 2}, {0, 2}})
    r.emplace_back(c * x - s * y, s * x + c * y);
  const std::vector<double> a = internal::bcd_sweep_candidates(r, 15, 24);
  EXPECT_LE(a.size(), 24u);
  ASSERT_GE(a.size(), 2u);
  EXPECT_NEAR(a[0], 120, 1e-6);  // the long edges first
  EXPECT_NEAR(a[1], 30, 1e-6);
  EXPECT_TRUE(std::find(a.begin(), a.end(), 0.0) != a.end());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = i + 1; j < a.size(); ++j) EXPECT_GE(internal::bcd_angle_gap(a[i], a[j]), 1.0 - 1e-9);
  EXPECT_EQ(internal::bcd_sweep_candidates(r, 15, 5).size(), 5u);
  // the chosen direction runs the lanes along the strip: far fewer turns than across it
  Boustrophedon_options opt;
  opt.objective = Boustrophedon_objective::turns;
  const Boustrophedon_result R = boustrophedon_coverage(r, {}, 0.1, opt);
  EXPECT_LT(internal::bcd_angle_gap(R.sweep_angle_deg, 120), 1e-6);
  opt.sweep_angle_deg = 30;
  const Boustrophedon_result across = boustrophedon_coverage(r, {}, 0.1, opt);
  EXPECT_LT(2 * internal::bcd_score(R, R.sweep_angle_deg).turns, internal::bcd_score(across, 30).turns);
  EXPECT_EQ(across.sweep_candidates.size(), 1u);
}

// The cell order: at one sweep direction, the tour over the cells' corners (and the
// loops round the holes) moves less between them than the depth-first order of old,
// and its straight-line length is at least the bound it reports.
namespace {

void check_cell_order(const std::string& name, bool strictly_shorter) {
  const Issue_domain D = issue_domain(name);
  Boustrophedon_options tour, dfs;
  // the direction the automatic choice keeps
  const double angle = boustrophedon_coverage(D.d.outer, D.d.holes, D.radius).sweep_angle_deg;
  tour.sweep_angle_deg = dfs.sweep_angle_deg = angle;
  dfs.cell_order = Boustrophedon_cell_order::depth_first;
  const Boustrophedon_result T = boustrophedon_coverage(D.d.outer, D.d.holes, D.radius, tour);
  const Boustrophedon_result F = boustrophedon_coverage(D.d.outer, D.d.holes, D.radius, dfs);
  const Surface_mesh dom = mesh_of(D.d.outer, D.d.holes);
  const Coverage_measures mt = measure_coverage(dom, T.path, D.radius, report_measure_options(D.radius));
  const Coverage_measures mf = measure_coverage(dom, F.path, D.radius, report_measure_options(D.radius));
  std::cout << "[" << name << " order] angle " << angle << ": transfers (tag) " << mf.length_transfer << " -> "
            << mt.length_transfer << ", into cells " << F.cell_transfer_length << " -> " << T.cell_transfer_length
            << " (straight " << T.cell_tour_length << ", bound " << T.cell_tour_lower_bound << "), length "
            << mf.length << " -> " << mt.length << "\n";
  EXPECT_GE(T.cell_tour_length, T.cell_tour_lower_bound * (1 - 1e-12)) << name;
  EXPECT_GE(T.cell_transfer_length, T.cell_tour_length * (1 - 1e-9)) << name;  // routes are never shorter than straight
  if (strictly_shorter) {
    EXPECT_LT(mt.length_transfer, mf.length_transfer) << name;
    EXPECT_LT(mt.length, mf.length) << name;
  } else {
    EXPECT_LE(mt.length_transfer, mf.length_transfer * 1.05 + 1e-9) << name;
  }
  EXPECT_EQ(T.lane_count, F.lane_count) << name;  // the same lanes and loops, in another order
  EXPECT_EQ(T.unreachable_lanes, 0u) << name;
}

} // namespace

TEST(BoustrophedonCellOrder, NlField) { check_cell_order("nl_field", true); }
TEST(BoustrophedonCellOrder, EeField) { check_cell_order("ee_field", true); }
TEST(BoustrophedonCellOrder, ThreeHoleDonut) { check_cell_order("donut", false); }
TEST(BoustrophedonCellOrder, FourHoleDomain) { check_cell_order("four_hole", false); }

// The tour solver alone: cells on a line, entered at either end, are visited in
// line order and the tour meets the bound (each cell entered from its neighbour).
TEST(BoustrophedonCellOrder, SolverOnALine) {
  std::vector<internal::Tour_stop> cells;
  for (int k : {3, 0, 4, 1, 2}) {
    internal::Tour_stop c;
    const internal::Vec3d a{10.0 * k, 0, 0}, b{10.0 * k + 8, 0, 0};
    c.entry = {a, b, a, b};
    c.exit = {b, a, b, a};
    c.valid = {true, true, false, false};
    cells.push_back(c);
  }
  internal::Open_tour_solver S(cells, internal::Vec3d{-1, 0, 0});
  const internal::Open_tour t = S.solve();
  ASSERT_EQ(t.order.size(), 5u);
  EXPECT_EQ(t.order, (std::vector<std::size_t>{1, 3, 4, 0, 2}));
  EXPECT_NEAR(t.length, 1 + 4 * 2, 1e-12);
  EXPECT_NEAR(S.lower_bound(), 1 + 4 * 2, 1e-12);
  EXPECT_GE(S.length(t), S.lower_bound() - 1e-12);
}

// The solver with the moves as they are driven (solve_with_moves): six runs x = 0..5,
// y from 0 to 10, driven either way, from (0, 0); a wall x = 2.5, y in [0.5, 11]
// between runs 2 and 3, which a move crossing it drives round its foot (2.5, 0.5).
// By straight joins the boustrophedon 0..5 is best (5 long), but its join
// (2, 10) -> (3, 10) is driven as 19.0: 23.0 in all. Driven, the best tour (found here
// by trying all 46 080) leaves the left runs at the wall's foot: 0 up, an empty
// diagonal to 1, 1 up, 2 down, under the foot to 3, 3, 4, 5: 4 + sqrt(101) = 14.05.
// The tour found is that one, and its length is its moves' driven lengths.
TEST(BoustrophedonCellOrder, SolverLearnsTheMovesAsDriven) {
  std::vector<internal::Tour_stop> runs;
  for (int k = 0; k < 6; ++k) {
    internal::Tour_stop r;
    const internal::Vec3d a{double(k), 0, 0}, b{double(k), 10, 0};
    r.entry = {a, b, a, b};
    r.exit = {b, a, b, a};
    r.valid = {true, true, false, false};
    runs.push_back(r);
  }
  const internal::Vec3d foot{2.5, 0.5, 0};
  auto dist = [](const internal::Vec3d& p, const internal::Vec3d& q) { return internal::norm3(internal::sub3(p, q)); };
  auto driven = [&](const internal::Vec3d& p, const internal::Vec3d& q) {
    if ((p[0] - 2.5) * (q[0] - 2.5) < 0) {
      const double y = p[1] + (q[1] - p[1]) * (2.5 - p[0]) / (q[0] - p[0]);
      if (y >= 0.5) return dist(p, foot) + dist(foot, q);
    }
    return dist(p, q);
  };
  const internal::Vec3d start = runs[0].entry[0];
  int asked = 0;
  auto move = [&](std::size_t from, int fv, std::size_t to, int tv) {
    ++asked;
    return driven(from == internal::Open_tour_solver::from_start ? start : runs[from].exit[fv], runs[to].entry[tv]);
  };
  auto driven_length = [&](const internal::Open_tour& t) {
    double L = driven(start, runs[t.order[0]].entry[t.variant[0]]);
    for (std::size_t i = 1; i < t.order.size(); ++i)
      L += driven(runs[t.order[i - 1]].exit[t.variant[i - 1]], runs[t.order[i]].entry[t.variant[i]]);
    return L;
  };
  internal::Open_tour_solver S(runs, start);
  const internal::Open_tour straight = S.solve();
  ASSERT_EQ(straight.order.size(), 6u);
  EXPECT_NEAR(straight.length, 5, 1e-12);
  EXPECT_NEAR(driven_length(straight), 4 + 2 * std::sqrt(0.25 + 9.5 * 9.5), 1e-9);
  const internal::Open_tour t = S.solve_with_moves(straight, move);
  ASSERT_EQ(t.order.size(), 6u);
  std::vector<std::size_t> sorted = t.order;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_NEAR(t.length, driven_length(t), 1e-9);
  double optimum = 1e300;
  internal::Open_tour any;
  any.order = {0, 1, 2, 3, 4, 5};
  any.variant.assign(6, 0);
  do {
    for (int ways = 0; ways < 64; ++ways) {
      for (int i = 0; i < 6; ++i) any.variant[std::size_t(i)] = (ways >> i) & 1;
      optimum = std::min(optimum, driven_length(any));
    }
  } while (std::next_permutation(any.order.begin(), any.order.end()));
  EXPECT_NEAR(optimum, 4 + std::sqrt(101.0), 1e-9);
  EXPECT_NEAR(t.length, optimum, 1e-9);
  EXPECT_GT(asked, 0);
  EXPECT_LT(asked, 6 * 6 * 4);  // asked of the tours' moves, not of every pair
}
