// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Planar-domain input: readers (WKT, GeoJSON, CGAL text), validation, lon/lat
// projection, meshing, and the synthetic test domains. Expected values are
// computed here independently of the code under test (shoelace areas, an
// equirectangular area estimate, boundary loops walked on the mesh).

#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/geographic_projection.h>
#include <CGAL_QD/internal/ring_locator.h>
#include <CGAL_QD/islands.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/polygon_domain.h>
#include <CGAL_QD/synthetic_domains.h>
#include <CGAL_QD/topology.h>

#include <CGAL/IO/OFF.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polyhedron_3.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace CGAL_QD;

const std::string test_data = CGAL_QD_TEST_DATA_DIR;
const std::string examples_data = CGAL_QD_EXAMPLES_DATA_DIR;

double shoelace(const std::vector<Point_2>& r)
{
  double a = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const Point_2& p = r[i];
    const Point_2& q = r[(i + 1) % r.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

std::string slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Rings of a CGAL polygon-with-holes text file, read with plain iostreams.
std::vector<std::vector<Point_2>> read_rings_independently(const std::string& text)
{
  std::istringstream in(text);
  std::vector<std::vector<Point_2>> rings;
  auto ring = [&in]() {
    std::size_t n = 0;
    in >> n;
    std::vector<Point_2> r;
    for (std::size_t i = 0; i < n; ++i) {
      double x, y;
      in >> x >> y;
      r.emplace_back(x, y);
    }
    return r;
  };
  rings.push_back(ring());
  std::size_t holes = 0;
  in >> holes;
  for (std::size_t k = 0; k < holes; ++k) rings.push_back(ring());
  return rings;
}

/// Boundary loops counted by walking border halfedges (not with the library).
std::size_t count_boundary_loops(const Surface_mesh& m)
{
  std::set<Surface_mesh::Halfedge_index> seen;
  std::size_t loops = 0;
  for (auto h : m.halfedges()) {
    if (!m.is_border(h) || seen.count(h)) continue;
    ++loops;
    auto c = h;
    do {
      seen.insert(c);
      c = m.next(c);
    } while (c != h);
  }
  return loops;
}

double mesh_area(const Surface_mesh& m)
{
  double a = 0;
  for (auto f : m.faces()) {
    auto h = m.halfedge(f);
    const Point_3& p = m.point(m.source(h));
    const Point_3& q = m.point(m.target(h));
    const Point_3& r = m.point(m.target(m.next(h)));
    a += 0.5 * ((q.x() - p.x()) * (r.y() - p.y()) - (r.x() - p.x()) * (q.y() - p.y()));
  }
  return a; // signed: positive only if every face is counterclockwise from +z
}

double max_edge_length(const Surface_mesh& m)
{
  double e = 0;
  for (auto ed : m.edges()) {
    auto h = m.halfedge(ed);
    e = std::max(e, std::sqrt(CGAL::squared_distance(m.point(m.source(h)), m.point(m.target(h)))));
  }
  return e;
}

/// Faces with three boundary vertices and at least one interior edge (the
/// configuration on which the harmonic forms vanish, DESIGN.md §3).
std::size_t count_boundary_only_faces(const Surface_mesh& m)
{
  std::size_t bad = 0;
  for (auto f : m.faces()) {
    bool all_boundary = true, some_interior_edge = false;
    for (auto h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
      all_boundary = all_boundary && m.is_border(m.target(h));
      some_interior_edge = some_interior_edge || !m.is_border(m.opposite(h));
    }
    if (all_boundary && some_interior_edge) ++bad;
  }
  return bad;
}

bool all_faces_ccw(const Surface_mesh& m)
{
  for (auto f : m.faces()) {
    auto h = m.halfedge(f);
    const Point_3& p = m.point(m.source(h));
    const Point_3& q = m.point(m.target(h));
    const Point_3& r = m.point(m.target(m.next(h)));
    if ((q.x() - p.x()) * (r.y() - p.y()) - (r.x() - p.x()) * (q.y() - p.y()) <= 0) return false;
  }
  return true;
}

/// Expects `f` to throw CGAL_QD::Error of kind invalid_input whose message
/// contains `word`.
template <class F>
void expect_invalid(F f, const std::string& word)
{
  try {
    f();
    ADD_FAILURE() << "no exception; expected one mentioning '" << word << "'";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error_kind::invalid_input) << e.what();
    EXPECT_NE(std::string(e.what()).find(word), std::string::npos)
      << "message '" << e.what() << "' does not contain '" << word << "'";
  }
}

// ------------------------------------------------------------------ CGAL text

TEST(PolygonInput, PgnHolesReadOrientedAndMeshed)
{
  const Polygon_domain d = read_polygon_domain(test_data + "/pgn_holes.dat");
  ASSERT_EQ(d.outer.size(), 6u);
  ASSERT_EQ(d.holes.size(), 3u);
  EXPECT_FALSE(d.projection);
  EXPECT_GT(shoelace(d.outer), 0);
  for (const auto& h : d.holes) {
    EXPECT_EQ(h.size(), 3u);
    EXPECT_LT(shoelace(h), 0);
  }
  const auto rings = read_rings_independently(slurp(test_data + "/pgn_holes.dat"));
  ASSERT_EQ(rings.size(), 4u);
  double holes = 0;
  for (std::size_t k = 1; k < rings.size(); ++k) holes += std::abs(shoelace(rings[k]));
  EXPECT_GT(holes, 0.0);
  const double expected = 49.0 - holes;
  EXPECT_NEAR(shoelace(d.outer), 49.0, 1e-12);
  EXPECT_NEAR(d.area(), expected, 1e-12);

  Polygon_meshing_options opt;
  opt.max_edge = 0.4;
  const Surface_mesh m = mesh_polygon_domain(d, opt);
  EXPECT_TRUE(CGAL::is_triangle_mesh(m));
  EXPECT_EQ(count_boundary_loops(m), 4u);
  EXPECT_NEAR(mesh_area(m), expected, 1e-9 * expected);
  EXPECT_TRUE(all_faces_ccw(m));
  EXPECT_EQ(count_boundary_only_faces(m), 0u);
  for (auto v : m.vertices()) EXPECT_EQ(m.point(v).z(), 0.0);
}

TEST(PolygonInput, OrientationIsFixedSilently)
{
  // pgn_holes.dat with every ring reversed (outer clockwise, holes counterclockwise).
  const std::string text =
    "6  6 9 8 6 7 1 3 0 0 4 1 7\n3\n3 4 4 4 5 1 5\n3 5 3 6 2 5 4\n3 4 2 3 3 3 2\n";
  const Polygon_domain d = parse_cgal_polygon_with_holes(text);
  EXPECT_GT(shoelace(d.outer), 0);
  for (const auto& h : d.holes) EXPECT_LT(shoelace(h), 0);
  const auto rings = read_rings_independently(text);
  EXPECT_NEAR(d.area(), std::abs(shoelace(rings[0])) - std::abs(shoelace(rings[1])) - std::abs(shoelace(rings[2])) -
                          std::abs(shoelace(rings[3])),
              1e-12);
  EXPECT_LT(shoelace(rings[0]), 0); // the input really was reversed
}

TEST(PolygonInput, CgalDemoSample2)
{
  const std::string text = slurp(test_data + "/sample_2.dat");
  // Independent count of the holes: the token after the outer ring.
  const std::size_t n_holes = read_rings_independently(text).size() - 1;
  ASSERT_GT(n_holes, 0u);

  const Polygon_domain d = read_polygon_domain(test_data + "/sample_2.dat");
  EXPECT_EQ(d.holes.size(), n_holes);
  Polygon_meshing_options opt;
  opt.target_faces = 6000;
  const Surface_mesh m = mesh_polygon_domain(d, opt);
  EXPECT_EQ(count_boundary_loops(m), n_holes + 1);
  EXPECT_NEAR(mesh_area(m), d.area(), 1e-9 * d.area());
  EXPECT_EQ(count_boundary_only_faces(m), 0u);
}

TEST(PolygonInput, CgalTextWithoutHoleCountIsAPolygon)
{
  const Polygon_domain d = parse_cgal_polygon_with_holes("4 0 0 20 0 20 10 0 10");
  EXPECT_TRUE(d.holes.empty());
  EXPECT_NEAR(d.area(), 200.0, 1e-12);
  expect_invalid([] { parse_cgal_polygon_with_holes("4 0 0 20 0 20"); }, "ends after");
}

// ------------------------------------------------------------------ meshing

TEST(PolygonMeshing, MaxEdgeRespected)
{
  for (double L : {0.8, 0.25}) {
    Polygon_meshing_options opt;
    opt.max_edge = L;
    const Surface_mesh m = mesh_polygon_domain(three_hole_donut(), opt);
    EXPECT_LE(max_edge_length(m), L * (1 + 1e-9));
    EXPECT_EQ(count_boundary_loops(m), 4u);
    EXPECT_EQ(count_boundary_only_faces(m), 0u);
  }
  Polygon_meshing_options opt;
  opt.max_edge = 0.5;
  const Surface_mesh m = mesh_polygon_domain(four_hole_domain(), opt);
  EXPECT_LE(max_edge_length(m), 0.5 * (1 + 1e-9));
}

// Mesh from the tool: every triangle within 2 delta of a boundary ring or of an
// island (constraint ring) has edges of at most delta / 2; the interior is coarser,
// so the mesh has far fewer faces than a uniform delta / 2 mesh. The island's
// outline is made of mesh edges and its inside is meshed.
namespace {
// A face of a planar mesh against a set of ring segments: its centroid, the
// centroid's distance to the nearest segment, its longest edge.
struct Face_near_rings { Point_2 centroid; double distance, longest; };
Face_near_rings face_near_rings(const Surface_mesh& m, Surface_mesh::Face_index f,
                                const std::vector<Kernel::Segment_2>& rings) {
  std::vector<Point_2> p;
  for (auto v : vertices_around_face(m.halfedge(f), m)) p.push_back(Point_2(m.point(v).x(), m.point(v).y()));
  Face_near_rings r{CGAL::centroid(p[0], p[1], p[2]), 1e300, 0};
  for (const auto& s : rings) r.distance = std::min(r.distance, std::sqrt(CGAL::squared_distance(r.centroid, s)));
  for (int k = 0; k < 3; ++k) r.longest = std::max(r.longest, std::sqrt(CGAL::squared_distance(p[k], p[(k + 1) % 3])));
  return r;
}
} // namespace

TEST(PolygonMeshing, ToolRadiusGradesTheMesh)
{
  const double delta = 0.15;
  const Polygon_domain donut = three_hole_donut();
  Polygon_domain without_first_hole = donut;
  without_first_hole.holes.erase(without_first_hole.holes.begin());
  Polygon_meshing_options opt;
  opt.tool_radius = delta;
  opt.target_faces = 2000; // interior edges of about 0.45
  opt.constraint_rings = {donut.holes.front()};
  const Surface_mesh m = mesh_polygon_domain(without_first_hole, opt);
  EXPECT_EQ(count_boundary_loops(m), 3u); // the island is meshed through
  std::vector<Kernel::Segment_2> rings;
  auto add = [&](const std::vector<Point_2>& r) {
    for (std::size_t i = 0; i < r.size(); ++i) rings.push_back({r[i], r[(i + 1) % r.size()]});
  };
  add(donut.outer);
  for (const auto& h : donut.holes) add(h);
  std::size_t near = 0;
  double longest_inside = 0;
  for (auto f : m.faces()) {
    const auto [c, d, longest] = face_near_rings(m, f, rings);
    if (d <= 2 * delta) {
      ++near;
      EXPECT_LE(longest, 0.5 * delta * (1 + 1e-9)) << "face at " << c;
    } else {
      longest_inside = std::max(longest_inside, longest);
    }
  }
  EXPECT_GT(near, 1000u);
  EXPECT_GT(longest_inside, 2 * delta); // graded: the interior is not at delta / 2
  Polygon_meshing_options uniform;
  uniform.max_edge = 0.5 * delta;
  EXPECT_LT(2 * m.number_of_faces(), mesh_polygon_domain(donut, uniform).number_of_faces());
  // the island's outline is in the mesh: its vertices are mesh vertices
  std::set<std::pair<double, double>> vertices;
  for (auto v : m.vertices()) vertices.insert({m.point(v).x(), m.point(v).y()});
  for (const Point_2& q : donut.holes.front()) EXPECT_TRUE(vertices.count({q.x(), q.y()})) << q;
  Polygon_meshing_options bad;
  bad.tool_radius = -1;
  EXPECT_THROW(mesh_polygon_domain(donut, bad), Error);
}

// Where the tool does not work (an island meshed through, the flat foliation's
// rectangle round a field) the delta/2 band is not needed: with a tool domain, the
// band is on its side of its rings only, and the mesh beyond them grades at once.
TEST(PolygonMeshing, ToolDomainPutsTheBandOnItsSideOnly)
{
  const double delta = 0.15;
  const Polygon_domain donut = three_hole_donut();
  // the donut inside a rectangle 2 delta beyond it, its outline and holes meshed through
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Point_2& p : donut.outer) {
    x0 = std::min(x0, p.x()); y0 = std::min(y0, p.y()); x1 = std::max(x1, p.x()); y1 = std::max(y1, p.y());
  }
  Polygon_domain rectangle;
  rectangle.outer = {Point_2(x0 - 2 * delta, y0 - 2 * delta), Point_2(x1 + 2 * delta, y0 - 2 * delta),
                     Point_2(x1 + 2 * delta, y1 + 2 * delta), Point_2(x0 - 2 * delta, y1 + 2 * delta)};
  Polygon_meshing_options both;
  both.tool_radius = delta;
  both.target_faces = 2000;
  both.constraint_rings = {donut.outer};
  both.constraint_rings.insert(both.constraint_rings.end(), donut.holes.begin(), donut.holes.end());
  Polygon_meshing_options inside = both;
  inside.tool_domain = donut;
  const Surface_mesh two_sided = mesh_polygon_domain(rectangle, both), one_sided = mesh_polygon_domain(rectangle, inside);
  std::vector<Kernel::Segment_2> rings;
  for (const auto& r : both.constraint_rings)
    for (std::size_t i = 0; i < r.size(); ++i) rings.push_back({r[i], r[(i + 1) % r.size()]});
  auto in_donut = [&](const Point_2& c) {
    if (CGAL::bounded_side_2(donut.outer.begin(), donut.outer.end(), c, Kernel()) != CGAL::ON_BOUNDED_SIDE) return false;
    for (const auto& h : donut.holes)
      if (CGAL::bounded_side_2(h.begin(), h.end(), c, Kernel()) != CGAL::ON_UNBOUNDED_SIDE) return false;
    return true;
  };
  struct Count { std::size_t in_band = 0, outside = 0; double longest_outside_band = 0; };
  auto count = [&](const Surface_mesh& m) {
    Count n;
    for (auto f : m.faces()) {
      const auto [c, d, longest] = face_near_rings(m, f, rings);
      if (!in_donut(c)) {
        ++n.outside;
        if (d > delta) n.longest_outside_band = std::max(n.longest_outside_band, longest);
      } else if (d <= 2 * delta) {
        ++n.in_band;
        EXPECT_LE(longest, 0.5 * delta * (1 + 1e-9)) << "face at " << c;
      }
    }
    return n;
  };
  const Count a = count(two_sided), b = count(one_sided);
  // the tool's side keeps its band, and about its face count
  EXPECT_GT(b.in_band, 1000u);
  EXPECT_NEAR(double(b.in_band), double(a.in_band), 0.1 * double(a.in_band));
  // the other side: far fewer faces, coarser beyond delta from the rings
  EXPECT_LT(2 * b.outside, a.outside);
  EXPECT_GT(b.longest_outside_band, 0.6 * delta);
  EXPECT_LT(one_sided.number_of_faces(), two_sided.number_of_faces());
  // the same islands and outline: every ring vertex is a mesh vertex
  std::set<std::pair<double, double>> vertices;
  for (auto v : one_sided.vertices()) vertices.insert({one_sided.point(v).x(), one_sided.point(v).y()});
  for (const auto& r : both.constraint_rings)
    for (const Point_2& q : r) EXPECT_TRUE(vertices.count({q.x(), q.y()})) << q;
}

