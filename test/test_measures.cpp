// Tests of the coverage measures (coverage_measures.h) and the path files (path_io.h).
// The domains are built here (structured triangulations), so these tests do not
// depend on the polygon mesher.

#include <CGAL_QD/boustrophedon.h>
#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/path.h>
#include <CGAL_QD/path_io.h>
#include <CGAL_QD/point_coverage.h>
#include <CGAL_QD/polygon_domain.h>
#include <CGAL_QD/report_json.h>
#include <CGAL_QD/synthetic_domains.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <sstream>

using namespace CGAL_QD;

namespace {

const double pi = 3.14159265358979323846;

/// [0,L]² as an N×N grid of squares, each cut into two triangles.
Surface_mesh square_mesh(double L, int N) {
  Surface_mesh m;
  std::vector<Surface_mesh::Vertex_index> v;
  for (int j = 0; j <= N; ++j)
    for (int i = 0; i <= N; ++i) v.push_back(m.add_vertex(Point_3(L * i / N, L * j / N, 0)));
  auto id = [&](int i, int j) { return v[j * (N + 1) + i]; };
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) {
      m.add_face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      m.add_face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return m;
}

/// The lateral surface of the cylinder of radius R, z ∈ [0, H] (an open annulus).
Surface_mesh cylinder_mesh(double R, double H, int Nt, int Nz) {
  Surface_mesh m;
  std::vector<Surface_mesh::Vertex_index> v;
  for (int j = 0; j <= Nz; ++j)
    for (int i = 0; i < Nt; ++i) {
      const double t = 2 * pi * i / Nt;
      v.push_back(m.add_vertex(Point_3(R * std::cos(t), R * std::sin(t), H * j / Nz)));
    }
  auto id = [&](int i, int j) { return v[j * Nt + (i % Nt)]; };
  for (int j = 0; j < Nz; ++j)
    for (int i = 0; i < Nt; ++i) {
      m.add_face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      m.add_face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return m;
}

/// Appends the straight run from a to b cut into pieces no longer than `step`
/// (so that a pass is many consecutive segments, as planners produce).
void add_run(Coverage_path& p, Point_3 a, Point_3 b, double step, Path_tag tag) {
  const int m = std::max(1, int(std::ceil(std::sqrt(CGAL::squared_distance(a, b)) / step)));
  if (p.points.empty() || p.points.back() != a) p.push_back(a, tag);
  else p.tags.back() = tag;
  for (int i = 1; i <= m; ++i) p.push_back(a + (b - a) * (double(i) / m), tag);
}

/// Boustrophedon on [0,L]²: lanes y ∈ ys from x = δ to L − δ, alternately left to
/// right and back, joined by straight vertical turns along x = δ and x = L − δ.
Coverage_path boustrophedon(double L, double d, const std::vector<double>& ys, double step) {
  Coverage_path p;
  bool right = true;
  for (std::size_t i = 0; i < ys.size(); ++i) {
    const double x0 = right ? d : L - d, x1 = right ? L - d : d;
    if (i > 0) add_run(p, p.points.back(), Point_3(x0, ys[i], 0), step, Path_tag::turn);
    add_run(p, Point_3(x0, ys[i], 0), Point_3(x1, ys[i], 0), step, Path_tag::lane);
    right = !right;
  }
  return p;
}

std::vector<double> lanes(int n, double d) {
  std::vector<double> ys;
  for (int i = 1; i <= n; ++i) ys.push_back((2 * i - 1) * d);
  return ys;
}

// The square [0,L]² with L = 10 and δ = 0.5 has n = L/(2δ) = 10 lanes.
const double L = 10, delta = 0.5;
const int n_lanes = 10;
const double quarter = (1 - pi / 4) * delta * delta;  // the uncovered part of a δ×δ corner cell

} // namespace

// Exact covered area of the straight boustrophedon (lanes at y = δ, 3δ, …, L − δ;
// turns along x = δ and x = L − δ):
//  * the band x ∈ [δ, L−δ] is covered completely: lane i covers y ∈ [y_i − δ, y_i + δ]
//    and these bands tile [0, L];
//  * the side strips x ∈ [0, δ] and [L−δ, L] split into 2n "corner cells" of size δ×δ
//    per side: above and below each lane end. A cell adjacent to a turn on that side
//    is covered (the turn segment on x = δ covers the strip beside it entirely);
//    otherwise only the quarter disc of radius δ around the lane end covers it, and
//    δ² − πδ²/4 = (1 − π/4)δ² stays uncovered (the next lane end's disc does not
//    reach into it: the two discs only touch at the cell corner).
//  * each side has 2n cells, n − 1 turns in total each cover 2 cells, so
//    4n − 2(n−1) = 2n + 2 cells are uncovered:
//        uncovered = (2n + 2)(1 − π/4)δ²,   coverage = 1 − uncovered / L².
// For n = 10, δ = 0.5: uncovered = 22 · 0.2146 · 0.25 = 1.1805, coverage 0.988195.
TEST(Measures, SquareBoustrophedonMatchesAnalyticCoverage) {
  const Surface_mesh dom = square_mesh(L, 20);
  const Coverage_path path = boustrophedon(L, delta, lanes(n_lanes, delta), delta / 2);
  const Coverage_measures m = measure_coverage(dom, path, delta);

  const double exact_uncovered = (2 * n_lanes + 2) * quarter;
  const double exact_coverage = 1 - exact_uncovered / (L * L);
  EXPECT_EQ(m.method, "planar");
  EXPECT_NEAR(m.domain_area, L * L, 1e-9);
  EXPECT_NEAR(m.coverage_rate, exact_coverage, 0.005 * exact_coverage);
  // the much stricter check on the small uncovered area itself
  EXPECT_NEAR(m.uncovered_area, exact_uncovered, 0.03 * exact_uncovered)
      << "coverage " << m.coverage_rate << " exact " << exact_coverage;
  // Lanes 2δ apart touch but do not overlap. The only overlap is at the 2(n − 1)
  // right-angle corners: on the inner side of a corner V, the points within δ of
  // both legs but farther than δ from V are left by the tool before V and swept
  // again after it: a δ×δ square minus the quarter disc, (1 − π/4)δ² per corner.
  const double exact_overlap = 2 * (n_lanes - 1) * quarter;
  EXPECT_NEAR(m.overlap_area, exact_overlap, 0.01 * exact_overlap);
  const double exact_length = n_lanes * (L - 2 * delta) + (n_lanes - 1) * 2 * delta;
  EXPECT_NEAR(m.length, exact_length, 1e-9);
  EXPECT_NEAR(m.lower_bound, L * L / (2 * delta), 1e-9);
  EXPECT_NEAR(m.length_ratio, exact_length / (L * L / (2 * delta)), 1e-12);
  EXPECT_EQ(m.turns, std::size_t(2 * (n_lanes - 1)));
  EXPECT_NEAR(m.length_turn, (n_lanes - 1) * 2 * delta, 1e-9);
  EXPECT_NEAR(m.length_outside_domain, 0.0, 1e-12);
  // lanes at exactly δ from the boundary: the tool touches it but does not leave
  EXPECT_NEAR(m.length_tool_outside, 0.0, 1e-12);
  EXPECT_FALSE(m.sample_cap_reached);
  EXPECT_LE(m.sample_spacing, delta / 4 + 1e-15);
  std::cout << "[boustrophedon] coverage " << m.coverage_rate << " (exact " << exact_coverage << "), uncovered "
            << m.uncovered_area << " (exact " << exact_uncovered << "), samples " << m.sample_count << "\n";

  // a finer sampling converges to the exact value
  Measure_options fine;
  fine.sample_spacing = delta / 16;
  const Coverage_measures mf = measure_coverage(dom, path, delta, fine);
  EXPECT_NEAR(mf.uncovered_area, exact_uncovered, 0.01 * exact_uncovered);
  EXPECT_LT(std::abs(mf.uncovered_area - exact_uncovered), std::abs(m.uncovered_area - exact_uncovered) + 1e-3);
}

TEST(Measures, GridAndAabbTreeAgree) {
  const Surface_mesh dom = square_mesh(L, 20);
  Coverage_path path = boustrophedon(L, delta, lanes(n_lanes, delta), delta / 2);
  add_run(path, path.points.back(), Point_3(3, 3, 0), delta / 2, Path_tag::transfer);  // crosses earlier lanes
  Measure_options a, b;
  b.proximity_index = Proximity_index::aabb_tree;
  const auto t0 = std::chrono::steady_clock::now();
  const Coverage_measures ma = measure_coverage(dom, path, delta, a);
  const auto t1 = std::chrono::steady_clock::now();
  const Coverage_measures mb = measure_coverage(dom, path, delta, b);
  const auto t2 = std::chrono::steady_clock::now();
  EXPECT_EQ(ma.covered_area, mb.covered_area);
  EXPECT_EQ(ma.overlap_area, mb.overlap_area);
  EXPECT_GT(ma.overlap_area, 0.5);  // the diagonal transfer crosses other passes
  std::cout << "[index] grid " << std::chrono::duration<double>(t1 - t0).count() << " s, aabb "
            << std::chrono::duration<double>(t2 - t1).count() << " s for " << ma.sample_count << " samples\n";
}

// One lane (lane 5, y = 9δ) removed: lane 4 (which runs right to left) turns up
// along x = δ directly to lane 6, and the later lanes keep alternating. The
// δ-neighbourhood of that long turn (x = δ, y ∈ [7δ, 11δ]) is x ∈ [0, 2δ] inside the
// gap band y ∈ [8δ, 10δ], so the gap left uncovered is the rectangle
// [2δ, L] × [8δ, 10δ] of area 2δ(L − 2δ). The corner cells: 9 lanes have 36, the
// 8 turns cover 16, so 20 quarter-deficits (1 − π/4)δ² remain, as in the full path.
TEST(Measures, DeliberateGapMeasuresGapArea) {
  const Surface_mesh dom = square_mesh(L, 20);
  std::vector<double> ys = lanes(n_lanes, delta);
  ys.erase(ys.begin() + 4);
  const Coverage_path path = boustrophedon(L, delta, ys, delta / 2);
  const Coverage_measures m = measure_coverage(dom, path, delta);
  const double gap = 2 * delta * (L - 2 * delta);
  const double measured_gap = m.uncovered_area - 20 * quarter;
  EXPECT_NEAR(measured_gap, gap, 0.01 * gap);
  EXPECT_NEAR(m.overlap_area, 16 * quarter, 0.01 * 16 * quarter);  // 8 turns, 16 corners
  std::cout << "[gap] measured " << measured_gap << " exact " << gap << "\n";
}

// After the full boustrophedon (ending at (δ, L−δ), lane 10 runs right to left)
// the robot leaves the square to the left, drives down outside it at x = −2δ (more
// than δ from Ω, so it sweeps nothing), and crosses the square again along lane 5
// (y = 9δ) from x = −2δ to L + 2δ. Inside Ω that second pass sweeps the band
// [0, L] × [8δ, 10δ]. The first pass covers all of that band except the two corner
// cells of lane 5 not adjacent to a turn (lane 5 runs left to right; its left
// turn comes from below, its right turn goes up), 2δL − 2(1 − π/4)δ². Add the
// inner-corner overlaps of the 18 corners of the boustrophedon (see the first
// test) except the two of lane 5, which lie in the band: overlap = 2δL + 14(1 − π/4)δ²
// (the two corners of the transfer are more than δ outside Ω).
// Path off Ω: 2δ (leaving) + 10δ (down) + 2δ + 2δ (before and after the crossing)
// = 16δ. Tool outside: that, plus the last δ of the exit inside Ω (within δ of
// x = 0) and the first and last δ of the crossing: 19δ.
TEST(Measures, RevisitedStripMeasuresOverlap) {
  const Surface_mesh dom = square_mesh(L, 20);
  Coverage_path path = boustrophedon(L, delta, lanes(n_lanes, delta), delta / 2);
  const double y5 = 9 * delta;
  add_run(path, path.points.back(), Point_3(-2 * delta, L - delta, 0), delta / 2, Path_tag::transfer);
  add_run(path, path.points.back(), Point_3(-2 * delta, y5, 0), delta / 2, Path_tag::transfer);
  add_run(path, path.points.back(), Point_3(L + 2 * delta, y5, 0), delta / 2, Path_tag::lane);
  const Coverage_measures m = measure_coverage(dom, path, delta);
  const double overlap = 2 * delta * L + 14 * quarter;
  EXPECT_NEAR(m.overlap_area, overlap, 0.01 * overlap);
  // coverage: 22 deficits of the boustrophedon, minus the 2 in the band, minus the
  // 2 beside the end of lane 10 that the exit covers
  EXPECT_NEAR(m.uncovered_area, 18 * quarter, 0.05 * 18 * quarter);
  EXPECT_NEAR(m.length_outside_domain, 16 * delta, 1e-9);
  // (each of the 3 ends where the tool reaches the boundary moves by δ·tool_tolerance)
  EXPECT_NEAR(m.length_tool_outside, 19 * delta, 3.5e-3 * delta);
  EXPECT_EQ(m.turns, std::size_t(2 * (n_lanes - 1) + 2));
  std::cout << "[revisit] overlap " << m.overlap_area << " exact " << overlap << "\n";
}

// Two robots: the boustrophedon and a second robot driving lane 5 once more. The
// second robot's δ-neighbourhood (a stadium) lies inside the first robot's lane-5
// neighbourhood, and passes of different robots are always distinct, so the
// overlap is the stadium, 2δ(L − 2δ) + πδ², plus the inner-corner overlaps of the
// 16 corners of the first robot that lie outside it (see the first test).
TEST(Measures, TwoRobotsOverlapAndPerRobotNumbers) {
  const Surface_mesh dom = square_mesh(L, 20);
  Coverage_path path = boustrophedon(L, delta, lanes(n_lanes, delta), delta / 2);
  Coverage_path second;
  add_run(second, Point_3(delta, 9 * delta, 0), Point_3(L - delta, 9 * delta, 0), delta / 2, Path_tag::lane);
  path.append_robots(second);
  ASSERT_EQ(path.robot_count(), 2u);
  const Coverage_measures m = measure_coverage(dom, path, delta);
  const double overlap = 2 * delta * (L - 2 * delta) + pi * delta * delta + 16 * quarter;
  EXPECT_NEAR(m.overlap_area, overlap, 0.01 * overlap);
  ASSERT_EQ(m.robot_lengths.size(), 2u);
  EXPECT_NEAR(m.robot_lengths[1], L - 2 * delta, 1e-9);
  EXPECT_NEAR(m.length, m.robot_lengths[0] + m.robot_lengths[1], 1e-9);
  EXPECT_EQ(m.robot_turns[0], std::size_t(2 * (n_lanes - 1)));
  EXPECT_EQ(m.robot_turns[1], 0u);  // nothing counted across the robot boundary
}

TEST(Measures, TurnsOnZigZag) {
  const Surface_mesh dom = square_mesh(L, 10);
  // 90° corners at every interior vertex of a zig-zag, with duplicate points that
  // must be skipped and a gentle 30° bend that must not count
  Coverage_path p;
  int expected = 0;
  for (int i = 0; i <= 8; ++i) {
    p.push_back(Point_3(1 + i, (i % 2) ? 2 : 1, 0));
    if (i == 3) p.push_back(Point_3(1 + i, 2, 0));  // duplicate: degenerate segment
    if (i > 0 && i < 8) ++expected;
  }
  const Point_3 last = p.points.back();
  // the last diagonal runs (1, −1) (i = 8 is even, at y = 1); going up (0, 1) is a
  // 135° change: one more turn
  p.push_back(Point_3(last.x(), last.y() + 1, 0));
  ++expected;
  p.push_back(Point_3(last.x() + std::sin(30 * pi / 180), last.y() + 1 + std::cos(30 * pi / 180), 0));  // 30°
  const Coverage_measures m = measure_coverage(dom, p, 0.5);
  EXPECT_EQ(m.turns, std::size_t(expected));

  Measure_options strict;
  strict.turn_angle_deg = 136;
  EXPECT_EQ(measure_coverage(dom, p, 0.5, strict).turns, 0u);
  Measure_options loose;
  loose.turn_angle_deg = 29;
  EXPECT_EQ(measure_coverage(dom, p, 0.5, loose).turns, std::size_t(expected + 1));
}

TEST(Measures, TurnWindowCatchesSampledArcs) {
  const Surface_mesh dom = square_mesh(L, 10);
  // a U-turn drawn as a semicircle of radius δ with 64 segments (2.8° each)
  Coverage_path p;
  p.push_back(Point_3(2, 4, 0));
  const double d = 0.5;
  for (int i = 0; i <= 64; ++i) {
    const double t = -pi / 2 + pi * i / 64;
    p.push_back(Point_3(5 + d * std::cos(t), 4.5 + d * std::sin(t), 0));
  }
  p.push_back(Point_3(2, 5, 0));
  EXPECT_EQ(measure_coverage(dom, p, d).turns, 0u);  // consecutive segments never differ by 45°
  Measure_options w;
  w.turn_window = d;
  // the window of δ spans 57°; a turn is counted each time the heading has moved
  // more than 45° since the last one: after 45°+, 90°+ and 135°+ of the 180°
  EXPECT_EQ(measure_coverage(dom, p, d, w).turns, 3u);
}

// Helical path on the cylinder R = 1, z ∈ [0, 2], pitch P, δ = 0.1, extended two
// turns beyond both ends so that the ends of the patch see an endless helix.
// Unrolled, the cylinder is the periodic plane and the helix a family of parallel
// lines with perpendicular spacing s = P cos α, tan α = P / (2πR). Geodesic distance
// is planar distance there, so the geodesic δ-coverage is exactly 2δ/s when s ≥ 2δ,
// and when δ ≤ s ≤ 2δ everything is covered and a fraction (2δ − s)/s is swept twice
// (neighbouring turns are distinct passes). The measure uses 3D distance: a chord is
// shorter than its arc, so the Euclidean neighbourhood contains the geodesic one and
// is contained in the geodesic neighbourhood of radius δ(1 + δ²/(20R²)) (chord² ≥
// arc²(1 − φ²/12), φ ≤ δ/R): at δ/R = 0.1 that is 0.05 % more radius. The mesh (256
// facets around, sagitta 7.5e-5) and the polyline (720 points per turn) move points
// by < 1e-4 = 0.1 % of δ. So coverage ∈ 2δ/s · [0.999, 1.002]; the test allows 1 %
// for the sampling.
TEST(Measures, HelixOnCylinder) {
  const double R = 1, H = 2, d = 0.1;
  const Surface_mesh dom = cylinder_mesh(R, H, 256, 40);
  auto helix = [&](double P) {
    Coverage_path p;
    const int per_turn = 720;
    const double z0 = -2 * P, z1 = H + 2 * P;
    const int n = int(std::ceil((z1 - z0) / P * per_turn));
    for (int i = 0; i <= n; ++i) {
      const double t = 2 * pi * i / per_turn;
      p.push_back(Point_3(R * std::cos(t), R * std::sin(t), z0 + P * i / per_turn));
    }
    return p;
  };
  {
    const double P = 0.4;
    const double s = P * std::cos(std::atan(P / (2 * pi * R)));
    const Coverage_measures m = measure_coverage(dom, helix(P), d);
    EXPECT_EQ(m.method, "surface-euclidean-3d");
    EXPECT_NEAR(m.coverage_rate, 2 * d / s, 0.01 * 2 * d / s);
    EXPECT_LT(m.overlap_rate, 1e-3);
    EXPECT_EQ(m.turns, 0u);
    // off the surface: the 2 extra turns at each end, less the tolerance band
    // (0.05δ) next to each boundary circle where a point still counts as on it
    const double turn_len = std::sqrt(std::pow(2 * pi * R, 2) + P * P);
    const double tol = 0.05 * d;
    EXPECT_NEAR(m.length_outside_domain, (4 * P - 2 * tol) / P * turn_len, 0.005 * 4 * turn_len);
    // tool outside: everything below z = δ or above H − δ
    EXPECT_NEAR(m.length_tool_outside, (4 * P + 2 * d) / P * turn_len, 0.005 * 4 * turn_len);
    std::cout << "[helix P=0.4] coverage " << m.coverage_rate << " geodesic " << 2 * d / s << ", samples "
              << m.sample_count << "\n";
  }
  {
    const double P = 0.125;
    const double s = P * std::cos(std::atan(P / (2 * pi * R)));
    const Coverage_measures m = measure_coverage(dom, helix(P), d);
    EXPECT_GT(m.coverage_rate, 0.999);
    EXPECT_NEAR(m.overlap_rate, (2 * d - s) / s, 0.01 * (2 * d - s) / s);
    std::cout << "[helix P=0.125] overlap " << m.overlap_rate << " geodesic " << (2 * d - s) / s << "\n";
  }
}

TEST(Measures, CoverageFieldIsConsistentWithMeasures) {
  const Surface_mesh dom = square_mesh(L, 20);
  std::vector<double> ys = lanes(n_lanes, delta);
  ys.erase(ys.begin() + 4);
  const Coverage_path path = boustrophedon(L, delta, ys, delta / 2);
  Measure_options opt;
  opt.keep_samples = true;
  const Coverage_field F = coverage_field(dom, path, delta, opt);
  const Coverage_measures m = measure_coverage(dom, path, delta, opt);
  ASSERT_EQ(F.face_coverage.size(), num_faces(dom));
  double covered = 0, sample_area = 0;
  std::size_t f = 0;
  for (auto fd : faces(dom)) {
    covered += F.face_coverage[f++] * CGAL::Polygon_mesh_processing::face_area(fd, dom);
  }
  for (const auto& s : F.samples) sample_area += s.area;
  EXPECT_NEAR(covered, m.covered_area, 1e-7);
  EXPECT_NEAR(sample_area, L * L, 1e-7);
  EXPECT_EQ(F.samples.size(), m.leaf_count);
  EXPECT_GT(m.leaf_count, m.sample_count);  // refined along the coverage boundary
  // a face inside the gap band (around (5, 4.5)) is uncovered, one on lane 1 covered
  std::size_t in_gap = 0, on_lane = 0;
  for (const auto& s : F.samples) {
    if (std::abs(s.point.x() - 5) < 0.2 && std::abs(s.point.y() - 4.5) < 0.2) { EXPECT_EQ(s.passes, 0u); ++in_gap; }
    if (std::abs(s.point.x() - 5) < 0.2 && std::abs(s.point.y() - 0.5) < 0.2) { EXPECT_EQ(s.passes, 1u); ++on_lane; }
  }
  EXPECT_GT(in_gap, 0u);
  EXPECT_GT(on_lane, 0u);
}

TEST(Measures, SampleCapIsReported) {
  const Surface_mesh dom = square_mesh(L, 20);
  const Coverage_path path = boustrophedon(L, delta, lanes(n_lanes, delta), delta / 2);
  Measure_options opt;
  opt.max_samples = 5000;
  const Coverage_measures m = measure_coverage(dom, path, delta, opt);
  EXPECT_TRUE(m.sample_cap_reached);
  EXPECT_LE(m.sample_count, 5000u);
  EXPECT_GT(m.sample_spacing, delta / 4);
  EXPECT_NEAR(m.coverage_rate, 0.988, 0.01);
}

TEST(Measures, BadArgumentsThrow) {
  const Surface_mesh dom = square_mesh(L, 4);
  const Coverage_path path = boustrophedon(L, delta, lanes(2, delta), delta);
  auto kind = [&](auto&& f) {
    try { f(); } catch (const Error& e) { return int(e.kind()); }
    return -1;
  };
  EXPECT_EQ(kind([&] { measure_coverage(dom, path, 0.0); }), int(Error_kind::invalid_argument));
  EXPECT_EQ(kind([&] { measure_coverage(dom, path, std::nan("")); }), int(Error_kind::invalid_argument));
  Coverage_path one;
  one.push_back(Point_3(1, 1, 0));
  EXPECT_EQ(kind([&] { measure_coverage(dom, one, 0.5); }), int(Error_kind::invalid_input));
  Surface_mesh quad;
  auto a = quad.add_vertex(Point_3(0, 0, 0)), b = quad.add_vertex(Point_3(1, 0, 0)),
       c = quad.add_vertex(Point_3(1, 1, 0)), d = quad.add_vertex(Point_3(0, 1, 0));
  quad.add_face(a, b, c, d);
  EXPECT_EQ(kind([&] { measure_coverage(quad, path, 0.5); }), int(Error_kind::invalid_input));
  EXPECT_EQ(kind([&] { measure_coverage(Surface_mesh(), path, 0.5); }), int(Error_kind::invalid_input));
}

TEST(Measures, JsonReport) {
  const Surface_mesh dom = square_mesh(L, 10);
  const Coverage_path path = boustrophedon(L, delta, lanes(n_lanes, delta), delta / 2);
  const Coverage_measures m = measure_coverage(dom, path, delta);
  const nlohmann::json j = to_json(m);
  EXPECT_EQ(j["method"], "planar");
  EXPECT_DOUBLE_EQ(j["coverage_rate"].get<double>(), m.coverage_rate);
  EXPECT_EQ(j["turns"].get<std::size_t>(), m.turns);
  EXPECT_EQ(j["robots"].size(), 1u);
  const nlohmann::json j2 = m;  // ADL hook
  EXPECT_EQ(j, j2);
  std::ostringstream os;
  write_measures_text(os, m);
  EXPECT_NE(os.str().find("coverage rate"), std::string::npos);
}

// ------------------------------------------------- sweep, per-sample, error bound

namespace {

Measure_options per_sample() {
  Measure_options o;
  o.algorithm = Measure_algorithm::per_sample;
  return o;
}

/// The two evaluations count the same passes at the same samples, so the areas agree
/// up to the order of summation and the pieces are the same.
void expect_same_measures(const Coverage_measures& a, const Coverage_measures& b, const char* what) {
  EXPECT_NEAR(a.covered_area, b.covered_area, 1e-9 * a.domain_area) << what;
  EXPECT_NEAR(a.overlap_area, b.overlap_area, 1e-9 * a.domain_area) << what;
  EXPECT_NEAR(a.coverage_error_bound, b.coverage_error_bound, 1e-9 * a.domain_area) << what;
  EXPECT_EQ(a.leaf_count, b.leaf_count) << what;
  EXPECT_EQ(a.sample_count, b.sample_count) << what;
}

} // namespace

TEST(Measures, SweepAndPerSampleAgree) {
  const Surface_mesh dom = square_mesh(L, 20);
  // a gap, a revisited lane and a second robot: passes that begin, end, split and join
  std::vector<double> ys = lanes(n_lanes, delta);
  ys.erase(ys.begin() + 4);
  Coverage_path path = boustrophedon(L, delta, ys, delta / 2);
  path.start_robot();
  add_run(path, Point_3(delta, 5 * delta, 0), Point_3(L - delta, 5.5 * delta, 0), delta / 3, Path_tag::lane);
  const Coverage_measures s = measure_coverage(dom, path, delta);
  EXPECT_EQ(s.algorithm, "sweep");
  const Coverage_measures p = measure_coverage(dom, path, delta, per_sample());
  EXPECT_EQ(p.algorithm, "per-sample");
  expect_same_measures(s, p, "square");
  EXPECT_GT(s.overlap_area, 0.0);
  EXPECT_LT(s.coverage_rate, 0.99);

  // a surface: a helix on the cylinder
  const double R = 1, H = 2, d = 0.1, P = 0.3;
  const Surface_mesh cyl = cylinder_mesh(R, H, 64, 16);
  Coverage_path helix;
  for (int i = 0; i <= 400; ++i) {
    const double t = 2 * pi * 4 * i / 400.0;
    helix.push_back(Point_3(R * std::cos(t), R * std::sin(t), 0.2 + P * t / (2 * pi)));
  }
  expect_same_measures(measure_coverage(cyl, helix, d), measure_coverage(cyl, helix, d, per_sample()), "helix");
}

// The straight boustrophedon of the first test has an exact uncovered area; the
// stated bound must contain the error, and refining must shrink the bound. Its lanes
// touch exactly (2δ apart), so every point between two lanes is at distance δ from
// both and the band the bound counts runs along every lane: about 1 % of the area at
// the defaults, 4 % with the report options, against an actual error below 0.02 %.
TEST(Measures, ErrorBoundHoldsOnTheAnalyticSquare) {
  const Surface_mesh dom = square_mesh(L, 20);
  const Coverage_path path = boustrophedon(L, delta, lanes(n_lanes, delta), delta / 2);
  const double exact_uncovered = (2 * n_lanes + 2) * quarter;
  for (const auto& [o, most] : {std::pair{Measure_options{}, 0.015}, std::pair{report_measure_options(delta), 0.05}}) {
    const Coverage_measures m = measure_coverage(dom, path, delta, o);
    EXPECT_GT(m.coverage_error_bound, 0.0);
    EXPECT_LE(std::abs(m.uncovered_area - exact_uncovered), m.coverage_error_bound)
        << "spacing " << m.sample_spacing << " uncovered " << m.uncovered_area << " exact " << exact_uncovered;
    EXPECT_LT(m.coverage_error_bound, most * L * L);
    EXPECT_LT(std::abs(m.uncovered_area - exact_uncovered), 2e-4 * L * L);
  }
  Measure_options coarse;
  coarse.refine_depth = 1;
  EXPECT_GT(measure_coverage(dom, path, delta, coarse).coverage_error_bound,
            1.5 * measure_coverage(dom, path, delta).coverage_error_bound);
}

// The middle of a gap a little narrower than 2 delta is covered, but only 0.05 delta
// deep: the Lipschitz test leaves every piece there open. The exact test
// (triangle_covered: two lanes on either side of a line through the piece) closes
// them, so the pieces are no more than the samples plus the edge of the covered
// region, and the bound shrinks to that edge.
TEST(Measures, GapMiddlesAreCoveredWithoutRefinement) {
  // lanes 1.9 delta apart that run on beyond the square, so that the covered region
  // has no edge inside it: every piece is certain, none is split
  const double d = 0.5, W = 10;
  Coverage_path path;
  bool right = true;
  for (double y = -0.45 * d; y < W + d; y += 1.9 * d, right = !right) {
    const Point_3 a(right ? -2 * d : W + 2 * d, y, 0), b(right ? W + 2 * d : -2 * d, y, 0);
    if (!path.points.empty()) add_run(path, path.points.back(), a, d / 2, Path_tag::turn);
    add_run(path, a, b, d / 2, Path_tag::lane);
  }
  const Surface_mesh dom = square_mesh(W, 40);
  for (const Measure_options& o : {Measure_options{}, report_measure_options(d)}) {
    const Coverage_measures m = measure_coverage(dom, path, d, o);
    EXPECT_NEAR(m.coverage_rate, 1.0, 1e-9);
    // (a few pieces near a lane, whose corners are nearest to two segments of it and
    // one of the next lane, are still split; the Lipschitz test alone split every
    // piece along every gap's middle, more than the samples)
    EXPECT_LT(m.coverage_error_bound, 1e-3 * W * W);
    if (o.overlap_refine_depth == 0) {
      EXPECT_LT(double(m.leaf_count), 1.1 * double(m.sample_count));
    }
  }

  // and the test itself: a piece across the middle line is covered, one across a
  // gap wider than 2 delta is not, nor one that a third lane's end reaches into
  Coverage_path two;
  add_run(two, Point_3(0, 0, 0), Point_3(4, 0, 0), 0.5, Path_tag::lane);
  two.start_robot();
  add_run(two, Point_3(0, 1.9 * d, 0), Point_3(4, 1.9 * d, 0), 0.5, Path_tag::lane);
  const internal::Path_segments P(two, true);
  std::vector<std::uint32_t> all(P.size());
  for (std::uint32_t i = 0; i < P.size(); ++i) all[i] = i;
  const std::array<internal::Vec3d, 3> across = {{{2.0, 0.6 * d, 0}, {2.4, 1.3 * d, 0}, {1.7, 1.35 * d, 0}}};
  EXPECT_TRUE(internal::triangle_covered(P, across, d, all));
  EXPECT_FALSE(internal::triangle_covered(P, across, 0.9 * d, all));
  const std::array<internal::Vec3d, 3> beyond_end = {{{4.2, 0.6 * d, 0}, {4.6, 1.3 * d, 0}, {4.1, 1.35 * d, 0}}};
  EXPECT_FALSE(internal::triangle_covered(P, beyond_end, d, all));
  const std::array<internal::Vec3d, 3> inside_one = {{{1.0, 0.1 * d, 0}, {1.3, 0.2 * d, 0}, {1.1, -0.3 * d, 0}}};
  EXPECT_TRUE(internal::triangle_covered(P, inside_one, d, all));
}

namespace {

/// The measures `cgal_qd plan` reports (report_measure_options) against a much finer
/// evaluation, on a boustrophedon path: coverage within 0.2 %, and the difference
/// within the two stated bounds, which must both hold.
void expect_report_measures_agree(const Polygon_domain& poly, double d, const char* name) {
  const Surface_mesh mesh = mesh_polygon_domain(poly);
  const Boustrophedon_result B = boustrophedon_coverage(poly.outer, poly.holes, d);
  const Coverage_measures quick = measure_coverage(mesh, B.path, d, report_measure_options(d));
  Measure_options fine_opt;  // pieces of δ/128 at the coverage edge, δ/32 at the overlap edge
  fine_opt.refine_depth = 5;
  fine_opt.overlap_refine_depth = 3;
  const Coverage_measures fine = measure_coverage(mesh, B.path, d, fine_opt);
  std::cout << "[" << name << "] coverage " << quick.coverage_rate << " (bound " << quick.coverage_error_bound / quick.domain_area
            << ") fine " << fine.coverage_rate << " (bound " << fine.coverage_error_bound / fine.domain_area
            << "); overlap " << quick.overlap_rate << " fine " << fine.overlap_rate << "\n";
  EXPECT_NEAR(quick.coverage_rate, fine.coverage_rate, 0.002 * fine.coverage_rate) << name;
  EXPECT_LE(std::abs(quick.covered_area - fine.covered_area), quick.coverage_error_bound + fine.coverage_error_bound)
      << name;
  EXPECT_LT(fine.coverage_error_bound, quick.coverage_error_bound) << name;
  EXPECT_NEAR(quick.overlap_rate, fine.overlap_rate, 0.01) << name;
  EXPECT_LT(2 * quick.leaf_count, fine.leaf_count) << name;
}

} // namespace

TEST(Measures, ReportMeasuresAgreeWithFineOnesOnDonut) { expect_report_measures_agree(three_hole_donut(), 0.15, "donut"); }
TEST(Measures, ReportMeasuresAgreeWithFineOnesOnFourHoles) {
  expect_report_measures_agree(four_hole_domain(), 0.15, "four holes");
}
TEST(Measures, ReportMeasuresAgreeWithFineOnesOnField) {
  const Polygon_domain field = read_polygon_domain(std::string(CGAL_QD_EXAMPLES_DATA_DIR) + "/field_lonlat.geojson");
  ASSERT_TRUE(field.projection.has_value());
  expect_report_measures_agree(field, 5.0, "field");
}

// ------------------------------------------------------------------- path files

namespace {

Coverage_path sample_path() {
  Coverage_path p;
  p.push_back(Point_3(0.1, 0.2, 0.3), Path_tag::lane);
  p.push_back(Point_3(1.0 / 3, 2.5, -1e-7), Path_tag::turn);
  p.push_back(Point_3(4, 5, 6), Path_tag::transfer);
  p.start_robot();
  p.push_back(Point_3(7, 8, 9), Path_tag::lane);
  p.push_back(Point_3(10, 11.125, 12), Path_tag::lane);
  return p;
}

void expect_same(const Coverage_path& a, const Coverage_path& b, double tol, bool tags = true) {
  ASSERT_EQ(a.points.size(), b.points.size());
  ASSERT_EQ(a.robot_count(), b.robot_count());
  for (std::size_t r = 0; r < a.robot_count(); ++r) EXPECT_EQ(a.robot_range(r), b.robot_range(r));
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_NEAR(a.points[i].x(), b.points[i].x(), tol);
    EXPECT_NEAR(a.points[i].y(), b.points[i].y(), tol);
    EXPECT_NEAR(a.points[i].z(), b.points[i].z(), tol);
    if (tags) { EXPECT_EQ(a.tags[i], b.tags[i]); }
  }
}

template <class F>
std::string error_of(F&& f) {
  try { f(); } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error_kind::invalid_input);
    return e.what();
  }
  return "(no error)";
}

} // namespace

