// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_COVERAGE_MEASURES_H
#define CGAL_QD_COVERAGE_MEASURES_H

/// \file coverage_measures.h
/// Measures of a coverage path on a domain (DESIGN.md §4), independent of how the
/// path was made, so the same numbers score the QD planner, the boustrophedon
/// baseline and any path read from a file.
///
/// Method. The domain is a triangle mesh. Each face is subdivided into k² congruent
/// sub-triangles (k chosen per face so that the sample spacing, longest edge / k,
/// is at most `sample_spacing`), and the centroid of each sub-triangle is a sample
/// standing for its area. Deterministic and stratified: an area's error is
/// confined to the sub-triangles cut by the edge of the covered region. Those are
/// recognized (a segment or vertex of the path at a distance within the
/// sub-triangle's radius of δ from its centroid, unless one segment, or two segments
/// on either side of a line through it, cover it whole: `triangle_covered()` in
/// internal/pass_counting.h) and split in four, `refine_depth`
/// times, which resolves the edge of the covered region 2^depth times finer. Without
/// that step a sampling lattice aligned with the path (a structured mesh under a
/// boustrophedon) repeats the same lattice error at every lane end and the error
/// does not cancel (measured: 9 % of the uncovered area at spacing δ/4).
///
/// Cost. By default every path segment, in path order, visits the samples within
/// δ + ρ of it (internal/coverage_sweep.h), which costs ∝ path length × δ /
/// spacing² and counts passes with one remembered segment per sample. The older
/// evaluation, every sample asking a uniform grid (or an AABB tree) for the segments
/// near it, gives the same counts and is kept to cross-check (`Measure_algorithm`).
///
/// Error. The distance to the path is 1-Lipschitz, so a leaf whose centroid is
/// farther than its radius ρ from the distance δ is covered or uncovered as a whole,
/// and so is a leaf that one or two segments cover whole (above);
/// the area of the other leaves bounds the error of the covered area
/// (`Coverage_measures::coverage_error_bound`, ≈ perimeter of the swept region ×
/// 2ρ at the finest level).
///
/// Distances. On a planar domain (all z = 0, method "planar") distances are exact
/// planar distances to the polyline. On a surface (method "surface-euclidean-3d")
/// they are 3D Euclidean distances, not geodesic ones. The two differ by a relative
/// O((δ/R)²) for curvature radius R (on a cylinder the chord of a geodesic of length
/// δ is shorter by ≈ δ³/(24R²)), so this is acceptable when δ is small against the
/// curvature radius, and it slightly overstates coverage where it is not; across a
/// thin wall or a narrow fold of the surface the Euclidean ball also reaches points
/// that are far along the surface, which a geodesic measure would not count.

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/internal/coverage_sweep.h>
#include <CGAL_QD/internal/pass_counting.h>
#include <CGAL_QD/internal/segment_proximity.h>
#include <CGAL_QD/path.h>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <iomanip>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL_QD {

/// \brief How distances are measured.
enum class Measure_method {
  automatic,            ///< planar if every mesh vertex has z = 0, else surface
  planar,               ///< project domain and path to z = 0; exact planar distances
  surface_euclidean_3d  ///< 3D Euclidean distances on the mesh
};

/// \brief The spatial index that finds path segments near a sample point.
/// Measured (-O1, one core) on a 100×100 square with a 10 km boustrophedon of
/// 40 000 segments, δ = 0.5, 3.7 million samples: grid 1.3 s, AABB tree 8.2 s
/// (2.5 s and 9.7 s with the boundary refinement). The grid is the default; the
/// AABB tree is kept to cross-check it (the two give identical results).
enum class Proximity_index { grid, aabb_tree };

/// \brief How the area samples are evaluated; both give the same pass count at every
/// sample (so the same areas up to the order of summation), at different costs.
/// Measured on a 6 800 m² field (δ = 1.5, 19 000 path points, 230 000 samples, the
/// default options, machine under load): sweep 2.2 s, per-sample 1.6 s; the sweep is
/// the faster of the two on the unrefined samples, the per-sample evaluation on the
/// refined ones (it filters its parent's segment list instead of sweeping again).
/// With `report_measure_options()` they cost the same (1.17 s and 1.11 s there; 0.87
/// and 0.92 s on the donut, δ = 0.15, 17 000 path points).
enum class Measure_algorithm {
  sweep,      ///< every path segment visits the samples near it (internal/coverage_sweep.h); the default
  per_sample  ///< every sample asks `proximity_index` for the segments near it; kept to cross-check the sweep
};