// The strip-bucketed winding number gives bounded_side_2's answer off the ring: on a
// real field's outline (863 vertices, lon/lat projected), on its holes, on a
// non-convex synthetic ring, at random points of the bounding box and at points a
// hair off the ring's vertices.
TEST(RingLocator, AgreesWithBoundedSide)
{
  const Polygon_domain field = read_polygon_domain(test_data + "/ee_field_103_obstacles.wkt");
  const Polygon_domain four = four_hole_domain();
  std::vector<std::vector<Point_2>> rings = {field.outer, four.outer};
  rings.insert(rings.end(), field.holes.begin(), field.holes.end());
  rings.insert(rings.end(), four.holes.begin(), four.holes.end());
  std::mt19937 rng(7);
  for (const auto& ring : rings) {
    const internal::Ring_locator L(ring);
    const CGAL::Bbox_2 b = CGAL::bbox_2(ring.begin(), ring.end());
    std::uniform_real_distribution<double> x(b.xmin() - 1, b.xmax() + 1), y(b.ymin() - 1, b.ymax() + 1);
    std::vector<Point_2> points;
    for (int k = 0; k < 4000; ++k) points.emplace_back(x(rng), y(rng));
    for (const Point_2& p : ring)
      for (double dx : {-1e-7, 1e-7}) points.emplace_back(p.x() + dx, p.y() + 0.5 * dx);
    std::size_t inside = 0;
    for (const Point_2& q : points) {
      const CGAL::Bounded_side s = CGAL::bounded_side_2(ring.begin(), ring.end(), q, Kernel());
      if (s == CGAL::ON_BOUNDARY) continue;
      EXPECT_EQ(L.inside(q), s == CGAL::ON_BOUNDED_SIDE) << q;
      inside += s == CGAL::ON_BOUNDED_SIDE;
    }
    EXPECT_GT(inside, 0u);
    EXPECT_LT(inside, points.size());
  }
  EXPECT_FALSE(internal::Ring_locator({}).inside(Point_2(0, 0)));
}

