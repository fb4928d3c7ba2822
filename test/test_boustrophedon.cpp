// Tests of the boustrophedon cellular decomposition baseline (boustrophedon.h),
// scored with the coverage measures. The domains are triangulated here with a
// constrained Delaunay triangulation, so the test does not depend on the mesher.

#include <CGAL_QD/boustrophedon.h>
#include <CGAL_QD/coverage_measures.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>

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
  const Boustrophedon_result R = boustrophedon_coverage(outer, holes, 0.25);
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
  const Boustrophedon_result R = boustrophedon_coverage(outer, {diamond}, 0.1);
  EXPECT_EQ(R.bcd_cell_count, 4u);
  EXPECT_EQ(R.trapezoid_count, 6u);
  // an outer ring with a notch pointing against the sweep adds a split and a merge
  const Ring notched = {Point_2(0, 0), Point_2(4, 0), Point_2(4, 4), Point_2(0, 4), Point_2(2, 2)};
  const Boustrophedon_result N = boustrophedon_coverage(notched, {}, 0.1);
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