TEST(PathIO, RoundTrips) {
  const Coverage_path p = sample_path();
  {
    std::stringstream ss;
    write_csv(ss, p);
    expect_same(p, read_csv(ss), 0.0);
  }
  {
    std::stringstream ss;
    write_obj(ss, p);
    expect_same(p, read_obj(ss), 0.0);
  }
  {
    // metres → "degrees" and back, as for a lon/lat input
    Path_write_options w;
    w.to_file = [](const Point_2& q) { return Point_2(7 + q.x() / 1e5, 46 + q.y() / 1e5); };
    Path_read_options r;
    r.from_file = [](const Point_2& q) { return Point_2((q.x() - 7) * 1e5, (q.y() - 46) * 1e5); };
    std::stringstream ss;
    write_geojson(ss, p, w);
    const nlohmann::json j = nlohmann::json::parse(ss.str());
    EXPECT_EQ(j["type"], "FeatureCollection");
    ASSERT_EQ(j["features"].size(), 2u);
    EXPECT_NEAR(j["features"][1]["geometry"]["coordinates"][0][0].get<double>(), 7.00007, 1e-12);
    ss.seekg(0);
    expect_same(p, read_geojson(ss, r), 1e-8);
  }
  {
    // planar path: GeoJSON positions are [x, y]
    Coverage_path q;
    q.push_back(Point_3(1, 2, 0));
    q.push_back(Point_3(3, 4, 0));
    std::stringstream ss;
    write_geojson(ss, q);
    EXPECT_EQ(nlohmann::json::parse(ss.str())["features"][0]["geometry"]["coordinates"][0].size(), 2u);
    ss.seekg(0);
    expect_same(q, read_geojson(ss), 0.0);
  }
  {
    const std::string dir = ::testing::TempDir();
    for (const std::string ext : {".csv", ".geojson", ".obj"}) {
      const std::string fn = dir + "/cgal_qd_path_roundtrip" + ext;
      write_path(fn, p);
      expect_same(p, read_path(fn), 0.0);
    }
  }
}