TEST(PolygonMeshing, TargetFaceCount)
{
  for (std::size_t target : {2000u, 20000u}) {
    for (const Polygon_domain& d : {three_hole_donut(), five_hole_domain(), rectangle(3, 1)}) {
      Polygon_meshing_options opt;
      opt.target_faces = target;
      const Surface_mesh m = mesh_polygon_domain(d, opt);
      const double ratio = double(m.number_of_faces()) / double(target);
      EXPECT_GT(ratio, 1 / 1.5) << m.number_of_faces() << " faces for target " << target;
      EXPECT_LT(ratio, 1.5) << m.number_of_faces() << " faces for target " << target;
    }
  }
}

TEST(PolygonMeshing, NoBoundaryOnlyFaceOnRectangleCorners)
{
  // Coarse and fine: at every corner the mesher leaves a triangle made of the
  // corner and its two neighbours unless it is split.
  for (double L : {2.0, 1.0, 0.5, 0.13}) {
    Polygon_meshing_options opt;
    opt.max_edge = L;
    const Surface_mesh m = mesh_polygon_domain(rectangle(4, 2), opt);
    EXPECT_EQ(count_boundary_only_faces(m), 0u) << "max_edge " << L;
    EXPECT_LE(max_edge_length(m), L * (1 + 1e-9));
    EXPECT_NEAR(mesh_area(m), 8.0, 1e-12);
    // A corner vertex must have an interior neighbour.
    for (auto v : m.vertices()) {
      const Point_3& p = m.point(v);
      const bool corner = (p.x() == 0 || p.x() == 4) && (p.y() == 0 || p.y() == 2);
      if (!corner) continue;
      bool interior_neighbour = false;
      for (auto h : CGAL::halfedges_around_target(v, m))
        interior_neighbour = interior_neighbour || !m.is_border(m.source(h));
      EXPECT_TRUE(interior_neighbour) << "corner (" << p.x() << ", " << p.y() << ")";
    }
  }
  for (const Polygon_domain& d : {disk(1, 12), annulus(1, 2, 16), four_hole_domain(), five_hole_domain()}) {
    Polygon_meshing_options opt;
    opt.target_faces = 1500;
    EXPECT_EQ(count_boundary_only_faces(mesh_polygon_domain(d, opt)), 0u);
  }
}

