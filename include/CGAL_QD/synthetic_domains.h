// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_SYNTHETIC_DOMAINS_H
#define CGAL_QD_SYNTHETIC_DOMAINS_H

/// \file synthetic_domains.h
/// The project's test domains, defined in code so that tests, benchmarks and
/// examples agree on them exactly and the numbers quoted in DESIGN.md can be
/// reproduced. Every function returns a validated, oriented domain (outer ring
/// counterclockwise, holes clockwise). Circles are regular polygons with a
/// vertex at angle 0, like the Python prototype's.

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/mesh_polygon_domain.h>
#include <CGAL_QD/polygon_domain.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL_QD {

namespace internal {

/// Regular n-gon inscribed in the circle of centre (cx, cy) and radius r,
/// counterclockwise, first vertex at angle `phase`.
inline std::vector<Point_2> circle_ring(double cx, double cy, double r, std::size_t n, double phase = 0)
{
  std::vector<Point_2> ring;
  ring.reserve(n);
  const double pi = std::acos(-1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = phase + 2 * pi * static_cast<double>(i) / static_cast<double>(n);
    ring.emplace_back(cx + r * std::cos(t), cy + r * std::sin(t));
  }
  return ring;
}

/// Ellipse with semi-axes a, b, its a-axis rotated by `angle`, as an n-gon.
inline std::vector<Point_2> ellipse_ring(double cx, double cy, double a, double b, double angle, std::size_t n)
{
  std::vector<Point_2> ring;
  ring.reserve(n);
  const double pi = std::acos(-1.0), c = std::cos(angle), s = std::sin(angle);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2 * pi * static_cast<double>(i) / static_cast<double>(n);
    const double x = a * std::cos(t), y = b * std::sin(t);
    ring.emplace_back(cx + c * x - s * y, cy + s * x + c * y);
  }
  return ring;
}

inline void check_segments(std::size_t n, const char* who)
{
  if (n < 3) throw invalid_argument(std::string(who) + ": a circle needs at least 3 segments");
}

inline Polygon_domain validated(Polygon_domain d)
{
  validate_and_orient(d);
  return d;
}

} // namespace internal

/// \brief The paper's three-hole domain, identical to the prototype's
/// (reference/qd.py): the square [0,10]² with round holes of centre (3,3)
/// radius 1.2, centre (7,3.5) radius 1.0 and centre (5,7.5) radius 1.3, each
/// circle a regular polygon with `segments_per_circle` sides.
/// Expected with an SPD coefficient matrix: 4 simple zeros, 6 strip cells.
inline Polygon_domain three_hole_donut(std::size_t segments_per_circle = 96)
{
  internal::check_segments(segments_per_circle, "three_hole_donut");
  Polygon_domain d;
  d.outer = {Point_2(0, 0), Point_2(10, 0), Point_2(10, 10), Point_2(0, 10)};
  d.holes.push_back(internal::circle_ring(3.0, 3.0, 1.2, segments_per_circle));
  d.holes.push_back(internal::circle_ring(7.0, 3.5, 1.0, segments_per_circle));
  d.holes.push_back(internal::circle_ring(5.0, 7.5, 1.3, segments_per_circle));
  return internal::validated(std::move(d));
}

/// \brief A non-convex domain with four holes of mixed shapes, in the spirit of
/// the paper's Fig. 13 ("monster") domain.
///
/// Outer ring: the L-shape (0,0) (12,0) (12,5) (6,5) (6,10) (0,10), whose
/// re-entrant corner at (6,5) is where harmonic functions are singular.
/// Holes: a circle centre (2.5,2.5) radius 1; a circle centre (9.5,2.5) radius
/// 1.2; a regular hexagon centre (3,7.5) circumradius 1.2 (convex polygon); a
/// five-pointed star centre (6,2.5), outer radius 1.3, inner radius 0.6
/// (non-convex). Circles have `segments_per_circle` sides.
/// Expected with an SPD coefficient matrix: 2·4−2 = 6 simple zeros.
inline Polygon_domain four_hole_domain(std::size_t segments_per_circle = 64)
{
  internal::check_segments(segments_per_circle, "four_hole_domain");
  Polygon_domain d;
  d.outer = {Point_2(0, 0), Point_2(12, 0), Point_2(12, 5), Point_2(6, 5), Point_2(6, 10), Point_2(0, 10)};
  d.holes.push_back(internal::circle_ring(2.5, 2.5, 1.0, segments_per_circle));
  d.holes.push_back(internal::circle_ring(9.5, 2.5, 1.2, segments_per_circle));
  d.holes.push_back(internal::circle_ring(3.0, 7.5, 1.2, 6));
  const double pi = std::acos(-1.0);
  std::vector<Point_2> star;
  for (int i = 0; i < 10; ++i) {
    const double r = i % 2 == 0 ? 1.3 : 0.6;
    const double t = pi / 2 + i * pi / 5;
    star.emplace_back(6.0 + r * std::cos(t), 2.5 + r * std::sin(t));
  }
  d.holes.push_back(star);
  return internal::validated(std::move(d));
}