/// \brief Options of `measure_coverage()` and `coverage_field()`.
struct Measure_options {
  /// Largest distance between neighbouring samples; 0 means δ/4.
  double sample_spacing = 0;
  /// Cap on the number of samples; when it bites the spacing is enlarged and the
  /// result says so (`sample_cap_reached`).
  std::size_t max_samples = 4'000'000;
  /// A heading change larger than this (degrees) is a turn.
  double turn_angle_deg = 45;
  /// Path length over which heading changes are accumulated before comparing with
  /// `turn_angle_deg`. 0 compares consecutive non-degenerate segments (a corner of
  /// a polyline). A positive window also catches turns drawn as finely sampled
  /// arcs, which consecutive segments never see; after a turn is counted the window
  /// restarts, so a U-turn drawn as a semicircle of radius δ with a window of δ counts
  /// as two or three turns, comparable to the two corners of a polyline U-turn.
  double turn_window = 0;
  /// Surface method: a path point farther than this from the mesh is off the
  /// domain; 0 means 0.05·δ (a path whose points float a twentieth of the tool
  /// radius above the surface is not on it, while the chords of a path sampled on
  /// a curved mesh stay well inside this).
  double surface_tolerance = 0;
  /// The tool disk counts as leaving Ω where the path comes closer than
  /// δ·(1 − tool_tolerance) to the boundary: a thousandth of the radius by default,
  /// below any positioning accuracy, so that a path placed at the clearance up to
  /// rounding and the sag of its chords does not count.
  double tool_tolerance = 1e-3;
  Measure_method method = Measure_method::automatic;
  Measure_algorithm algorithm = Measure_algorithm::sweep;
  /// Per-sample algorithm only: the index that finds the segments near a sample.
  Proximity_index proximity_index = Proximity_index::grid;
  /// Sub-triangles where the pass count may change are split in four, up to this
  /// many times, so that the edge of the covered region is resolved 2^depth times
  /// finer than the base spacing at little cost.
  int refine_depth = 4;
  /// The same at the edge of the overlap region (where the count goes 1 → 2), which
  /// runs along every pair of neighbouring lanes and so costs far more pieces than
  /// the edge of the covered region; −1 means `refine_depth`.
  int overlap_refine_depth = 2;
  /// `coverage_field()` only: also return every sample (for pictures).
  bool keep_samples = false;
  /// Sweep algorithm: threads that share the samples (0: one per core). The
  /// measures do not depend on it.
  unsigned threads = 0;
};

/// \brief Options for measures that cost less than one decomposition (what `cgal_qd`
/// reports): base spacing δ, refined 4 times at the edge of the covered region
/// (pieces of δ/16) and not at the edge of the overlap. Against the defaults (δ/4,
/// 4 and 2 times) this is 4–10× cheaper. Measured against a fine evaluation on the
/// three-hole donut, the four-hole domain and a field (test_measures): coverage equal
/// to 5e-6, overlap to 0.2 points. (Session 10: δ/2 and 3 times before; with the
/// exact test for pieces between two lanes the coarser base costs no accuracy.)
inline Measure_options report_measure_options(double radius) {
  Measure_options o;
  o.sample_spacing = radius;
  o.refine_depth = 4;
  o.overlap_refine_depth = 0;
  return o;
}

/// \brief The measures of a path on a domain for a tool of radius δ.
struct Coverage_measures {
  std::string method;          ///< "planar" or "surface-euclidean-3d"
  double radius = 0;           ///< δ
  double domain_area = 0;      ///< A = area(Ω)
  double covered_area = 0;     ///< area{p ∈ Ω : dist(p, path) ≤ δ}
  double uncovered_area = 0;   ///< A − covered_area
  double overlap_area = 0;     ///< area of the points swept by ≥ 2 distinct passes
  double coverage_rate = 0;    ///< covered_area / A
  double overlap_rate = 0;     ///< overlap_area / A
  double length = 0;           ///< total path length (planar: in the plane)
  double lower_bound = 0;      ///< A / (2δ): no path of a tool of width 2δ covers Ω with less
  double length_ratio = 0;     ///< length / lower_bound
  std::size_t turns = 0;       ///< heading changes > turn_angle_deg, summed over robots
  double turn_angle_deg = 45;
  double length_outside_domain = 0;  ///< path length whose points are not on Ω
  double length_tool_outside = 0;    ///< path length where the tool disk leaves Ω (off Ω, or closer than δ to ∂Ω)
  double length_lane = 0, length_turn = 0, length_transfer = 0, length_perimeter = 0, length_passage = 0;  ///< length per segment tag
  std::size_t sample_count = 0;      ///< base samples (sub-triangles of the k² subdivision)
  std::size_t leaf_count = 0;        ///< evaluated pieces after refinement at the coverage boundary
  double sample_spacing = 0;         ///< spacing actually used
  bool sample_cap_reached = false;   ///< true if max_samples forced a coarser spacing
  std::string algorithm;             ///< "sweep" or "per-sample" (`Measure_options::algorithm`)
  /// Bound on |covered_area − exact covered area| for the distance used (`method`):
  /// the area of the evaluated pieces within their radius of the edge of the swept
  /// region, whose coverage may differ from their centroid's.
  double coverage_error_bound = 0;
  std::size_t robot_count = 0;
  std::vector<double> robot_lengths;
  std::vector<std::size_t> robot_turns;
  std::size_t face_count = 0;
  std::size_t path_points = 0;
};

/// \brief One area sample of `coverage_field()`.
struct Coverage_sample {
  Point_3 point;
  double area = 0;         ///< the area the sample stands for
  std::size_t face = 0;    ///< index of its face in `faces(mesh)` order
  unsigned passes = 0;     ///< distinct passes within δ (0 = not covered)
};