TEST(PolygonMeshing, GenericMeshAndBadOptions)
{
  CGAL::Polyhedron_3<Kernel> poly;
  Polygon_meshing_options opt;
  opt.max_edge = 1.0;
  mesh_polygon_domain(rectangle(5, 3), poly, opt);
  EXPECT_TRUE(poly.is_valid());
  EXPECT_TRUE(CGAL::is_triangle_mesh(poly));
  EXPECT_GT(poly.size_of_facets(), 15u);

  auto bad_option = [](Polygon_meshing_options o) {
    try {
      mesh_polygon_domain(rectangle(1, 1), o);
      return false;
    } catch (const Error& e) {
      return e.kind() == Error_kind::invalid_argument;
    }
  };
  Polygon_meshing_options o;
  o.max_edge = -1;
  EXPECT_TRUE(bad_option(o));
  o.max_edge = 1e-7; // 1e14 triangles: refused, not attempted
  EXPECT_TRUE(bad_option(o));
  o = Polygon_meshing_options();
  o.angle_bound = 0.3;
  EXPECT_TRUE(bad_option(o));
}

// ------------------------------------------------------------------ WKT / GeoJSON

TEST(PolygonInput, WktParsesHolesAndMultipolygon)
{
  const Polygon_domain d =
    parse_wkt("polygon Z ((0 0 1, 20 0 1, 20 10 1, 0 10 1, 0 0 1), (2 2 0, 2 4 0, 4 4 0, 4 2 0, 2 2 0))");
  EXPECT_EQ(d.outer.size(), 4u); // closing vertex dropped
  ASSERT_EQ(d.holes.size(), 1u);
  EXPECT_NEAR(d.area(), 200.0 - 4.0, 1e-12);
  EXPECT_LT(shoelace(d.holes[0]), 0);

  const Polygon_domain m = parse_wkt("MULTIPOLYGON (((0 0, 20 0, 20 10, 0 10, 0 0)))");
  EXPECT_NEAR(m.area(), 200.0, 1e-12);
  expect_invalid([] { parse_wkt("MULTIPOLYGON (((0 0, 20 0, 20 10, 0 0)), ((30 0, 40 0, 40 10, 30 0)))"); },
                 "exactly one polygon");
  expect_invalid([] { parse_wkt("LINESTRING (0 0, 1 1)"); }, "not a polygon");
  expect_invalid([] { parse_wkt("POLYGON ((0 0, 20 0, 20 10, 0 0)"); }, "WKT");
  expect_invalid([] { parse_wkt("POLYGON ((0 0, 20 0, 20 10, 0 0)) trailing"); }, "after the polygon");
  expect_invalid([] { parse_wkt("POLYGON ((0 0, 20 0, 0 0))"); }, "at least 3");
  expect_invalid([] { parse_wkt("POLYGON ((0 0, 10 0, 20 0, 0 0))"); }, "zero area");
}

TEST(PolygonInput, WktRoundTripIsExact)
{
  for (const Polygon_domain& d : {three_hole_donut(), four_hole_domain(), five_hole_domain()}) {
    const Polygon_domain back = parse_wkt(to_wkt(d));
    EXPECT_EQ(back.outer, d.outer);
    EXPECT_EQ(back.holes, d.holes);
  }
}

TEST(PolygonInput, GeojsonRoundTripPlanar)
{
  // Small planar domain inside lon/lat range: the "crs" member written by
  // to_geojson keeps it planar on reading.
  Polygon_domain d = three_hole_donut(24);
  const std::string text = to_geojson(d);
  const Polygon_domain back = parse_geojson(text);
  EXPECT_FALSE(back.projection);
  EXPECT_EQ(back.outer, d.outer);
  EXPECT_EQ(back.holes, d.holes);
  // The same rings without the crs member are lon/lat by RFC 7946.
  nlohmann::json j = nlohmann::json::parse(text);
  j.erase("crs");
  const Polygon_domain geo = parse_geojson(j.dump());
  EXPECT_TRUE(geo.projection);
  EXPECT_GT(geo.area(), 1e10); // 10 degrees squared is ~1e11 m^2
  // ... unless the caller says no.
  Polygon_read_options planar;
  planar.geographic = Polygon_read_options::Geographic::no;
  EXPECT_FALSE(parse_geojson(j.dump(), planar).projection);
}