/// \brief A convex outer polygon with five holes.
///
/// Outer ring: the heptagon (0,1) (4,0) (11,0) (14,4) (13,9) (6,11) (1,8).
/// Holes: circles centre (3.5,3) radius 1, centre (10,2.8) radius 1.1 and
/// centre (7,5.5) radius 1.2; an ellipse centre (3.5,7) semi-axes 1.4 and 0.7
/// rotated by 30°; an ellipse centre (10.8,7) semi-axes 1.5 and 0.8 rotated by
/// −20°. Circles and ellipses have `segments_per_circle` sides.
/// Expected with an SPD coefficient matrix: 2·5−2 = 8 simple zeros.
inline Polygon_domain five_hole_domain(std::size_t segments_per_circle = 64)
{
  internal::check_segments(segments_per_circle, "five_hole_domain");
  const double pi = std::acos(-1.0);
  Polygon_domain d;
  d.outer = {Point_2(0, 1), Point_2(4, 0), Point_2(11, 0), Point_2(14, 4),
             Point_2(13, 9), Point_2(6, 11), Point_2(1, 8)};
  d.holes.push_back(internal::circle_ring(3.5, 3.0, 1.0, segments_per_circle));
  d.holes.push_back(internal::circle_ring(10.0, 2.8, 1.1, segments_per_circle));
  d.holes.push_back(internal::circle_ring(7.0, 5.5, 1.2, segments_per_circle));
  d.holes.push_back(internal::ellipse_ring(3.5, 7.0, 1.4, 0.7, pi / 6, segments_per_circle));
  d.holes.push_back(internal::ellipse_ring(10.8, 7.0, 1.5, 0.8, -pi / 9, segments_per_circle));
  return internal::validated(std::move(d));
}

/// \brief The annulus r1 < |p| < r2 around the origin, both circles n-gons
/// (a one-hole domain: one holomorphic form, all leaves closed).
inline Polygon_domain annulus(double r1, double r2, std::size_t n = 96)
{
  if (!(r1 > 0 && r2 > r1 && std::isfinite(r2)))
    throw invalid_argument("annulus: need 0 < r1 < r2, got r1 = " + std::to_string(r1) + ", r2 = " + std::to_string(r2));
  internal::check_segments(n, "annulus");
  Polygon_domain d;
  d.outer = internal::circle_ring(0, 0, r2, n);
  d.holes.push_back(internal::circle_ring(0, 0, r1, n));
  return internal::validated(std::move(d));
}

/// \brief The disk |p| < r around the origin as an n-gon (a simply connected domain).
inline Polygon_domain disk(double r, std::size_t n = 96)
{
  if (!(r > 0 && std::isfinite(r))) throw invalid_argument("disk: the radius must be positive, got " + std::to_string(r));
  internal::check_segments(n, "disk");
  Polygon_domain d;
  d.outer = internal::circle_ring(0, 0, r, n);
  return internal::validated(std::move(d));
}

/// \brief The rectangle [0,a] × [0,b] (four convex corners: the case that needs
/// the boundary-triangle split).
inline Polygon_domain rectangle(double a, double b)
{
  if (!(a > 0 && b > 0 && std::isfinite(a) && std::isfinite(b)))
    throw invalid_argument("rectangle: the sides must be positive, got " + std::to_string(a) + " x " + std::to_string(b));
  Polygon_domain d;
  d.outer = {Point_2(0, 0), Point_2(a, 0), Point_2(a, b), Point_2(0, b)};
  return internal::validated(std::move(d));
}

namespace internal {
/// splitmix64: the same numbers on every platform (std::uniform_real_distribution's
/// output is left to the implementation).
struct Splitmix64 {
  std::uint64_t state;
  double uniform(double a, double b)
  {
    state += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return a + (b - a) * double(z >> 11) * (1.0 / 9007199254740992.0);
  }
};
} // namespace internal