/// \brief Coverage per face, for pictures that colour the covered area.
struct Coverage_field {
  std::vector<double> face_coverage;  ///< per face (in `faces(mesh)` order): covered fraction of its area
  std::vector<double> face_overlap;   ///< per face: fraction swept by ≥ 2 passes
  std::vector<double> face_passes;    ///< per face: area-weighted mean number of passes
  std::vector<Coverage_sample> samples;  ///< only with `keep_samples`
  double sample_spacing = 0;
  bool sample_cap_reached = false;
  std::size_t leaf_count = 0;  ///< evaluated (sub-)triangles after refinement
  std::string method;
};

namespace internal {

/// The per-sample evaluation's index: the path segments near a sample point, through
/// a uniform grid (or an AABB tree), and the pass counting of pass_counting.h over
/// them. A consequence of that counting worth knowing: at a sharp corner the tool
/// sweeps the inner side twice (it leaves the points there and comes back), so a 90°
/// corner contributes (1 − π/4)δ² of overlap.
class Path_proximity {
public:
  Path_proximity(const Coverage_path& path, double radius, double reach, bool planar,
                 const std::array<double, 6>& box, Proximity_index index)
    : r_(radius), r2_(radius * radius), index_(index), P_(path, planar) {
    if (index_ == Proximity_index::grid) {
      grid_ = Segment_grid(P_.segs, 2 * reach, reach, box);
    } else {
      for (const auto& s : P_.segs)
        ksegs_.emplace_back(Kernel::Point_3(s.a[0], s.a[1], s.a[2]), Kernel::Point_3(s.b[0], s.b[1], s.b[2]));
      tree_.insert(ksegs_.begin(), ksegs_.end());
      tree_.build();
    }
  }

  double radius() const { return r_; }

  /// The segments (ascending ids) within `reach` of `c`; `reach` must not exceed the
  /// reach the index was built for.
  void gather(const Vec3d& c, double reach, std::vector<std::uint32_t>& out) const {
    out.clear();
    const double r2 = reach * reach;
    if (index_ == Proximity_index::grid) {
      grid_.for_each_candidate(c, [&](std::uint32_t id) {
        if (sq_dist_point_segment(c, P_.segs[id]) <= r2) out.push_back(id);
      });
    } else {
      hits_.clear();
      const Kernel::Iso_cuboid_3 q(c[0] - reach, c[1] - reach, c[2] - reach, c[0] + reach, c[1] + reach,
                                   c[2] + reach);
      tree_.all_intersected_primitives(q, std::back_inserter(hits_));
      for (auto it : hits_) {
        const auto id = std::uint32_t(it - ksegs_.begin());
        if (sq_dist_point_segment(c, P_.segs[id]) <= r2) out.push_back(id);
      }
      std::sort(out.begin(), out.end());
    }
  }

  /// Whether the whole triangle `t` is within δ of the path (`triangle_covered()`),
  /// from the segments `ids` within δ + ρ of its centroid.
  bool covers(const Triangle3d& t, const std::vector<std::uint32_t>& ids) const {
    return triangle_covered(P_, t, r_, ids);
  }

  /// Keeps the ids of `in` within `reach` of `c`.
  void filter(const Vec3d& c, double reach, const std::vector<std::uint32_t>& in,
              std::vector<std::uint32_t>& out) const {
    out.clear();
    const double r2 = reach * reach;
    for (std::uint32_t id : in)
      if (sq_dist_point_segment(c, P_.segs[id]) <= r2) out.push_back(id);
  }

  /// The extrema of the distance that may cross δ within the ball B(c, ρ), from the
  /// segments `ids` within δ + ρ of `c` (see `extrema_near()`).
  unsigned extrema(const Vec3d& c, double rho, const std::vector<std::uint32_t>& ids) const {
    unsigned n = 0;
    for (std::uint32_t id : ids) n += extrema_near(P_, id, c, r_, rho);
    return n;
  }

  /// Distinct passes within δ of `p`, from a superset `ids` (ascending) of the
  /// segments within δ.
  unsigned passes(const Vec3d& p, const std::vector<std::uint32_t>& ids) const {
    unsigned n = 0;
    std::uint32_t last = Path_segments::none;
    for (std::uint32_t id : ids) {
      if (sq_dist_point_segment(p, P_.segs[id]) > r2_) continue;
      if (!same_pass(P_, last, id, p, r2_)) ++n;
      last = id;
    }
    return n;
  }

  /// Distance from `p` to the nearest of `ids` (infinite if there is none).
  double distance(const Vec3d& p, const std::vector<std::uint32_t>& ids) const {
    double best = std::numeric_limits<double>::infinity();
    for (std::uint32_t id : ids) best = std::min(best, sq_dist_point_segment(p, P_.segs[id]));
    return std::sqrt(best);
  }

private:
  using Seg_iterator = std::vector<Kernel::Segment_3>::const_iterator;
  using Primitive = CGAL::AABB_segment_primitive<Kernel, Seg_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