TEST(PolygonInput, GeojsonGeometryKinds)
{
  const std::string ring = "[[[0,0],[100,0],[100,50],[0,50],[0,0]]]";
  const std::string crs = R"("crs":{"type":"name","properties":{"name":"urn:ogc:def:crs:EPSG::2056"}})";
  for (const std::string& text : {
         "{\"type\":\"Polygon\",\"coordinates\":" + ring + "," + crs + "}",
         "{\"type\":\"MultiPolygon\",\"coordinates\":[" + ring + "]," + crs + "}",
         "{\"type\":\"Feature\",\"properties\":{},\"geometry\":{\"type\":\"Polygon\",\"coordinates\":" + ring + "}," + crs + "}",
         "{\"type\":\"FeatureCollection\"," + crs + ",\"features\":[{\"type\":\"Feature\",\"geometry\":{\"type\":\"Point\",\"coordinates\":[1,2]}},"
         "{\"type\":\"Feature\",\"geometry\":{\"type\":\"Polygon\",\"coordinates\":" + ring + "}}]}"}) {
    const Polygon_domain d = parse_geojson(text);
    EXPECT_FALSE(d.projection) << text;
    EXPECT_NEAR(d.area(), 5000.0, 1e-9) << text;
  }
  // Out of lon/lat range without crs: planar.
  EXPECT_FALSE(parse_geojson("{\"type\":\"Polygon\",\"coordinates\":[[[0,0],[500,0],[500,200],[0,0]]]}").projection);
  expect_invalid([] { parse_geojson("{\"type\":\"Point\",\"coordinates\":[1,2]}"); }, "polygon");
  expect_invalid([] { parse_geojson("{\"type\":\"Polygon\",\"coordinates\":[[[0,0],[1,0],[\"x\",1]]]}"); }, "position");
  expect_invalid([] { parse_geojson("{\"type\": \"Polygon\", "); }, "GeoJSON");
}

// ------------------------------------------------------------------ lon/lat

TEST(GeographicInput, FieldIsProjectedWithTrueArea)
{
  const std::string path = examples_data + "/field_lonlat.geojson";
  const Polygon_domain d = read_polygon_domain(path);
  ASSERT_TRUE(d.projection);
  EXPECT_EQ(d.holes.size(), 2u);

  // Independent estimate: local equirectangular projection on the mean sphere
  // (R = 6371008.8 m) around the first vertex, shoelace in metres.
  const nlohmann::json j = nlohmann::json::parse(slurp(path));
  const nlohmann::json* poly = nullptr;
  for (const auto& f : j["features"])
    if (f["geometry"]["type"] == "Polygon") poly = &f["geometry"]["coordinates"];
  ASSERT_NE(poly, nullptr);
  const double R = 6371008.8, deg = std::acos(-1.0) / 180;
  const double lon0 = (*poly)[0][0][0].get<double>(), lat0 = (*poly)[0][0][1].get<double>();
  double expected = 0;
  std::vector<Point_2> lonlat_vertices;
  for (std::size_t r = 0; r < poly->size(); ++r) {
    std::vector<Point_2> ring;
    for (const auto& p : (*poly)[r]) {
      const double lon = p[0].get<double>(), lat = p[1].get<double>();
      lonlat_vertices.emplace_back(lon, lat);
      ring.emplace_back(R * std::cos(lat0 * deg) * (lon - lon0) * deg, R * (lat - lat0) * deg);
    }
    expected += (r == 0 ? 1 : -1) * std::abs(shoelace(ring));
  }
  EXPECT_GT(expected, 5e4); // a field of some hectares, not of square degrees
  EXPECT_NEAR(d.area(), expected, 0.01 * expected);

  // Round trip through the projection.
  for (const Point_2& p : lonlat_vertices) {
    const Point_2 back = d.projection->inverse(d.projection->forward(p));
    EXPECT_NEAR(back.x(), p.x(), 1e-9);
    EXPECT_NEAR(back.y(), p.y(), 1e-9);
  }
  // Writers give back lon/lat, and reading that gives the same metres.
  const Polygon_domain again = parse_geojson(to_geojson(d));
  ASSERT_TRUE(again.projection);
  ASSERT_EQ(again.outer.size(), d.outer.size());
  for (std::size_t i = 0; i < d.outer.size(); ++i) {
    EXPECT_NEAR(again.outer[i].x(), d.outer[i].x(), 1e-6);
    EXPECT_NEAR(again.outer[i].y(), d.outer[i].y(), 1e-6);
  }
  const Polygon_domain from_wkt = parse_wkt(to_wkt(d)); // WKT: detected by looks_geographic
  ASSERT_TRUE(from_wkt.projection);
  EXPECT_NEAR(from_wkt.area(), d.area(), 1e-6 * d.area());

  // The field meshes like any planar domain, in metres.
  Polygon_meshing_options opt;
  opt.max_edge = 15;
  const Surface_mesh m = mesh_polygon_domain(d, opt);
  EXPECT_EQ(count_boundary_loops(m), 3u);
  EXPECT_LE(max_edge_length(m), 15 * (1 + 1e-9));
}