/// \brief Options of `random_holed_domain()`.
struct Random_domain_options {
  std::size_t min_holes = 1, max_holes = 12;
  double min_size = 0.1, max_size = 2000; ///< the outer ring's size, log-uniform
  double star_probability = 0.4;          ///< a star-shaped outer ring instead of a square
  /// Vertex noise: every vertex moves by up to this fraction of the size in x and
  /// in y, but by no more than a tenth of its shorter edge, so that rings stay
  /// simple (the narrowest gap drawn is 0.004 of the size: keep this well below).
  /// 0: none. The holes drawn are the same with and without noise.
  double vertex_noise = 0;
};

/// \brief A seeded random planar domain for robustness tests: a square or a
/// star-shaped outer ring, and holes that are circles, random convex polygons or thin
/// rotated rectangles, some nearly touching each other or the outer ring (gaps of
/// 0.4 % of the size). Reproducible: the same seed gives the same domain on every
/// platform (a hand-rolled generator, not std::uniform_real_distribution, whose
/// output the standard leaves to the implementation). `holes()` of the result may be
/// fewer than drawn when the domain is crowded.
inline Polygon_domain random_holed_domain(std::uint64_t seed, const Random_domain_options& opt = {})
{
  internal::Splitmix64 rng{seed * 0x9E3779B97F4A7C15ull + 0x2545F4914F6CDD1Dull};
  auto uniform = [&](double a, double b) { return rng.uniform(a, b); };
  auto pick = [&](std::size_t lo, std::size_t hi) { return lo + std::size_t(uniform(0, 1) * double(hi - lo + 1)) % (hi - lo + 1); };
  const double pi = std::acos(-1.0);
  const double S = std::exp(uniform(std::log(opt.min_size), std::log(opt.max_size)));
  const std::size_t wanted = pick(opt.min_holes, opt.max_holes);
  Polygon_domain d;
  const bool star = uniform(0, 1) < opt.star_probability;
  double inside = 0; // star: holes stay within this radius of the centre
  if (star) {
    const std::size_t n = 40;
    const double phase = uniform(0, 2 * pi);
    for (std::size_t i = 0; i < n; ++i) {
      const double a = 2 * pi * double(i) / double(n);
      const double r = 0.5 * S * (1 + 0.3 * std::sin(3 * a + phase) + 0.1 * uniform(-1, 1));
      d.outer.emplace_back(0.5 * S + r * std::cos(a), 0.5 * S + r * std::sin(a));
    }
    inside = 0.5 * S * 0.55;
  } else {
    d.outer = {Point_2(0, 0), Point_2(S, 0), Point_2(S, S), Point_2(0, S)};
  }
  struct Disc { double x, y, r; };
  std::vector<Disc> discs;
  for (std::size_t tries = 0; d.holes.size() < wanted && tries < 5000; ++tries) {
    const double r = S * uniform(0.02, 0.12);
    double cx, cy;
    if (star) {
      const double a = uniform(0, 2 * pi), rho = uniform(0, std::max(0.0, inside - r));
      cx = 0.5 * S + rho * std::cos(a);
      cy = 0.5 * S + rho * std::sin(a);
    } else {
      const double margins[3] = {0.004, 0.03, 0.05};
      const double m = r + S * margins[pick(0, 2)];
      if (2 * m >= S) continue;
      cx = uniform(m, S - m);
      cy = uniform(m, S - m);
    }
    const double gaps[3] = {0.004, 0.02, 0.05};
    const double gap = S * gaps[pick(0, 2)];
    bool clear = true;
    for (const Disc& o : discs) clear = clear && std::hypot(cx - o.x, cy - o.y) >= r + o.r + gap;
    if (!clear) continue;
    discs.push_back({cx, cy, r});
    const double kind = uniform(0, 1);
    std::vector<Point_2> hole;
    if (kind < 0.4) {
      hole = internal::circle_ring(cx, cy, r, pick(12, 32), uniform(0, 1));
    } else if (kind < 0.75) {
      std::vector<double> angles(pick(3, 8));
      for (double& a : angles) a = uniform(0, 2 * pi);
      std::sort(angles.begin(), angles.end());
      for (double a : angles) hole.emplace_back(cx + r * std::cos(a), cy + r * std::sin(a));
    } else {
      const double a = uniform(0, pi), w = r * uniform(0.1, 0.3), c = std::cos(a), s = std::sin(a);
      for (auto [x, y] : {std::pair<double, double>{-r, -w}, {r, -w}, {r, w}, {-r, w}})
        hole.emplace_back(cx + c * x - s * y, cy + s * x + c * y);
    }
    d.holes.push_back(std::move(hole));
  }
  if (opt.vertex_noise > 0) {
    // Drawn after every hole, so the noise-free domain of a seed is the same.
    auto jitter = [&](std::vector<Point_2>& ring) {
      const std::vector<Point_2> old = ring;
      const std::size_t n = old.size();
      for (std::size_t i = 0; i < n; ++i) {
        const double shorter = std::min(std::sqrt(CGAL::squared_distance(old[i], old[(i + 1) % n])),
                                        std::sqrt(CGAL::squared_distance(old[i], old[(i + n - 1) % n])));
        const double e = std::min(opt.vertex_noise * S, 0.1 * shorter);
        ring[i] = Point_2(old[i].x() + uniform(-e, e), old[i].y() + uniform(-e, e));
      }
    };
    jitter(d.outer);
    for (auto& hole : d.holes) jitter(hole);
  }
  return internal::validated(std::move(d));
}