  double r_, r2_;
  Proximity_index index_;
  Path_segments P_;
  Segment_grid grid_;
  std::vector<Kernel::Segment_3> ksegs_;
  Tree tree_;
  mutable std::vector<Seg_iterator> hits_;
};

/// The domain as plain triangles (projected to z = 0 for the planar method) and
/// its boundary edges.
struct Domain_triangles {
  std::vector<std::array<Vec3d, 3>> tris;
  std::vector<Seg3d> boundary;
  std::array<double, 6> box{};
  double area = 0;
  bool planar = false;
};

template <class TriangleMesh, class VPM>
Domain_triangles domain_triangles(const TriangleMesh& tm, const VPM& vpm, Measure_method method) {
  using GT = boost::graph_traits<TriangleMesh>;
  Domain_triangles D;
  auto P = [&](typename GT::vertex_descriptor v) {
    const auto& p = get(vpm, v);
    return Vec3d{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  };
  double zmax = 0, ext = 0;
  {
    bool first = true;
    for (auto v : vertices(tm)) {
      const Vec3d p = P(v);
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(p[k])) throw invalid_input("the domain mesh has a vertex with a non-finite coordinate");
      if (first) { for (int k = 0; k < 3; ++k) D.box[k] = D.box[k + 3] = p[k]; first = false; }
      for (int k = 0; k < 3; ++k) { D.box[k] = std::min(D.box[k], p[k]); D.box[k + 3] = std::max(D.box[k + 3], p[k]); }
      zmax = std::max(zmax, std::abs(p[2]));
    }
    if (first) throw invalid_input("the domain mesh has no vertices");
    for (int k = 0; k < 3; ++k) ext = std::max(ext, D.box[k + 3] - D.box[k]);
  }
  D.planar = method == Measure_method::planar ||
             (method == Measure_method::automatic && zmax <= 1e-12 * std::max(1.0, ext));
  if (D.planar) D.box[2] = D.box[5] = 0;
  for (auto f : faces(tm)) {
    auto h = halfedge(f, tm);
    if (next(next(next(h, tm), tm), tm) != h)
      throw invalid_input("the domain mesh has a face that is not a triangle; triangulate it first");
    std::array<Vec3d, 3> t = {P(source(h, tm)), P(target(h, tm)), P(target(next(h, tm), tm))};
    if (D.planar) for (auto& p : t) p[2] = 0;
    D.area += triangle_area(t);
    D.tris.push_back(t);
  }
  if (D.tris.empty()) throw invalid_input("the domain mesh has no faces");
  if (!(D.area > 0)) throw invalid_input("the domain mesh has zero area");
  for (auto h : halfedges(tm))
    if (is_border(h, tm)) {
      Seg3d s{P(source(h, tm)), P(target(h, tm))};
      if (D.planar) s.a[2] = s.b[2] = 0;
      D.boundary.push_back(s);
    }
  return D;
}

/// Samples spacing: the smallest s ≥ `wanted` with Σ_f ceil(e_f / s)² ≤ `cap`
/// (e_f the longest edge of face f); `capped` tells whether s had to grow.
inline double choose_spacing(const Domain_triangles& D, double wanted, std::size_t cap, bool& capped,
                             std::vector<int>& k) {
  std::vector<double> e(D.tris.size());
  for (std::size_t f = 0; f < D.tris.size(); ++f) {
    const auto& t = D.tris[f];
    e[f] = std::max({norm3(sub3(t[1], t[0])), norm3(sub3(t[2], t[1])), norm3(sub3(t[0], t[2]))});
  }
  auto total = [&](double s) {
    double n = 0;
    for (double ef : e) { const double kf = std::max(1.0, std::ceil(ef / s)); n += kf * kf; }
    return n;
  };
  capped = false;
  double s = wanted;
  k.assign(D.tris.size(), 1);
  if (D.tris.size() > cap) {
    capped = true;  // one sample per face is the least we can do
    s = *std::max_element(e.begin(), e.end());
  } else {
    for (int it = 0; it < 200; ++it) {
      const double n = total(s);
      if (n <= double(cap)) break;
      capped = true;
      s *= std::max(1.0001, std::sqrt(n / double(cap)));
    }
  }
  for (std::size_t f = 0; f < e.size(); ++f) k[f] = int(std::max(1.0, std::ceil(e[f] / s)));
  return s;
}

/// Calls `visit(face, triangle)` for the k² congruent sub-triangles of every face.
template <class Visit>
void for_each_subtriangle(const Domain_triangles& D, const std::vector<int>& k, Visit&& visit) {
  for (std::size_t f = 0; f < D.tris.size(); ++f) {
    const auto& t = D.tris[f];
    const Vec3d u = sub3(t[1], t[0]), w = sub3(t[2], t[0]);
    const int kf = k[f];
    auto at = [&](int bu, int bw) {
      const double su = double(bu) / kf, sw = double(bw) / kf;
      return Vec3d{t[0][0] + su * u[0] + sw * w[0], t[0][1] + su * u[1] + sw * w[1], t[0][2] + su * u[2] + sw * w[2]};
    };
    for (int i = 0; i < kf; ++i)
      for (int j = 0; i + j < kf; ++j) {
        visit(f, std::array<Vec3d, 3>{at(i, j), at(i + 1, j), at(i, j + 1)});
        if (i + j + 2 <= kf) visit(f, std::array<Vec3d, 3>{at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
  }
}

/// Evaluates one sub-triangle: if the pass count cannot cross 1 or 2 inside it
/// (`Refinement`: no segment or vertex at a distance within ρ of δ from its
/// centroid, ρ its circumradius about the centroid, that could bring it there) its
/// whole area gets the centroid's count; otherwise it is split into four (midpoint subdivision) down to `depth` levels.
/// This puts the resolution where the coverage boundary is, so areas converge like
/// h/2^depth instead of h even when the sampling lattice is aligned with the path
/// (a structured mesh under a boustrophedon). `leaf(face, centroid, area, passes,
/// uncertain)` receives every unsplit piece (`uncertain`: its coverage may differ
/// from its centroid's).
template <class Leaf>
void evaluate_subtriangle(const Path_proximity& prox, std::size_t f, const Triangle3d& t, const Refinement& R,
                          const std::vector<std::uint32_t>* parent, std::vector<std::vector<std::uint32_t>>& pool,
                          std::size_t level, std::size_t& leaves, Leaf& leaf) {
  const Vec3d c = triangle_centroid(t);
  const double rho = radius_about(t, c);
  std::vector<std::uint32_t>& ids = pool[level];
  if (parent) prox.filter(c, prox.radius() + rho, *parent, ids);
  else prox.gather(c, prox.radius() + rho, ids);
  const unsigned n = prox.passes(c, ids);
  const double d = prox.distance(c, ids);
  const bool uncertain = coverage_uncertain(d, prox.radius(), rho) && !(d <= prox.radius() && prox.covers(t, ids));
  if (int(level) >= R.max_depth() || !R.split(int(level), uncertain, n, prox.extrema(c, rho, ids))) {
    ++leaves;
    leaf(f, c, triangle_area(t), n, uncertain);
    return;
  }
  for (const Triangle3d& kt : split4(t))
    evaluate_subtriangle(prox, f, kt, R, &pool[level], pool, level + 1, leaves, leaf);
}

/// Heading-change turns of one robot's sub-path (see `Measure_options::turn_window`).
inline std::size_t count_turns(const std::vector<Vec3d>& pts, double angle_deg, double window, double eps) {
  const double cos_limit = std::cos(angle_deg * 3.14159265358979323846 / 180.0);
  struct Dir { double s_end; Vec3d d; };
  std::deque<Dir> recent;
  std::size_t turns = 0;
  double s = 0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    Vec3d d = sub3(pts[i + 1], pts[i]);
    const double len = norm3(d);
    if (len <= eps) continue;  // degenerate: no heading
    for (double& x : d) x /= len;
    while (recent.size() > 1 && recent.front().s_end < s - window) recent.pop_front();
    bool turn = false;
    for (const Dir& r : recent)
      if (dot3(r.d, d) < cos_limit) { turn = true; break; }
    if (turn) { ++turns; recent.clear(); }
    s += len;
    recent.push_back({s, d});
  }
  return turns;
}

} // namespace internal

/// \brief Per-face coverage (and optionally every sample) of `path` on `domain`,
/// for pictures. Same sampling and pass counting as `measure_coverage()`.
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
/// \param np optional `vertex_point_map`
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Coverage_field coverage_field(const TriangleMesh& domain, const Coverage_path& path, double radius,
                              const Measure_options& opt = {},
                              const NamedParameters& np = CGAL::parameters::default_values());

namespace internal {

/// The samples of the measures and what they cost.
struct Sample_run {
  double spacing = 0;
  bool capped = false;
  std::size_t count = 0, leaves = 0;
  double uncertain_area = 0;  ///< area of the leaves whose coverage may differ from their centroid's
};

/// Evaluates the area samples of `D` (the faces cut into k² sub-triangles, refined at
/// the edge of the swept region) and passes every leaf to `visit(face, centroid,
/// area, passes)`. A leaf whose centroid is farther than ρ from the distance δ (ρ its
/// radius about the centroid) is covered or uncovered as a whole, since the
/// distance to the path is 1-Lipschitz; the others add up to `uncertain_area`, a
/// bound on the error of the covered area.
template <class Visit>
void evaluate_samples(const Domain_triangles& D, const std::vector<int>& k, const Coverage_path& path, double radius,
                      const Measure_options& opt, Sample_run& run, Visit&& visit) {
  const Refinement refinement{opt.refine_depth, opt.overlap_refine_depth < 0 ? opt.refine_depth : opt.overlap_refine_depth};
  auto leaf = [&](std::size_t f, const Vec3d& c, double a, unsigned n, bool uncertain) {
    if (uncertain) run.uncertain_area += a;
    visit(f, c, a, n);
  };
  if (opt.algorithm == Measure_algorithm::sweep) {
    std::vector<Sweep_sample> S;
    std::size_t total = 0;
    for (int kf : k) total += std::size_t(kf) * std::size_t(kf);
    S.reserve(total);
    for_each_subtriangle(D, k, [&](std::size_t f, const Triangle3d& t) { S.emplace_back(f, t); });
    run.count = S.size();
    sweep_samples(Path_segments(path, D.planar), radius, std::move(S), refinement, run.leaves,
                  [&](const Sweep_sample& q, const Sweep_state& x, bool uncertain) {
                    leaf(q.face, q.c, triangle_area(q.t), x.passes, uncertain);
                  },
                  opt.threads);
    return;
  }
  // every sub-triangle has circumradius (about its centroid) below the spacing
  Path_proximity prox(path, radius, radius + run.spacing, D.planar, D.box, opt.proximity_index);
  // one candidate list per refinement level, sized up front: the recursion keeps
  // pointers into it
  std::vector<std::vector<std::uint32_t>> pool(std::size_t(refinement.max_depth()) + 1);
  for_each_subtriangle(D, k, [&](std::size_t f, const Triangle3d& t) {
    ++run.count;
    evaluate_subtriangle(prox, f, t, refinement, nullptr, pool, 0, run.leaves, leaf);
  });
}

template <class TriangleMesh, class NamedParameters, class Visit>
Sample_run run_samples(const TriangleMesh& domain, const Coverage_path& path, double radius,
                       const Measure_options& opt, const NamedParameters& np, Domain_triangles& D, Visit&& visit) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw invalid_argument("the tool radius must be a positive finite number (got " + std::to_string(radius) + ")");
  if (opt.sample_spacing < 0 || !std::isfinite(opt.sample_spacing))
    throw invalid_argument("the sample spacing must be positive (or 0 for radius/4)");
  if (opt.max_samples == 0) throw invalid_argument("max_samples must be positive");
  if (opt.refine_depth < 0 || opt.refine_depth > 12) throw invalid_argument("refine_depth must be in [0, 12]");
  if (opt.overlap_refine_depth < -1 || opt.overlap_refine_depth > 12)
    throw invalid_argument("overlap_refine_depth must be in [0, 12] (or -1: refine_depth)");
  check_path(path);
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                     get_const_property_map(CGAL::vertex_point, domain));
  D = domain_triangles(domain, vpm, opt.method);
  const double wanted = opt.sample_spacing > 0 ? opt.sample_spacing : radius / 4;
  std::vector<int> k;
  Sample_run run;
  run.spacing = choose_spacing(D, wanted, opt.max_samples, run.capped, k);
  evaluate_samples(D, k, path, radius, opt, run, visit);
  return run;
}

} // namespace internal