TEST(GeographicInput, ProjectionCopyMoveAndErrors)
{
  Geographic_projection a(8.5, 47.4);
  const Point_2 p = a.forward(8.51, 47.41);
  // 0.01 degree of longitude at 47.4 N is about 754 m, of latitude about 1112 m.
  EXPECT_NEAR(p.x(), 754, 3);
  EXPECT_NEAR(p.y(), 1112, 3);
  Geographic_projection b(a);
  Geographic_projection c(std::move(a));
  Geographic_projection d(0, 0);
  d = b;
  for (const Geographic_projection* g : {&b, &c, &d}) {
    const Point_2 q = g->forward(8.51, 47.41);
    EXPECT_EQ(q, p);
  }
  EXPECT_NE(b.description().find("transverse Mercator"), std::string::npos);
  EXPECT_THROW(Geographic_projection(200, 10), Error);
  EXPECT_THROW(Geographic_projection(0, 90), Error);

  EXPECT_TRUE(looks_geographic({Point_2(8.5, 47.4), Point_2(8.51, 47.41)}));
  EXPECT_FALSE(looks_geographic({Point_2(0, 0), Point_2(4, 3)}));     // a room in metres
  EXPECT_FALSE(looks_geographic({Point_2(8.5, 47.4), Point_2(18.5, 47.4)})); // 10 degrees wide
  EXPECT_FALSE(looks_geographic({Point_2(8.5, 147.4), Point_2(8.6, 147.5)})); // latitude > 90
  EXPECT_FALSE(looks_geographic({Point_2(0, 0), Point_2(0, 0), Point_2(std::nan(""), 1)}));

  Polygon_read_options yes;
  yes.geographic = Polygon_read_options::Geographic::yes;
  expect_invalid([&] { parse_wkt("POLYGON ((0 0, 500 0, 500 100, 0 0))", yes); }, "longitude/latitude");
  EXPECT_TRUE(parse_wkt("POLYGON ((1 1, 1.01 1, 1.01 1.01, 1 1))", yes).projection);
  EXPECT_TRUE(parse_wkt("SRID=4326;POLYGON ((1 1, 1.01 1, 1.01 1.01, 1 1))").projection);
  EXPECT_FALSE(parse_wkt("SRID=2056;POLYGON ((8.5 47.4, 8.51 47.4, 8.51 47.41, 8.5 47.4))").projection);
}

// ------------------------------------------------------------------ bad input