/// \brief A synthetic square-kilometre field (metres) with 20 obstacles, for
/// benchmarks at field scale (bench_plan, δ = 1.5 m).
///
/// Outer ring: the non-convex octagon (0,0) (1020,0) (1040,980) (620,1010)
/// (600,760) (420,760) (400,1000) (−10,990), a field of about 1.03 km × 1.0 km
/// with a notch 180–220 m wide and 240–250 m deep cut into its north side (a farmyard);
/// the outer ring encloses 0.983 km² (the domain, without the obstacles, 0.978 km²),
/// outer diameter about 1429 m.
/// Obstacles (holes, in this order):
/// * a tree line: a rectangle 130 m × 8 m centred at (250,420), its long side
///   rotated by 10°;
/// * five ponds, each a `segments_per_pond`-gon: an ellipse centre (720,300)
///   semi-axes 30 and 18 rotated by 20° (60 m across); a circle centre (300,800)
///   radius 15; an ellipse centre (850,700) semi-axes 22 and 12 rotated by −30°;
///   a lobed pond centre (500,480) with radius 12·(1 + 0.2·cos 3t); a circle
///   centre (150,150) radius 10 (20 m across);
/// * ten poles of a power line, regular octagons of circumradius 0.75 m (1.5 m
///   across) evenly spaced from (80,620) to (950,560), about 97 m apart;
/// * four single poles (trees, survey markers), squares of side 1 m centred at
///   (60,60), (980,100), (700,900) and (330,250), rotated by 0°, 15°, 30° and 45°.
///
/// Every obstacle is at least 20 m from the outline and from every other obstacle
/// (checked here: a change that breaks it throws `invalid_argument`), so that a
/// tool of radius 1.5 m with the same clearance passes between any two. With the
/// default island size of `cgal_qd plan` (a tenth of the outer diameter, 143 m) all
/// 20 obstacles are islands: the decomposition sees a disk. Deterministic (no
/// random numbers).
inline Polygon_domain square_kilometre_field(std::size_t segments_per_pond = 48)
{
  internal::check_segments(segments_per_pond, "square_kilometre_field");
  const double pi = std::acos(-1.0);
  Polygon_domain d;
  d.outer = {Point_2(0, 0),     Point_2(1020, 0),  Point_2(1040, 980), Point_2(620, 1010),
             Point_2(600, 760), Point_2(420, 760), Point_2(400, 1000), Point_2(-10, 990)};
  auto rotated_rectangle = [](double cx, double cy, double a, double b, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    std::vector<Point_2> ring;
    for (auto [x, y] : {std::pair<double, double>{-a / 2, -b / 2}, {a / 2, -b / 2}, {a / 2, b / 2}, {-a / 2, b / 2}})
      ring.emplace_back(cx + c * x - s * y, cy + s * x + c * y);
    return ring;
  };
  d.holes.push_back(rotated_rectangle(250, 420, 130, 8, 10 * pi / 180)); // tree line
  d.holes.push_back(internal::ellipse_ring(720, 300, 30, 18, 20 * pi / 180, segments_per_pond));
  d.holes.push_back(internal::circle_ring(300, 800, 15, segments_per_pond));
  d.holes.push_back(internal::ellipse_ring(850, 700, 22, 12, -30 * pi / 180, segments_per_pond));
  std::vector<Point_2> lobed;
  for (std::size_t i = 0; i < segments_per_pond; ++i) {
    const double t = 2 * pi * static_cast<double>(i) / static_cast<double>(segments_per_pond);
    const double r = 12 * (1 + 0.2 * std::cos(3 * t));
    lobed.emplace_back(500 + r * std::cos(t), 480 + r * std::sin(t));
  }
  d.holes.push_back(lobed);
  d.holes.push_back(internal::circle_ring(150, 150, 10, segments_per_pond));
  for (int i = 0; i < 10; ++i) { // the power line
    const double u = i / 9.0;
    d.holes.push_back(internal::circle_ring(80 + u * 870, 620 - u * 60, 0.75, 8, pi / 8));
  }
  const double poles[4][3] = {{60, 60, 0}, {980, 100, 15}, {700, 900, 30}, {330, 250, 45}};
  for (const auto& p : poles) d.holes.push_back(rotated_rectangle(p[0], p[1], 1, 1, p[2] * pi / 180));

  // the promised gaps: every pair of rings at least 20 m apart
  auto gap = [](const std::vector<Point_2>& a, const std::vector<Point_2>& b) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < a.size(); ++i) {
      const Kernel::Segment_2 sa(a[i], a[(i + 1) % a.size()]);
      for (std::size_t j = 0; j < b.size(); ++j)
        best = std::min(best, CGAL::to_double(CGAL::squared_distance(sa, Kernel::Segment_2(b[j], b[(j + 1) % b.size()]))));
    }
    return std::sqrt(best);
  };
  for (std::size_t k = 0; k < d.holes.size(); ++k) {
    if (gap(d.outer, d.holes[k]) < 20)
      throw invalid_argument("square_kilometre_field: hole " + std::to_string(k + 1) + " is closer than 20 m to the outline");
    for (std::size_t l = k + 1; l < d.holes.size(); ++l)
      if (gap(d.holes[k], d.holes[l]) < 20)
        throw invalid_argument("square_kilometre_field: holes " + std::to_string(k + 1) + " and " +
                               std::to_string(l + 1) + " are closer than 20 m");
  }
  return internal::validated(std::move(d));
}