template <class TriangleMesh, class NamedParameters>
Coverage_field coverage_field(const TriangleMesh& domain, const Coverage_path& path, double radius,
                              const Measure_options& opt, const NamedParameters& np) {
  Coverage_field F;
  internal::Domain_triangles D;
  std::vector<double> face_area;
  const internal::Sample_run run = internal::run_samples(domain, path, radius, opt, np, D,
                        [&](std::size_t f, const internal::Vec3d& p, double a, unsigned n) {
                          if (F.face_coverage.size() <= f) {
                            F.face_coverage.resize(f + 1, 0.0);
                            F.face_overlap.resize(f + 1, 0.0);
                            F.face_passes.resize(f + 1, 0.0);
                            face_area.resize(f + 1, 0.0);
                          }
                          face_area[f] += a;
                          if (n >= 1) F.face_coverage[f] += a;
                          if (n >= 2) F.face_overlap[f] += a;
                          F.face_passes[f] += a * n;
                          if (opt.keep_samples) F.samples.push_back({Point_3(p[0], p[1], p[2]), a, f, n});
                        });
  F.sample_spacing = run.spacing;
  F.sample_cap_reached = run.capped;
  F.leaf_count = run.leaves;
  F.face_coverage.resize(D.tris.size(), 0.0);
  F.face_overlap.resize(D.tris.size(), 0.0);
  F.face_passes.resize(D.tris.size(), 0.0);
  face_area.resize(D.tris.size(), 0.0);
  for (std::size_t f = 0; f < D.tris.size(); ++f)
    if (face_area[f] > 0) {
      F.face_coverage[f] /= face_area[f];
      F.face_overlap[f] /= face_area[f];
      F.face_passes[f] /= face_area[f];
    }
  F.method = D.planar ? "planar" : "surface-euclidean-3d";
  return F;
}