TEST(PolygonInput, BadFilesGiveClearErrors)
{
  const std::string bad = test_data + "/bad/";
  expect_invalid([&] { read_polygon_domain(bad + "empty.wkt"); }, "empty");
  expect_invalid([&] { read_polygon_domain(bad + "garbage.wkt"); }, "WKT");
  expect_invalid([&] { read_polygon_domain(bad + "nan.wkt"); }, "NaN");
  expect_invalid([&] { read_polygon_domain(bad + "self_intersecting.wkt"); }, "self-intersects");
  expect_invalid([&] { read_polygon_domain(bad + "hole_crosses_outer.wkt"); }, "crosses the outer ring");
  expect_invalid([&] { read_polygon_domain(bad + "holes_touch.wkt"); }, "hole 1 touches hole 2");
  expect_invalid([&] { read_polygon_domain(bad + "hole_outside.wkt"); }, "outside the outer ring");
  expect_invalid([&] { read_polygon_domain(bad + "two_polygons.geojson"); }, "exactly one polygon");
  expect_invalid([&] { read_polygon_domain(bad + "does_not_exist.wkt"); }, "cannot open");
  // Messages start with the path, so the CLI can print them as they are.
  try {
    read_polygon_domain(bad + "nan.wkt");
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(bad + "nan.wkt: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("outer ring, vertex 4"), std::string::npos) << e.what();
  }
}

TEST(PolygonInput, ValidationCases)
{
  const std::string sq = "(0 0, 10 0, 10 10, 0 10, 0 0)";
  expect_invalid([&] { parse_wkt("POLYGON (" + sq + ", (2 2, 4 2, 4 4, 2 4, 2 2), (4 4, 6 4, 6 6, 4 6, 4 4))"); },
                 "touches");                                                   // holes share a corner
  expect_invalid([&] { parse_wkt("POLYGON (" + sq + ", (0 2, 3 2, 3 4, 0 2))"); }, "touches the outer ring");
  expect_invalid([&] { parse_wkt("POLYGON (" + sq + ", (1 1, 9 1, 9 9, 1 9, 1 1), (3 3, 5 3, 5 5, 3 3))"); },
                 "inside hole 1");                                             // nested
  expect_invalid([&] { parse_wkt("POLYGON ((0 0, 10 0, 10 10, 5 0, 0 10, 0 0))"); }, "self-intersects"); // pinch
  expect_invalid([&] { parse_wkt("POLYGON ((0 0, 10 0, 10 10, 10 5, 10 12, 0 10, 0 0))"); }, "folds back");
  expect_invalid([&] { parse_wkt("POLYGON (" + sq + ", (2 2, 4 4, 4 2, 2 4, 2 2))"); }, "hole 1 self-intersects");
  expect_invalid([&] { parse_wkt("POLYGON ((0 0, 10 0, inf 10, 0 0))"); }, "finite");
  // Duplicates and a missing closing vertex are fine.
  const Polygon_domain d = parse_wkt("POLYGON ((0 0, 10 0, 10 0, 10 10, 0 10))");
  EXPECT_EQ(d.outer.size(), 4u);
  // validate_and_orient on a hand-made domain.
  Polygon_domain h;
  h.outer = {Point_2(0, 0), Point_2(0, 10), Point_2(10, 10), Point_2(10, 0)};
  validate_and_orient(h);
  EXPECT_GT(shoelace(h.outer), 0);
  Polygon_domain crossing = h;
  crossing.holes.push_back({Point_2(5, 5), Point_2(15, 5), Point_2(15, 6)});
  expect_invalid([&] { mesh_polygon_domain(crossing); }, "hole 1 crosses the outer ring");
}

// ------------------------------------------------------------------ issue 13

TEST(PolygonInput, CgalTextRationalsAndCounts)
{
  // CGAL's exact kernels write "p/q"; the hole is the triangle (1/4,1/4) (1/4,1/2) (1/2,1/4).
  const Polygon_domain d = read_polygon_domain(test_data + "/rational_pwh.dat");
  ASSERT_EQ(d.outer.size(), 4u);
  ASSERT_EQ(d.holes.size(), 1u);
  EXPECT_DOUBLE_EQ(d.area(), 1.5 * 1.5 - 0.5 * 0.25 * 0.25);
  EXPECT_EQ(std::count(d.outer.begin(), d.outer.end(), Point_2(1.5, 1.5)), 1);
  expect_invalid([] { parse_cgal_polygon_with_holes("3 0 0 1/0 0 0 1"); }, "coordinate of vertex 2");
  expect_invalid([] { parse_cgal_polygon_with_holes("3 0 0 1/x 0 0 1"); }, "coordinate of vertex 2");
  // Several polygons one after the other: the count is named.
  expect_invalid([&] { read_polygon_domain(test_data + "/bad/two_polygons.dat"); }, "holds 2 polygons");
  expect_invalid([] { parse_cgal_polygon_with_holes("3 0 0 1 0 0 1 0 3 5 5 6 5 5 6 0 3 8 8 9 8 8 9"); },
                 "holds 3 polygons");
  expect_invalid([] { parse_cgal_polygon_with_holes("3 0 0 1 0 0 1 0 junk"); }, "unexpected data after the last hole");
  // Counts the file cannot hold are refused by the count, without allocating.
  expect_invalid([&] { read_polygon_domain(test_data + "/bad/huge_count.dat"); }, "claims 1000000000 vertices");
  expect_invalid([&] { read_polygon_domain(test_data + "/bad/huge_hole_count.dat"); }, "claims 1000000000 holes");
  expect_invalid([] { parse_cgal_polygon_with_holes("99999999999999999999999 0 0"); }, "absurd");
}

TEST(PolygonInput, ByteOrderMarkAndGeometryCollection)
{
  const Polygon_domain bom = read_polygon_domain(test_data + "/bom_field.geojson");
  const Polygon_domain gc = read_polygon_domain(test_data + "/geometry_collection.geojson");
  ASSERT_TRUE(bom.projection && gc.projection);
  ASSERT_EQ(gc.holes.size(), 1u);
  EXPECT_NEAR(bom.area(), gc.area(), 1e-9 * gc.area()); // the same field with its pond
  EXPECT_GT(gc.area(), 45000.0);
  const std::string bom_text = "\xEF\xBB\xBF";
  EXPECT_EQ(parse_wkt(bom_text + "POLYGON((0 0, 10 0, 10 10, 0 0))").outer.size(), 3u);
  EXPECT_EQ(parse_geojson(bom_text + "{\"type\":\"Polygon\",\"coordinates\":[[[0,0],[500,0],[500,200],[0,0]]]}").outer.size(), 3u);
  EXPECT_EQ(parse_cgal_polygon_with_holes(bom_text + "3 0 0 1 0 0 1").outer.size(), 3u);
}

TEST(PolygonInput, FuzzFindings)
{
  // fuzz_geojson: nlohmann reports a number beyond double as out_of_range, not as a parse_error
  expect_invalid([] { parse_geojson("{\"type\":\"Polygon\",\"coordinates\":[[[6e666,0],[1,0],[0,1]]]}"); },
                 "not valid GeoJSON");
  expect_invalid([&] { read_polygon_domain(test_data + "/bad/number_overflow.geojson"); }, "number overflow");
  // nesting deep enough to overflow the stack of the recursive reader
  std::string deep = "{\"type\":\"Polygon\",\"coordinates\":[[[0,0],[1,0],[0,1]]]}";
  for (int k = 0; k < 40; ++k) deep = "{\"type\":\"GeometryCollection\",\"geometries\":[" + deep + "]}";
  expect_invalid([&] { parse_geojson(deep); }, "nested more than 32 deep");
}

TEST(GeographicInput, AntimeridianIsUnwrapped)
{
  // 0.0031 degrees of longitude across +-180 at latitude -16.8 (about 330 m by 220 m).
  const Polygon_domain d = read_polygon_domain(test_data + "/antimeridian.geojson");
  ASSERT_TRUE(d.projection);
  EXPECT_NEAR(std::abs(d.projection->reference_longitude()), 180.0, 0.01);
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const Point_2& p : d.outer) {
    xmin = std::min(xmin, p.x()); xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y()); ymax = std::max(ymax, p.y());
  }
  const double m_per_deg_lat = 110.8e3, m_per_deg_lon = 111.32e3 * std::cos(16.799 * std::acos(-1.0) / 180);
  EXPECT_NEAR(xmax - xmin, 0.0031 * m_per_deg_lon, 2.0);
  EXPECT_NEAR(ymax - ymin, 0.0020 * m_per_deg_lat, 2.0);
  ASSERT_EQ(d.holes.size(), 1u);
  // Written back in lon/lat, the longitudes are in [-180, 180] again.
  for (const auto& r : internal::rings_in_input_coordinates(d))
    for (const Point_2& p : r) EXPECT_LE(std::abs(p.x()), 180.0);
  // The same ring as WKT with SRID=4326, and forced lon/lat on plain WKT.
  Polygon_read_options yes;
  yes.geographic = Polygon_read_options::Geographic::yes;
  const Polygon_domain w = parse_wkt("POLYGON((179.9985 -16.8, -179.9984 -16.8, -179.9984 -16.798, 179.9985 -16.798))", yes);
  EXPECT_NEAR(w.area(), (xmax - xmin) * (ymax - ymin), 1e-3 * w.area());
  // Unwrapping does not make a domain out of a ring that spans the globe.
  expect_invalid([&] { parse_wkt("POLYGON((-170 0, 170 0, 170 1, -170 1))", yes); }, "spans");
}

// ------------------------------------------------------------------ synthetic domains and files