/// \brief The planar outline of `terrain_with_three_lakes()`: the rectangle
/// [0,100] × [0,80] (metres) with three lakes, an ellipse centre (28,30)
/// semi-axes 10 and 6 rotated by 25°, a lobed lake centre (70,24) with radius
/// 7·(1 + 0.18·cos 3t) and an ellipse centre (55,60) semi-axes 11 and 5
/// rotated by −10°; lake shores have 72 vertices.
inline Polygon_domain terrain_three_lakes_domain()
{
  const double pi = std::acos(-1.0);
  Polygon_domain d;
  d.outer = {Point_2(0, 0), Point_2(100, 0), Point_2(100, 80), Point_2(0, 80)};
  d.holes.push_back(internal::ellipse_ring(28, 30, 10, 6, 25 * pi / 180, 72));
  std::vector<Point_2> lobed;
  for (int i = 0; i < 72; ++i) {
    const double t = 2 * pi * i / 72.0;
    const double r = 7 * (1 + 0.18 * std::cos(3 * t));
    lobed.emplace_back(70 + r * std::cos(t), 24 + r * std::sin(t));
  }
  d.holes.push_back(lobed);
  d.holes.push_back(internal::ellipse_ring(55, 60, 11, 5, -10 * pi / 180, 72));
  return internal::validated(std::move(d));
}

/// \brief Height (metres) of `terrain_with_three_lakes()` at (x, y): three
/// Gaussian hills of heights 24, 18 and 12 m (standard deviations 16, 12 and
/// 9 m) at (15,65), (85,55) and (45,15), plus a gentle tilt of 0.05 rising
/// towards +x. Relief of about 25 % of the 100 m extent: enough for the
/// surface metric to differ clearly from the plane. The lake shores are not
/// level; this is a test surface, not a hydrological model.
inline double terrain_three_lakes_height(double x, double y)
{
  auto hill = [x, y](double cx, double cy, double h, double s) {
    const double dx = x - cx, dy = y - cy;
    return h * std::exp(-(dx * dx + dy * dy) / (2 * s * s));
  };
  return hill(15, 65, 24, 16) + hill(85, 55, 18, 12) + hill(45, 15, 12, 9) + 0.05 * x;
}