/// \brief The measures of `path` on `domain` for a tool of radius `radius` (δ).
///
/// Coverage and overlap are area estimates from stratified samples (see the file
/// comment); lengths, turns and the outside lengths are computed on the polyline
/// exactly (planar) or to the sample spacing (surface: off-surface pieces are
/// classified at that resolution). Deterministic: the same input gives the same
/// numbers bit for bit.
///
/// `length_outside_domain`: planar, the length of the path outside the union of the
/// triangles (split at the boundary edges, exact); surface, the length of the path
/// farther than `surface_tolerance` from the mesh. `length_tool_outside`: the length
/// where the tool disk is not inside Ω — off Ω, or closer than δ·(1 − tool_tolerance)
/// to a boundary edge (the tolerance, 10⁻³ by default, keeps a path placed at
/// distance δ up to rounding and chord sag, as a clearance-respecting planner places
/// it, from counting); 0 on closed surfaces
/// unless the path leaves the surface.
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
/// \param np optional `vertex_point_map` (default `get(CGAL::vertex_point, domain)`)
/// \throws Error `invalid_argument` for a bad radius or option, `invalid_input`
/// for a bad mesh or path.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Coverage_measures measure_coverage(const TriangleMesh& domain, const Coverage_path& path, double radius,
                                   const Measure_options& opt = {},
                                   const NamedParameters& np = CGAL::parameters::default_values()) {
  using namespace internal;
  if (!(opt.turn_angle_deg >= 0) || opt.turn_angle_deg > 180)
    throw invalid_argument("turn_angle_deg must be in [0, 180]");
  if (!(opt.turn_window >= 0) || !std::isfinite(opt.turn_window)) throw invalid_argument("turn_window must be >= 0");
  if (!(opt.tool_tolerance >= 0) || opt.tool_tolerance >= 1) throw invalid_argument("tool_tolerance must be in [0, 1)");
  if (opt.surface_tolerance < 0 || !std::isfinite(opt.surface_tolerance))
    throw invalid_argument("surface_tolerance must be >= 0");
  Coverage_measures M;
  Domain_triangles D;
  double covered = 0, overlap = 0;
  const Sample_run run = run_samples(domain, path, radius, opt, np, D, [&](std::size_t, const Vec3d&, double a, unsigned n) {
    if (n >= 1) covered += a;
    if (n >= 2) overlap += a;
  });
  M.sample_spacing = run.spacing;
  M.sample_cap_reached = run.capped;
  M.sample_count = run.count;
  M.leaf_count = run.leaves;
  M.algorithm = opt.algorithm == Measure_algorithm::sweep ? "sweep" : "per-sample";
  M.coverage_error_bound = std::min(run.uncertain_area, D.area);
  M.method = D.planar ? "planar" : "surface-euclidean-3d";
  M.radius = radius;
  M.domain_area = D.area;
  // the sample areas add up to the domain area up to rounding; use the exact one
  M.covered_area = std::min(covered, D.area);
  M.overlap_area = std::min(overlap, M.covered_area);
  M.uncovered_area = D.area - M.covered_area;
  M.coverage_rate = M.covered_area / D.area;
  M.overlap_rate = M.overlap_area / D.area;
  M.face_count = D.tris.size();
  M.path_points = path.points.size();
  M.turn_angle_deg = opt.turn_angle_deg;

  // ---- lengths and turns, per robot
  auto P = [&](std::size_t i) {
    const Point_3& p = path.points[i];
    return Vec3d{p.x(), p.y(), D.planar ? 0.0 : p.z()};
  };
  double ext = 0;
  for (int k = 0; k < 3; ++k) ext = std::max(ext, D.box[k + 3] - D.box[k]);
  const double eps = 1e-12 * std::max(1.0, ext);
  M.robot_count = path.robot_count();
  for (std::size_t r = 0; r < M.robot_count; ++r) {
    const auto [b, e] = path.robot_range(r);
    std::vector<Vec3d> pts;
    double L = 0;
    for (std::size_t i = b; i < e; ++i) pts.push_back(P(i));
    for (std::size_t i = b; i + 1 < e; ++i) {
      const double l = norm3(sub3(pts[i + 1 - b], pts[i - b]));
      L += l;
      switch (path.tags[i]) {
        case Path_tag::lane: M.length_lane += l; break;
        case Path_tag::turn: M.length_turn += l; break;
        case Path_tag::transfer: M.length_transfer += l; break;
        case Path_tag::perimeter: M.length_perimeter += l; break;
        case Path_tag::passage: M.length_passage += l; break;
      }
    }
    M.robot_lengths.push_back(L);
    M.robot_turns.push_back(count_turns(pts, opt.turn_angle_deg, opt.turn_window, eps));
    M.length += L;
    M.turns += M.robot_turns.back();
  }
  M.lower_bound = D.area / (2 * radius);
  M.length_ratio = M.length / M.lower_bound;

  // ---- length off the domain and length where the tool disk leaves it
  using Tri_iterator = std::vector<Kernel::Triangle_3>::const_iterator;
  using Tri_tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, Tri_iterator>>>;
  std::vector<Kernel::Triangle_3> ktris;
  ktris.reserve(D.tris.size());
  for (const auto& t : D.tris)
    ktris.emplace_back(Kernel::Point_3(t[0][0], t[0][1], t[0][2]), Kernel::Point_3(t[1][0], t[1][1], t[1][2]),
                       Kernel::Point_3(t[2][0], t[2][1], t[2][2]));
  Tri_tree tri_tree(ktris.begin(), ktris.end());
  tri_tree.accelerate_distance_queries();
  const double on_tol = D.planar ? 1e-9 * std::max(1.0, ext)
                                 : (opt.surface_tolerance > 0 ? opt.surface_tolerance : 0.05 * radius);
  auto off_domain = [&](const Vec3d& p) {
    return tri_tree.squared_distance(Kernel::Point_3(p[0], p[1], p[2])) > on_tol * on_tol;
  };
  const double tool_r = radius * (1 - opt.tool_tolerance);
  internal::Segment_grid bgrid;
  if (!D.boundary.empty()) bgrid = internal::Segment_grid(D.boundary, 2 * radius, 0.0, D.box);
  std::vector<std::uint32_t> cand;
  std::vector<std::pair<double, double>> out_iv, tool_iv;
  const double piece = M.sample_spacing > 0 ? std::min(M.sample_spacing, radius / 4) : radius / 4;
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
    if (!path.has_segment(i)) continue;
    const Seg3d s{P(i), P(i + 1)};
    const double len = norm3(sub3(s.b, s.a));
    if (len <= 0) continue;
    out_iv.clear();
    tool_iv.clear();
    // breakpoints: where the segment crosses a boundary edge (planar), or a
    // uniform subdivision at the sample resolution (surface)
    std::vector<double> ts = {0.0, 1.0};
    if (D.planar) {
      if (!D.boundary.empty()) {
        bgrid.candidates(s, 1e-9 * std::max(1.0, ext), cand);
        const double dx = s.b[0] - s.a[0], dy = s.b[1] - s.a[1];
        for (std::uint32_t id : cand) {
          const Seg3d& e = D.boundary[id];
          const double ex = e.b[0] - e.a[0], ey = e.b[1] - e.a[1];
          const double den = dx * ey - dy * ex;
          const double wx = e.a[0] - s.a[0], wy = e.a[1] - s.a[1];
          if (std::abs(den) > 1e-300) {
            const double t = (wx * ey - wy * ex) / den, u = (wx * dy - wy * dx) / den;
            if (t > 0 && t < 1 && u >= -1e-12 && u <= 1 + 1e-12) ts.push_back(t);
          } else {  // parallel: the ends of the edge, projected, bound any overlap
            const double dd = dx * dx + dy * dy;
            for (const Vec3d& q : {e.a, e.b}) {
              const double t = ((q[0] - s.a[0]) * dx + (q[1] - s.a[1]) * dy) / dd;
              if (t > 0 && t < 1) ts.push_back(t);
            }
          }
        }
      }
    } else {
      const std::size_t m = std::min<std::size_t>(1u << 20, std::size_t(std::ceil(len / piece)));
      for (std::size_t c = 1; c < m; ++c) ts.push_back(double(c) / double(m));
    }
    std::sort(ts.begin(), ts.end());
    for (std::size_t c = 0; c + 1 < ts.size(); ++c) {
      if (ts[c + 1] - ts[c] <= 0) continue;
      if (off_domain(lerp3(s.a, s.b, 0.5 * (ts[c] + ts[c + 1])))) out_iv.emplace_back(ts[c], ts[c + 1]);
    }
    tool_iv = out_iv;
    if (!D.boundary.empty()) {
      bgrid.candidates(s, tool_r, cand);
      for (std::uint32_t id : cand) {
        double t0, t1;
        if (near_interval(s, D.boundary[id], tool_r, t0, t1)) tool_iv.emplace_back(t0, t1);
      }
    }
    M.length_outside_domain += len * union_length(out_iv);
    M.length_tool_outside += len * union_length(tool_iv);
  }
  return M;
}