TEST(PathIO, ReadsFilesFromOtherTools) {
  {
    std::istringstream in("1 2\n3 4\n5 6\n");  // blank separated, no header
    const Coverage_path p = read_csv(in);
    ASSERT_EQ(p.size(), 3u);
    EXPECT_EQ(p.points[2], Point_3(5, 6, 0));
  }
  {
    std::istringstream in("# exported\r\nlat;lon;alt;speed\r\n46.5;7.25;500;3\r\n46.6;7.5;510;3\r\n");
    const Coverage_path p = read_csv(in);
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p.points[0], Point_3(7.25, 46.5, 500));  // lon is x
  }
  {
    std::istringstream in("x,y,robot\n0,0,a\n1,0,a\n0,1,b\n1,1,b\n2,1,b\n");
    const Coverage_path p = read_csv(in);
    ASSERT_EQ(p.robot_count(), 2u);
    EXPECT_EQ(p.robot_range(1), std::make_pair(std::size_t(2), std::size_t(5)));
  }
  {
    std::istringstream in(R"({"type":"LineString","coordinates":[[0,0],[1,0],[1,1]]})");
    EXPECT_EQ(read_geojson(in).size(), 3u);
  }
  {
    std::istringstream in(R"({"type":"Feature","properties":null,
      "geometry":{"type":"MultiLineString","coordinates":[[[0,0],[1,0]],[[5,5,1],[6,5,1],[7,5,1]]]}})");
    const Coverage_path p = read_geojson(in);
    ASSERT_EQ(p.robot_count(), 2u);
    EXPECT_EQ(p.points[4], Point_3(7, 5, 1));
  }
  {
    // a feature collection with a base-station point next to the path
    std::istringstream in(R"({"type":"FeatureCollection","features":[
      {"type":"Feature","geometry":{"type":"Point","coordinates":[9,9]},"properties":{}},
      {"type":"Feature","geometry":{"type":"LineString","coordinates":[[0,0],[2,0]]},"properties":{}}]})");
    EXPECT_EQ(read_geojson(in).size(), 2u);
  }
  {
    // edge-by-edge polylines and relative indices
    std::istringstream in("o path\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nl 1 2\nl 2 3\nl -2 -1\nvt 0 0\n");
    const Coverage_path p = read_obj(in);
    ASSERT_EQ(p.robot_count(), 1u);
    ASSERT_EQ(p.size(), 4u);
    EXPECT_EQ(p.points[3], Point_3(0, 1, 0));
  }
}