/// \brief A terrain with three lakes: `terrain_three_lakes_domain()` meshed
/// with about `target_faces` triangles and lifted to z =
/// `terrain_three_lakes_height(x, y)`. A surface in 3D with four boundary loops.
inline Surface_mesh terrain_with_three_lakes(std::size_t target_faces = 20000)
{
  Polygon_meshing_options opt;
  opt.target_faces = target_faces;
  Surface_mesh mesh = mesh_polygon_domain(terrain_three_lakes_domain(), opt);
  for (const auto v : mesh.vertices()) {
    const Point_3& p = mesh.point(v);
    mesh.point(v) = Point_3(p.x(), p.y(), terrain_three_lakes_height(p.x(), p.y()));
  }
  return mesh;
}

/// \brief A closed surface of genus h: the boundary of a slab of `thickness` over the
/// planar domain `d` with h holes, its rims rounded (a pillow with h holes through it,
/// like a plate with holes to inspect).
///
/// `d` is meshed with about `target_faces` / 2 triangles; each vertex goes to the top
/// sheet at z = thickness/2 * sqrt(1 - 0.96 (1 - min(dist / rim, 1))^2), dist its
/// distance to the boundary, and a copy to the bottom sheet at -z; along the boundary
/// a strip of triangles joins the sheets (a fifth of the thickness high).
inline Surface_mesh holed_pillow(const Polygon_domain& d, double thickness, double rim,
                                 std::size_t target_faces = 20000)
{
  if (!(thickness > 0) || !(rim > 0)) throw invalid_argument("holed_pillow: thickness and rim must be positive");
  Polygon_meshing_options opt;
  opt.target_faces = std::max<std::size_t>(target_faces / 2, 100);
  const Surface_mesh plane = mesh_polygon_domain(d, opt);
  std::vector<std::pair<Point_2, Point_2>> edges;
  auto add_ring = [&edges](const std::vector<Point_2>& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) edges.emplace_back(ring[i], ring[(i + 1) % ring.size()]);
  };
  add_ring(d.outer);
  for (const auto& hole : d.holes) add_ring(hole);
  auto boundary_distance = [&edges](const Point_3& p) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : edges) {
      const double ex = b.x() - a.x(), ey = b.y() - a.y(), len2 = ex * ex + ey * ey;
      const double t = std::clamp(len2 > 0 ? ((p.x() - a.x()) * ex + (p.y() - a.y()) * ey) / len2 : 0.0, 0.0, 1.0);
      best = std::min(best, std::hypot(p.x() - a.x() - t * ex, p.y() - a.y() - t * ey));
    }
    return best;
  };
  Surface_mesh pillow;
  using Vertex = Surface_mesh::Vertex_index;
  std::vector<Vertex> top(plane.num_vertices()), bottom(plane.num_vertices());
  for (const Vertex v : plane.vertices()) {
    const Point_3& p = plane.point(v);
    const double s = plane.is_border(v) ? 0.0 : std::min(boundary_distance(p) / rim, 1.0);
    const double z = 0.5 * thickness * std::sqrt(1 - 0.96 * (1 - s) * (1 - s));
    top[v.idx()] = pillow.add_vertex(Point_3(p.x(), p.y(), z));
    bottom[v.idx()] = pillow.add_vertex(Point_3(p.x(), p.y(), -z));
  }
  for (const auto f : plane.faces()) {
    std::vector<Vertex> c;
    for (const Vertex v : CGAL::vertices_around_face(plane.halfedge(f), plane)) c.push_back(v);
    pillow.add_face(top[c[0].idx()], top[c[1].idx()], top[c[2].idx()]);
    pillow.add_face(bottom[c[0].idx()], bottom[c[2].idx()], bottom[c[1].idx()]); // facing down
  }
  for (const auto h : plane.halfedges()) {
    if (!plane.is_border(h)) continue;
    const std::size_t a = plane.source(h).idx(), b = plane.target(h).idx(); // the sheets' faces run b -> a
    pillow.add_face(top[a], top[b], bottom[b]);
    pillow.add_face(top[a], bottom[b], bottom[a]);
  }
  return pillow;
}

} // namespace CGAL_QD

#endif // CGAL_QD_SYNTHETIC_DOMAINS_H