/// \brief A plain-text report of the measures, one quantity per line, for people.
inline void write_measures_text(std::ostream& os, const Coverage_measures& m) {
  const auto flags = os.flags();
  const auto prec = os.precision();
  os << std::setprecision(6);
  os << "method:                " << m.method << "\n"
     << "radius:                " << m.radius << "\n"
     << "domain area:           " << m.domain_area << "\n"
     << "coverage rate:         " << 100 * m.coverage_rate << " %  (uncovered area " << m.uncovered_area << ")\n"
     << "overlap rate:          " << 100 * m.overlap_rate << " %  (area " << m.overlap_area << ")\n"
     << "length:                " << m.length << "  (lane " << m.length_lane << ", turn " << m.length_turn
     << ", transfer " << m.length_transfer << ", perimeter " << m.length_perimeter;
  if (m.length_passage > 0) os << ", passage " << m.length_passage;
  os << ")\n"
     << "lower bound A/(2r):    " << m.lower_bound << "\n"
     << "length ratio:          " << m.length_ratio << "\n"
     << "turns (>" << m.turn_angle_deg << " deg):        " << m.turns << "\n"
     << "length off domain:     " << m.length_outside_domain << "\n"
     << "length tool outside:   " << m.length_tool_outside << "\n"
     << "robots:                " << m.robot_count << "\n";
  if (m.robot_count > 1)
    for (std::size_t r = 0; r < m.robot_count; ++r)
      os << "  robot " << r << ":             length " << m.robot_lengths[r] << ", turns " << m.robot_turns[r] << "\n";
  os << "samples:               " << m.sample_count << " (spacing " << m.sample_spacing << ", " << m.algorithm << ")"
     << (m.sample_cap_reached ? "  [sample cap reached: spacing enlarged]" : "") << "\n"
     << "coverage error bound:  " << 100 * m.coverage_error_bound / m.domain_area << " %  (area "
     << m.coverage_error_bound << ")\n";
  os.flags(flags);
  os.precision(prec);
}

} // namespace CGAL_QD

#endif // CGAL_QD_COVERAGE_MEASURES_H