TEST(SyntheticDomains, GeometryAsDocumented)
{
  const double pi = std::acos(-1.0);
  auto ngon_area = [pi](double r, std::size_t n) { return 0.5 * double(n) * r * r * std::sin(2 * pi / double(n)); };
  const Polygon_domain donut = three_hole_donut();
  ASSERT_EQ(donut.holes.size(), 3u);
  EXPECT_EQ(donut.holes[0].size(), 96u);
  EXPECT_NEAR(donut.area(), 100 - ngon_area(1.2, 96) - ngon_area(1.0, 96) - ngon_area(1.3, 96), 1e-9);
  EXPECT_EQ(four_hole_domain().holes.size(), 4u);
  EXPECT_EQ(five_hole_domain().holes.size(), 5u);
  EXPECT_NEAR(annulus(1, 2, 64).area(), ngon_area(2, 64) - ngon_area(1, 64), 1e-9);
  EXPECT_NEAR(disk(3, 40).area(), ngon_area(3, 40), 1e-9);
  EXPECT_NEAR(rectangle(3, 2).area(), 6, 1e-12);
  EXPECT_THROW(annulus(2, 1, 10), Error);

  const Surface_mesh t = terrain_with_three_lakes(3000);
  EXPECT_EQ(count_boundary_loops(t), 4u);
  double zmin = 1e9, zmax = -1e9;
  for (auto v : t.vertices()) {
    zmin = std::min(zmin, t.point(v).z());
    zmax = std::max(zmax, t.point(v).z());
  }
  EXPECT_GT(zmax - zmin, 15.0); // tens of percent of the 100 m extent
  EXPECT_LT(zmax - zmin, 40.0);

  // the pillow over the donut: closed, genus = its holes, flat sheets at +-thickness/2
  // (most of it is farther than the rim from the boundary), two sheets and the rims
  const Surface_mesh pillow = holed_pillow(donut, 1.0, 0.5, 4000);
  const Topology<Surface_mesh> T = compute_topology(pillow);
  EXPECT_EQ(T.surface_class, Surface_class::closed_higher_genus);
  EXPECT_EQ(T.genus, 3);
  zmin = 1e9, zmax = -1e9;
  for (auto v : pillow.vertices()) {
    zmin = std::min(zmin, pillow.point(v).z());
    zmax = std::max(zmax, pillow.point(v).z());
  }
  EXPECT_NEAR(zmax, 0.5, 1e-12);
  EXPECT_NEAR(zmin, -0.5, 1e-12);
  double perimeter = 0;
  for (const auto* ring : [&donut] {
         std::vector<const std::vector<Point_2>*> rings{&donut.outer};
         for (const auto& h : donut.holes) rings.push_back(&h);
         return rings;
       }())
    for (std::size_t i = 0; i < ring->size(); ++i)
      perimeter += std::sqrt(CGAL::squared_distance((*ring)[i], (*ring)[(i + 1) % ring->size()]));
  const double area = CGAL::Polygon_mesh_processing::area(pillow);
  EXPECT_GT(area, 2 * donut.area());
  EXPECT_LT(area, 2 * donut.area() + 1.5 * perimeter * 1.0); // a rim is at most ~1.3 x thickness round
  EXPECT_THROW(holed_pillow(donut, 0, 0.5), Error);
}

TEST(SyntheticDomains, ExampleFilesMatchTheirGenerators)
{
  const Polygon_domain donut = read_polygon_domain(examples_data + "/three_hole_donut.wkt");
  EXPECT_EQ(donut.outer, three_hole_donut().outer);
  EXPECT_EQ(donut.holes, three_hole_donut().holes);
  EXPECT_EQ(read_polygon_domain(examples_data + "/four_hole_domain.wkt").holes, four_hole_domain().holes);
  EXPECT_EQ(read_polygon_domain(examples_data + "/five_hole_domain.wkt").holes, five_hole_domain().holes);
  EXPECT_EQ(read_polygon_domain(examples_data + "/annulus.wkt").holes, annulus(7, 10).holes);
  const Polygon_domain km2 = read_polygon_domain(examples_data + "/square_kilometre_field.wkt");
  EXPECT_EQ(km2.outer, square_kilometre_field().outer);
  EXPECT_EQ(km2.holes, square_kilometre_field().holes);
  Surface_mesh terrain;
  ASSERT_TRUE(CGAL::IO::read_OFF(examples_data + "/terrain_three_lakes.off", terrain));
  EXPECT_GT(terrain.number_of_faces(), 6000u);
  EXPECT_LT(terrain.number_of_faces(), 10000u);
  EXPECT_EQ(count_boundary_loops(terrain), 4u);
  for (const auto& [file, genus] : {std::pair<std::string, long>{"/pillow_three_holes.off", 3}, {"/pillow_four_holes.off", 4}}) {
    Surface_mesh pillow;
    ASSERT_TRUE(CGAL::IO::read_OFF(examples_data + file, pillow)) << file;
    EXPECT_EQ(compute_topology(pillow).genus, genus) << file;
    EXPECT_EQ(count_boundary_loops(pillow), 0u) << file;
    EXPECT_GT(pillow.number_of_faces(), 10000u) << file;
  }
}

// `cgal_qd plan` without --island-size plans with each split of
// automatic_island_sizes and keeps the better path: a tenth of the outer ring's
// diameter, then every hole, only where the two splits differ.
TEST(Islands, AutomaticSizesOfferEachDifferentSplitOnce)
{
  auto islands_at = [](const Polygon_domain& d, double size) { return split_islands(d, size).islands.size(); };
  // the donut's holes (2-2.6 across) are above a tenth of 14.1: holes, or all islands
  const Polygon_domain donut = three_hole_donut();
  const std::vector<double> sizes = automatic_island_sizes(donut);
  ASSERT_EQ(sizes.size(), 2u);
  EXPECT_NEAR(sizes[0], 0.1 * std::sqrt(200.0), 1e-12);
  EXPECT_EQ(islands_at(donut, sizes[0]), 0u);
  EXPECT_EQ(islands_at(donut, sizes[1]), 3u);
  EXPECT_NEAR(every_hole_island_size(donut), 2.6, 1e-9);
  // an annulus: the hole as a hole (rings round it), or as an island
  const Polygon_domain ring = annulus(7, 10);
  ASSERT_EQ(automatic_island_sizes(ring).size(), 2u);
  EXPECT_EQ(islands_at(ring, automatic_island_sizes(ring)[1]), 1u);
  // small obstacles only: the tenth already makes every hole an island, one split
  Polygon_domain poles;
  poles.outer = {Point_2(0, 0), Point_2(100, 0), Point_2(100, 60), Point_2(0, 60)};
  poles.holes = {internal::circle_ring(30, 30, 1, 8), internal::circle_ring(70, 20, 1.5, 8)};
  for (auto& h : poles.holes) std::reverse(h.begin(), h.end());
  ASSERT_EQ(automatic_island_sizes(poles).size(), 1u);
  EXPECT_EQ(islands_at(poles, automatic_island_sizes(poles)[0]), 2u);
  // no hole: one split, no island
  const std::vector<double> none = automatic_island_sizes(rectangle(3, 1));
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(every_hole_island_size(rectangle(3, 1)), 0.0);
}

} // namespace