TEST(PathIO, BadFilesThrowClearErrors) {
  auto csv = [](const std::string& s) { std::istringstream in(s); return read_csv(in); };
  auto gj = [](const std::string& s) { std::istringstream in(s); return read_geojson(in); };
  auto obj = [](const std::string& s) { std::istringstream in(s); return read_obj(in); };
  EXPECT_NE(error_of([&] { csv(""); }).find("empty"), std::string::npos);
  EXPECT_NE(error_of([&] { csv("x,y\n"); }).find("no path points"), std::string::npos);
  EXPECT_NE(error_of([&] { csv("x,y\n1,2\n3,abc\n"); }).find("line 3, y: 'abc' is not a number"), std::string::npos);
  EXPECT_NE(error_of([&] { csv("1,2\nnan,3\n"); }).find("not a finite number"), std::string::npos);
  EXPECT_NE(error_of([&] { csv("1,2\n"); }).find("at least 2"), std::string::npos);
  EXPECT_NE(error_of([&] { csv("a,b\n1,2\n"); }).find("no x/y"), std::string::npos);
  EXPECT_NE(error_of([&] { csv("x,y,tag\n0,0,lane\n1,1,hop\n"); }).find("unknown tag 'hop'"), std::string::npos);
  EXPECT_NE(error_of([&] { csv("x,y,robot\n0,0,1\n1,1,1\n2,2,2\n"); }).find("robot 1"), std::string::npos);
  EXPECT_NE(error_of([&] { gj("   "); }).find("empty"), std::string::npos);
  EXPECT_NE(error_of([&] { gj("{\"type\": \"LineString\", "); }).find("not valid JSON"), std::string::npos);
  EXPECT_NE(error_of([&] { gj(R"({"type":"Polygon","coordinates":[[[0,0],[1,0],[0,1],[0,0]]]})"); })
                .find("no LineString"),
            std::string::npos);
  EXPECT_NE(error_of([&] { gj(R"({"type":"LineString","coordinates":[[0,0],[1,"a"]]})"); }).find("not a number"),
            std::string::npos);
  EXPECT_NE(error_of([&] { gj(R"({"type":"LineString","coordinates":[[0,0]]})"); }).find("at least 2"),
            std::string::npos);
  EXPECT_NE(error_of([&] { obj(""); }).find("empty"), std::string::npos);
  EXPECT_NE(error_of([&] { obj("v 0 0 0\nv 1 0 0\nf 1 2 1\n"); }).find("no 'l'"), std::string::npos);
  EXPECT_NE(error_of([&] { obj("v 0 0 0\nv 1 0 0\nl 1 3\n"); }).find("out of range"), std::string::npos);
  EXPECT_NE(error_of([&] { obj("v 0 0 x\n"); }).find("not a number"), std::string::npos);
  EXPECT_NE(error_of([&] { obj("v 0 0 inf\nv 1 1 1\nl 1 2\n"); }).find("finite"), std::string::npos);
  EXPECT_NE(error_of([&] { read_path("path.kml"); }).find("cannot tell the path format"), std::string::npos);
  EXPECT_NE(error_of([&] { read_path("/nonexistent/dir/p.csv"); }).find("cannot open"), std::string::npos);
}

// check_point_coverage on the square: the straight boustrophedon above turns on every
// other gap at each side, so points of the side bands beside the other gaps are
// missed; a perimeter loop at distance δ closes them. The corner tips are unreachable
// by any disk of radius δ inside the square: exactly the points farther than δ from
// the inner square [δ, L − δ]² (the centres of such disks).
TEST(PointCoverage, CornersAreUnreachableAndAPerimeterLoopClosesTheSideBands) {
  const Surface_mesh dom = square_mesh(L, 40);
  Coverage_path path = boustrophedon(L, delta, lanes(n_lanes, delta), delta / 2);
  const double tol = 0.01;
  const Point_coverage zigzag = check_point_coverage(dom, path, delta, tol);
  std::size_t far_out = 0, out = 0;
  auto count = [&](const Point_3& p) {
    const double dx = std::max({delta - p.x(), p.x() - (L - delta), 0.0});
    const double dy = std::max({delta - p.y(), p.y() - (L - delta), 0.0});
    const double d = std::hypot(dx, dy);
    far_out += d > delta * (1 + tol);
    out += d > delta;
  };
  for (auto v : vertices(dom)) count(dom.point(v));
  for (auto f : faces(dom)) {
    auto h = halfedge(f, dom);
    count(CGAL::centroid(dom.point(source(h, dom)), dom.point(target(h, dom)), dom.point(target(next(h, dom), dom))));
  }
  EXPECT_EQ(zigzag.points, dom.number_of_vertices() + dom.number_of_faces());
  EXPECT_GE(zigzag.unreachable, far_out);
  EXPECT_LE(zigzag.unreachable, out);
  EXPECT_GT(far_out, 0u);
  EXPECT_GT(zigzag.uncovered_reachable, 0u);
  for (const Point_3& p : zigzag.missed) EXPECT_TRUE(p.x() < delta || p.x() > L - delta) << p;
  EXPECT_NEAR(zigzag.worst_reachable_gap, std::sqrt(2.0) * delta, 0.05 * delta); // a side point beside a lane end

  add_run(path, path.points.back(), Point_3(delta, delta, 0), delta / 2, Path_tag::transfer);
  for (const Point_3& q : {Point_3(L - delta, delta, 0), Point_3(L - delta, L - delta, 0), Point_3(delta, L - delta, 0),
                           Point_3(delta, delta, 0)})
    add_run(path, path.points.back(), q, delta / 2, Path_tag::perimeter);
  const Point_coverage closed = check_point_coverage(dom, path, delta, tol);
  EXPECT_EQ(closed.uncovered_reachable, 0u);
  EXPECT_LE(closed.worst_reachable_gap, delta * (1 + tol));
  EXPECT_EQ(closed.unreachable, zigzag.unreachable);
  EXPECT_THROW(check_point_coverage(dom, path, 0.0), Error);
}
