// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_COVERAGE_PATH_H
#define CGAL_QD_COVERAGE_PATH_H

/// \file coverage_path.h
/// Last stages: lanes in every cell and one continuous path (paper §IV-E, DESIGN.md
/// §1-3).
///
/// * Lanes are regular horizontal leaves (level sets of h = Im xi). In each cell they
///   start from points of a *transversal*, a gradient line of h across the cell from
///   one side to the other (or once around a cylinder), so they are ordered from side
///   to side and never cross.
/// * Spacing, guaranteed mode (default): each next lane is the farthest one along the
///   transversal whose largest distance to the previous lane is <= 2 delta (1 - margin);
///   the first and last lanes are within delta (1 - margin) of the cell's sides, which
///   the neighbouring cells cover from their side. Step mode (`step` > 0): lanes every
///   `step` of transversal length, for comparison with the paper's density step.
/// * Clearance: lanes are cut where they come closer than the clearance c to the
///   boundary and every part that keeps it is kept, so lanes end on the clearance
///   curves {d = c} (internal/clearance_curves.h). Distances are Euclidean (3D
///   chordal on surfaces).
/// * Tour: an Euler circuit of the doubled dual graph (euler_tour.h). A strip is crossed
///   twice: the first crossing takes lanes 1, 3, 5, ..., the second 2, 4, 6, ... from the
///   other side, so the union has the full density (`Strip_sweep::interlaced`); or
///   the first crossing takes every lane and the second is a transfer
///   (`Strip_sweep::once`: turns across one gap instead of two, and sub-strips); by
///   default both are planned and the shorter kept. Rings and cylinders are swept once,
///   as a spiral of closed lanes joined by short steps.
/// * Perimeter passes: the first time the path reaches a clearance curve it goes once
///   round it. With c = delta the disk then sweeps every point of the band between the
///   boundary and the curve that a disk inside the domain can reach, which the lanes'
///   ends and the turns (taking every other gap) do not.
/// * Turns and transfers: along the clearance curve when both ends are on the same one,
///   otherwise (or when that is the long way round) shortest routes along mesh edges
///   through vertices that keep the clearance. Every point of the path then shares a
///   face with the next one.

//
/// The stages live in their own headers: lanes and transversals in internal/lanes.h,
/// their spacing in internal/lane_spacing.h, a cell's lanes (direction, partial lanes,
/// clearance) in internal/cell_lanes.h with the safety net for missed parts in
/// internal/coverage_safety_net.h, and the path in internal/path_assembly.h.

#include <CGAL_QD/cells.h>
#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/default_types.h>
#include <CGAL_QD/euler_tour.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/internal/cell_lanes.h>
#include <CGAL_QD/internal/free_space.h>
#include <CGAL_QD/internal/missed_point_spurs.h>
#include <CGAL_QD/internal/path_assembly.h>
#include <CGAL_QD/internal/path_routing.h>
#include <CGAL_QD/internal/parallel_for.h>
#include <CGAL_QD/internal/path_space.h>
#include <CGAL_QD/path.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_QD {

/// \brief Which trajectories the lanes of a strip follow.
enum class Lane_direction {
  automatic,  ///< per strip, whichever needs fewer lanes (so fewer turns) for the same spacing rule
  horizontal, ///< level sets of Im xi: boundary to boundary (the paper's)
  vertical    ///< level sets of Re xi: from one critical side to the other, along the boundary arcs
};

/// \brief How many lanes a strip gets where its leaves converge.
enum class Lane_density {
  need,    ///< sub-strips where the need changes (internal/sub_strips.h), and partial lanes inside them
  partial, ///< partial lanes only: a lane is kept only where its neighbours leave a gap above the target (internal/lane_density.h)
  full     ///< whole leaves, boundary to boundary, at the largest gap (dense where leaves converge)
};

/// \brief How a strip on the tour (crossed twice by the Euler circuit) is swept.
enum class Strip_sweep {
  automatic,  ///< plan both, keep the shorter path (or, `Path_objective::turns`, the one with fewer turns)
  interlaced, ///< the paper's: each crossing takes every other lane, the two crossings interlaced
  once        ///< the first crossing takes every lane, side by side (with sub-strips where the need changes); the second is a transfer
};

/// \brief What `Lane_direction::automatic` keeps of the plans it tries.
enum class Path_objective {
  length, ///< the shortest path
  turns   ///< the path with the fewest turns
};

struct Coverage_options {
  double radius = 0;        ///< tool radius delta (required, > 0)
  double clearance = -1;    ///< distance kept from the boundary; negative: = radius
  double step = 0;          ///< > 0: lanes every `step` along the transversal (paper's epsilon mode)
  /// Guaranteed mode: lane gaps are <= 2 delta (1 - margin), and a lane is at most
  /// delta (1 - margin) from a cell's side (and its end that far inside the perimeter
  /// pass's swath). The gaps are measured at the lanes' points and segment midpoints,
  /// as chords on a curved surface; the margin covers the bulge of the surface between
  /// two lanes and the sampling of curved ones. Straight lanes in the plane are
  /// measured exactly: the flat foliation's take `flat_lane_margin` (flat_differential.h).
  double margin = 0.05;
  std::size_t robots = 1;   ///< split the path into this many contiguous parts of nearly equal length
  /// Threads for the lanes (cells, or a strip and its sub-strips, side by side; 0: one
  /// per core). The plan does not depend on it.
  unsigned threads = 0;
  std::size_t max_lanes = 200000; ///< bound on the total number of lanes
  Lane_direction lane_direction = Lane_direction::automatic; ///< strips only; rings and cylinders keep closed leaves
  Lane_density lane_density = Lane_density::need; ///< guaranteed mode, any surface, closed leaves too, sub-strips too; step mode keeps whole leaves
  Path_objective objective = Path_objective::length; ///< which plan `Lane_direction::automatic` keeps; `turns` also keeps strips whole (no sub-strips)
  /// `Path_objective::length`: what a turn costs, as a length. Of the layouts tried
  /// (lane directions, strip sweeps, sub-strips, run orders) the one with the least
  /// length + turn_cost × turns is kept. The default, a tenth of the radius, is a
  /// tie-break: it refuses a layout that saves less than that per turn it adds
  /// (sub-strips on the terrain of examples/data: 0.06 % shorter with 39 % more
  /// turns) and leaves real savings alone. Larger values trade length for turns
  /// (the radius: nl_field_188 1.45 -> 1.53 times the lower bound, 428 -> 254 turns).
  /// Negative: a tenth of the radius; 0: the length alone.
  double turn_cost = -1;
  /// Strips on the tour: interlaced (two crossings, every other lane each), swept
  /// once (every lane on the first crossing: a turn joins neighbouring lanes, one gap
  /// apart instead of two, and the strip may be split into sub-strips where the lanes
  /// it needs change; the second crossing is a transfer), or both tried.
  Strip_sweep strip_sweep = Strip_sweep::automatic;
  /// Guaranteed mode: an open lane ends where it comes within
  /// c + delta (1 - margin) of the boundary, the inner edge of the perimeter pass's
  /// swath, instead of on the clearance curve; the band below is the pass's. An end
  /// is kept whole where the lane meets that level at a shallow angle (the cut would
  /// be longer than twice the band) or where a point beside its cut part would be
  /// left farther than delta (1 - margin) from every lane of its cell. Saves the
  /// double sweep of the band at every lane end (session 9: 5-15 % of the length on
  /// planar domains; session 14, curved surfaces: terrain 9 %, shark 5 %).
  bool short_lane_ends = true;
  /// Planar domains: obstacles that were meshed through (see `split_islands()`),
  /// each a simple polygon in the xy plane. The decomposition ignores them; the
  /// path goes round them: lanes are cut at their clearance curves, turns and
  /// transfers keep the clearance from them, and each gets a perimeter pass.
  std::vector<std::vector<Point_2>> islands;
  /// Any surface: faces of the decomposed mesh, by their index in `faces(tm)`, that
  /// fill islands (see `fill_mesh_islands()`: the filled lakes of a terrain). Treated
  /// like `islands`: the decomposition ran over them, the path goes round them.
  std::vector<std::size_t> island_faces;
  /// Planar domains, guaranteed mode: points of the domain that the coverage safety
  /// net also checks (internal/missed_point_spurs.h), besides the free space's own
  /// vertices and face centroids; those outside the free space are ignored. Give the
  /// vertices and centroids of the mesh the coverage is measured on when the plan
  /// runs on another (islands meshed through, or the domain inside a larger mesh).
  std::vector<Point_3> check_points;
  /// Called after the lanes of each cell are traced, with the cells done, the cells in
  /// all and the lanes so far: progress on big domains (the lanes are most of the
  /// plan's time). `Lane_direction::automatic` plans the strips that prefer vertical
  /// lanes a second time, after the others: they are counted once more in both counts.
  std::function<void(std::size_t cells_done, std::size_t cells, std::size_t lanes)> progress;
};

struct Cell_plan {
  Cell_kind kind = Cell_kind::strip;
  std::size_t lanes = 0;
  double transversal_length = 0;
  bool closed_transversal = false;
  int extra_transversals = 0; ///< transversals added for parts of the cell the first one's lanes miss
  std::size_t partial_lanes = 0;  ///< lanes shortened or split by the need-based density
  double lane_length_kept = 1;    ///< kept / traced lane length (need-based density)
  std::size_t sub_strips = 1;     ///< parts the strip was split into along Re xi (need-based density)
  bool vertical_lanes = false; ///< lanes along Re xi = const (else Im xi = const)
  int visits = 0;
};

struct Coverage_plan {
  Coverage_path path;
  std::vector<Cell_plan> cells;
  std::vector<Tour_step> tour;
  std::size_t lanes = 0;
  std::vector<std::string> warnings;
  std::string lane_direction; ///< "horizontal", "vertical" or "mixed" (per cell in `cells`)
  std::string strip_sweep = "none"; ///< how the strips on the tour were swept: "interlaced", "once", or "none" (no strip on the tour)
  std::string spacing = "guaranteed";
  double margin = 0; ///< guaranteed mode: the lane margin used (`Coverage_options::margin`)
  /// Per path point: which traversal of its strip the segment starting there belongs
  /// to (0 or 1, the two interlaced passes), or -1 for turns, transfers, perimeter
  /// passes and cells swept once. Same length as `path.points`.
  std::vector<int> segment_pass;
  /// Moves between parts of the free space that no route keeping the clearance joins
  /// (necks narrower than twice the clearance), and their total length: they go
  /// through the neck along its middle, inside the domain but closer than the
  /// clearance, tagged `Path_tag::passage`.
  std::size_t narrow_passages = 0;
  double narrow_passage_length = 0;
  /// Spurs (planar, guaranteed mode): out-and-back moves from the path to points near
  /// the boundary that it missed, where the mesh's clearance curve stops short of a
  /// tongue of the free space (internal/missed_point_spurs.h); their number and length.
  std::size_t spurs = 0;
  double spur_length = 0;
  /// The mesh the path runs in: the decomposed mesh without the faces inside the
  /// islands (the decomposed mesh itself when there are none). Pictures draw it.
  std::shared_ptr<const internal::Mesh_arrays> free_space;
  /// Seconds per stage: "path_space" (the free space, the distance to its boundary,
  /// the clearance curves, the router), "lanes", "assembly" (all layouts and lane
  /// directions tried, the robots' split).
  std::vector<std::pair<std::string, double>> timings;
};

/// \brief The length a turn costs in `opt` (`Coverage_options::turn_cost`, its default resolved).
inline double turn_cost(const Coverage_options& opt) { return opt.turn_cost < 0 ? 0.1 * opt.radius : opt.turn_cost; }

namespace internal {

/// Heading changes of more than 45 degrees along the whole path (all robots).
inline std::size_t path_turns(const Coverage_path& path) {
  std::size_t turns = 0;
  for (std::size_t r = 0; r < path.robot_count(); ++r) {
    const auto [b, e] = path.robot_range(r);
    std::vector<Vec3d> pts;
    for (std::size_t i = b; i < e; ++i) pts.push_back({path.points[i].x(), path.points[i].y(), path.points[i].z()});
    turns += count_turns(pts, 45, 0, 1e-12);
  }
  return turns;
}

/// What `Path_objective::length` minimises over the layouts tried (`Coverage_options::turn_cost`).
inline double path_cost(const Coverage_path& path, const Coverage_options& opt) {
  const double per_turn = turn_cost(opt);
  return path.length() + (per_turn > 0 ? per_turn * double(path_turns(path)) : 0.0);
}

} // namespace internal

/// \brief Whether plan `a` is better than plan `b` of the same domain by
/// `opt.objective`: fewer turns, or the least length + turn_cost(opt) x turns.
/// Every automatic choice of `plan_coverage_path` keeps the better one by this; so
/// does a caller choosing among plans of its own (`cgal_qd plan` among the islands
/// of `automatic_island_sizes`).
inline bool better_plan(const Coverage_plan& a, const Coverage_plan& b, const Coverage_options& opt) {
  if (opt.objective == Path_objective::turns) return internal::path_turns(a.path) < internal::path_turns(b.path);
  return internal::path_cost(a.path, opt) < internal::path_cost(b.path, opt);
}

namespace internal {

inline void check_coverage_options(const Coverage_options& opt) {
  if (!(opt.radius > 0) || !std::isfinite(opt.radius))
    throw invalid_argument("the tool radius must be a positive number (got " + std::to_string(opt.radius) + ")");
  if (opt.step < 0 || !std::isfinite(opt.step)) throw invalid_argument("the lane step must be >= 0");
  if (opt.robots < 1) throw invalid_argument("the number of robots must be at least 1");
  if (!(opt.margin >= 0 && opt.margin < 0.5)) throw invalid_argument("the lane margin must be in [0, 0.5)");
  if (!std::isfinite(opt.turn_cost)) throw invalid_argument("the turn cost must be a finite number");
}

/// The clearance curves and the lane ends need edges of about delta / 2 near the
/// boundary; a graded mesh (mesh_polygon_domain's tool_radius) may be coarser inside.
inline void warn_if_coarse_near_boundary(const Mesh_arrays& P, const Boundary_distance& dist, double c, double delta,
                                         std::vector<std::string>& warnings) {
  double sum = 0;
  std::size_t count = 0;
  for (const auto& e : P.edge_vertices) {
    const Vec3 &a = P.position[e[0]], &b = P.position[e[1]];
    if (!dist.empty() && std::min(dist(a), dist(b)) > c + delta) continue;
    sum += (b - a).norm();
    ++count;
  }
  const double near_edge = count ? sum / double(count) : 0;
  if (near_edge > 0.5 * delta * (1 + 1e-3))
    warnings.push_back("the mesh's mean edge length near the boundary (" + std::to_string(near_edge) +
                       ") is more than half the tool radius: the clearance curves and the lane spacing are "
                       "not resolved (measured on such meshes: points missed, the path within 0.73 radius of "
                       "the boundary); remesh to edges of about radius / 2 first "
                       "(CGAL::Polygon_mesh_processing::isotropic_remeshing; polygon domains: "
                       "Polygon_meshing_options::tool_radius)");
}

inline Cell_lane_options cell_lane_options(const Coverage_options& opt, bool planar) {
  const double delta = opt.radius, c = opt.clearance < 0 ? delta : opt.clearance;
  Cell_lane_options o;
  o.spacing.delta = delta;
  o.spacing.clearance = c;
  o.spacing.target = 2 * delta * (1 - opt.margin);
  o.spacing.side_target = delta * (1 - opt.margin);
  o.spacing.step = opt.step;
  o.spacing.max_lanes = opt.max_lanes;
  // Planar domains only: on a curved surface the distances are chordal.
  o.spacing.perimeter_pass = planar;
  o.spacing.regula_falsi = planar;
  // missed: farther than the side target from all lanes, or in step mode (sparse on
  // purpose) farther than the step
  // (never beyond the point check's tolerance, 1 % of the radius)
  const double miss = std::min(1.05 * o.spacing.side_target, 1.01 * delta);
  o.miss.miss_distance = opt.step > 0 ? std::max(opt.step, miss) : miss;
  o.miss.reach_distance = opt.step > 0 ? 0.5 * o.miss.miss_distance : o.spacing.side_target;
  // A point p with c <= d(p) <= c + x is within x of the clearance curve (d is
  // 1-Lipschitz), which the perimeter pass sweeps: planar domains leave the band to
  // it (up to 0.97 of the side target: the lane spacing leaves it the points where the
  // normal reaches c + 0.9 delta (1 - m) within delta (1 - m), and the points between
  // such a lane and the boundary, at a slant, are up to that far). On curved surfaces
  // d is chordal, so only half the clearance is left.
  o.miss.perimeter_band = planar && opt.step <= 0 ? c + 0.97 * o.spacing.side_target : 0.5 * c;
  o.miss.grid_cell = 2 * o.spacing.target;
  o.thin = opt.lane_density != Lane_density::full && opt.step <= 0;
  // (sub-strips shorten the lanes and add turns)
  o.sub_strips = opt.lane_density == Lane_density::need && opt.step <= 0 && opt.objective == Path_objective::length;
  o.reorder_runs = o.thin;
  o.sweep_strips_once = opt.strip_sweep == Strip_sweep::once;
  // (the pass sweeps up to c + delta; straight turns between the shortened ends, walked
  // on the surface where it is curved, keep the clearance)
  if (opt.step <= 0 && opt.short_lane_ends) o.lane_end_clearance = c + o.spacing.side_target;
  return o;
}

// What the report says about a cell's lanes.
inline void describe_cell_lanes(const Cell_lanes& cl, Cell_plan& cp) {
  cp.vertical_lanes = cl.vertical;
  cp.extra_transversals = cl.extra_transversals;
  cp.partial_lanes = cl.partial_lanes;
  cp.lane_length_kept = cl.lane_length_kept;
  cp.lanes = cl.lanes.size();
  cp.sub_strips = cl.sub_strips;
}

// Seconds since `t`, and `t` moved to now.
inline double lap(std::chrono::steady_clock::time_point& t) {
  const auto now = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}

// The lanes of every cell: horizontal, or the vertical lanes `vertical[ci]` holds.
// Cells listed in `only` are planned (the others are left as they are in `cells`),
// one per thread (a single cell: its sub-strips on a thread of their own). Each cell's
// lanes depend on that cell only, so the result does not depend on the threads; the
// lane bound is checked as cells finish, which throws whenever the total exceeds it.
inline void plan_cells(const Cell_lane_planner& planner, const std::vector<Spaced_lanes>& vertical,
                       const std::vector<std::size_t>& only, const Coverage_options& opt,
                       std::vector<Cell_lanes>& cells, std::size_t progress_done, std::size_t progress_total) {
  std::size_t lanes = 0, done = 0;
  for (const Cell_lanes& cl : cells) lanes += cl.lanes.size();
  std::mutex progress;
  const unsigned inner = only.size() == 1 ? opt.threads : 1;
  parallel_for(only.size(), opt.threads, [&](std::size_t i) {
    const std::size_t ci = only[i];
    Cell_lanes planned = planner.plan(int(ci), vertical.empty() ? nullptr : &vertical[ci], inner);
    std::lock_guard<std::mutex> lock(progress);
    lanes += planned.lanes.size();
    lanes -= cells[ci].lanes.size();
    cells[ci] = std::move(planned);
    if (lanes > opt.max_lanes) throw invalid_argument("more than max_lanes lanes: the radius is too small for this domain");
    if (opt.progress) opt.progress(progress_done + ++done, progress_total, lanes);
  });
}

// What the report says of each cell and of the lane directions.
inline void describe_cells(const Cell_decomposition& D, const std::vector<Cell_lanes>& cells, Coverage_plan& plan) {
  plan.cells.assign(cells.size(), Cell_plan());
  plan.lanes = 0;
  std::size_t vertical = 0, strips = 0;
  for (std::size_t ci = 0; ci < cells.size(); ++ci) {
    Cell_plan& cp = plan.cells[ci];
    cp.kind = D.cells[ci].kind;
    cp.transversal_length = cells[ci].transversal.length();
    cp.closed_transversal = cells[ci].transversal.closed;
    describe_cell_lanes(cells[ci], cp);
    plan.lanes += cells[ci].lanes.size();
    vertical += cp.vertical_lanes;
    strips += cp.kind == Cell_kind::strip;
  }
  plan.lane_direction = vertical == 0 ? "horizontal" : vertical == strips ? "vertical" : "mixed";
}

// The run orders of the cells swept once (Cell_lanes::nearest_first, by straight
// joins, planned with the lanes) searched again with the moves as the path drives
// them (run_order.h), for the cells listed in `only`, one after the other: the probe's
// routes use the space's router, which keeps its search state.
inline void order_runs_as_driven(Path_space& space, bool planar, const Cell_lane_options& lane_options,
                                 const std::vector<std::size_t>& only, std::vector<Cell_lanes>& cells) {
  std::vector<std::string> probe_warnings;  // a probe's moves are not the path's
  Path_assembler probe(space, planar, probe_warnings, lane_options.lane_end_clearance);
  const Move_length driven = [&](const Vec3& a, int a_face, const Vec3& b, int b_face) {
    return probe.move_length(a, a_face, b, b_face);
  };
  for (std::size_t ci : only) {
    Cell_lanes& cl = cells[ci];
    if (!cl.nearest_first.empty()) cl.nearest_first = driven_run_order(cl.nearest_first, driven);
    // (in place: a cell's split is shared only by copies of its whole lanes, and the
    // cells reordered here were all just planned, by plan_cells, which replaces them)
    if (cl.split && !cl.split->nearest_first.empty())
      cl.split->nearest_first = driven_run_order(cl.split->nearest_first, driven);
  }
}

// The path through the cells' lanes: the visits along the Euler tour of the doubled
// dual graph. Cells swept once may offer their runs nearest first and their
// sub-strips: the path is assembled with each (all such cells at once) and the
// shortest kept, since the straight joins that estimate them miss the turns round
// the boundary and the islands.
template <class TriangleMesh>
Coverage_plan assemble_plan(const Surface_decomposition<TriangleMesh>& S, Path_space& space,
                            const Cell_lane_options& lane_options, const std::vector<Cell_lanes>& cells,
                            const Coverage_options& opt) {
  const std::size_t nc = cells.size();
  Coverage_plan plan;
  plan.spacing = opt.step > 0 ? "step" : "guaranteed";
  if (opt.step <= 0) plan.margin = opt.margin;
  plan.free_space = space.free_space().arrays;
  describe_cells(S.cells, cells, plan);
  std::vector<Transversal> transversals(nc);
  for (std::size_t ci = 0; ci < nc; ++ci) transversals[ci] = cells[ci].transversal;
  // layout 0: the lanes as planned; 1: runs nearest first; 2: sub-strips; 3: both
  auto layout_of = [&](int k, std::size_t ci) -> const Cell_lanes& {
    return k >= 2 && cells[ci].split ? *cells[ci].split : cells[ci];
  };
  auto runs_of = [&](int k, std::size_t ci) -> const std::vector<std::vector<Lane>>& {
    const Cell_lanes& cl = layout_of(k, ci);
    return k % 2 == 1 && !cl.nearest_first.empty() ? cl.nearest_first : cl.lanes;
  };
  struct Layout {
    Assembled_path assembled;
    std::vector<Tour_step> tour;
    std::vector<std::string> warnings;
    std::vector<int> visits;
  };
  // The runs ordered as driven (run_order.h) keep their tour's orientations where the
  // cell is the whole plan (a flat run: sample_2 1-2 % shorter than each run from its
  // nearer end). A cell entered from another is driven run by run from the nearer
  // end: the shark's seven cells, 103.7 against 109.2 with the tours' orientations.
  const bool tour_kept_whole = nc == 1;
  auto assemble = [&](int k) {
    Layout out;
    std::vector<std::vector<int>> pass(nc);
    for (std::size_t ci = 0; ci < nc; ++ci) {
      pass[ci] = layout_of(k, ci).pass;
      pass[ci].resize(runs_of(k, ci).size(), 0);
    }
    Path_assembler assembler(space, S.topology.planar, out.warnings, lane_options.lane_end_clearance);
    out.visits.assign(nc, 0);
    for (const Cell_visit& v : cell_visits(S.cells, pass, transversals, out.tour)) {
      ++out.visits[v.cell];
      assembler.drive(v, runs_of(k, v.cell), plan.cells[v.cell].vertical_lanes,
                      tour_kept_whole && k % 2 == 1 && !layout_of(k, v.cell).nearest_first.empty());
    }
    out.assembled = assembler.finish();
    return out;
  };
  const bool any_nearest_first =
      std::any_of(cells.begin(), cells.end(), [](const Cell_lanes& cl) { return !cl.nearest_first.empty(); });
  const bool any_split = std::any_of(cells.begin(), cells.end(), [](const Cell_lanes& cl) { return bool(cl.split); });
  const bool split_reordered = std::any_of(cells.begin(), cells.end(), [](const Cell_lanes& cl) {
    return cl.split && !cl.split->nearest_first.empty();
  });
  // (with the turns objective there are no sub-strips, so the layouts differ only by
  // their run orders, and they are compared by length, as before)
  auto cost = [&](const Layout& l) {
    return opt.objective == Path_objective::turns ? l.assembled.path.length() : path_cost(l.assembled.path, opt);
  };
  Layout best = assemble(0);
  double best_cost = cost(best);
  int kept = 0;
  for (int k = 1; k < 4; ++k) {
    if ((k == 1 && !any_nearest_first) || (k >= 2 && !any_split) || (k == 3 && !split_reordered && !any_nearest_first))
      continue;
    Layout other = assemble(k);
    const double other_cost = cost(other);
    if (other_cost < best_cost) { best = std::move(other); best_cost = other_cost; kept = k; }
  }
  // the warnings of the lanes driven (a split cell's own, not its whole strip's)
  for (std::size_t ci = 0; ci < nc; ++ci) {
    const std::vector<std::string>& w = layout_of(kept, ci).warnings;
    plan.warnings.insert(plan.warnings.end(), w.begin(), w.end());
  }
  if (kept != 0) {
    plan.lanes = 0;
    for (std::size_t ci = 0; ci < nc; ++ci) {
      if (kept >= 2 && cells[ci].split) describe_cell_lanes(*cells[ci].split, plan.cells[ci]);
      plan.lanes += layout_of(kept, ci).lanes.size();
      if (kept % 2 == 1) plan.cells[ci].lanes = runs_of(kept, ci).size();
    }
  }
  for (std::size_t ci = 0; ci < nc; ++ci) plan.cells[ci].visits = best.visits[ci];
  plan.tour = std::move(best.tour);
  plan.warnings.insert(plan.warnings.end(), best.warnings.begin(), best.warnings.end());
  plan.path = std::move(best.assembled.path);
  plan.segment_pass = std::move(best.assembled.segment_pass);
  plan.narrow_passages = best.assembled.narrow_passages;
  plan.narrow_passage_length = best.assembled.narrow_passage_length;
  if (S.topology.planar && opt.step <= 0) {
    Spur_options so;
    so.delta = opt.radius;
    so.clearance = lane_options.spacing.clearance;
    so.reach = opt.radius;
    so.missed_beyond = opt.radius * (1 + 1e-2); // the point check's tolerance
    for (const Point_3& q : opt.check_points) so.extra_points.emplace_back(q.x(), q.y(), q.z());
    const Spur_report sr = add_spurs_to_missed_points(space.mesh(), space.distance(), so, plan.path, plan.segment_pass);
    plan.spurs = sr.spurs;
    plan.spur_length = sr.length;
    if (sr.not_reached > 0)
      plan.warnings.push_back(std::to_string(sr.not_reached) + " points near the boundary are farther than the "
                              "radius from the path, and no straight move keeping the clearance reaches a point "
                              "that covers them");
  }
  if (plan.path.points.size() < 2) throw invalid_argument("no lane fits in the domain with this radius and clearance");
  if (plan.narrow_passages > 0)
    plan.warnings.push_back(std::to_string(plan.narrow_passages) + " moves pass necks narrower than twice the "
                            "clearance (" + std::to_string(plan.narrow_passage_length) + " long in all): the path "
                            "comes closer than the clearance to the boundary there (tagged as passages)");
  split_among_robots(plan.path, opt.robots, &plan.segment_pass);
  return plan;
}

// The lanes of cells planned with their strips on the tour swept once, laid out for
// interlaced crossings: in each such strip the whole lanes in the two passes
// alternately, without the sub-strips and the run orders (which only a strip swept
// whole can drive). The lanes themselves do not depend on the sweep.
inline std::vector<Cell_lanes> interlaced_layout(const Cell_decomposition& D, const std::vector<Cell_lanes>& once) {
  std::vector<Cell_lanes> out = once;
  for (std::size_t ci = 0; ci < out.size(); ++ci) {
    const Cell& c = D.cells[ci];
    if (c.kind != Cell_kind::strip || (c.zeros.size() != 1 && c.zeros.size() != 2)) continue;
    Cell_lanes& cl = out[ci];
    for (std::size_t k = 0; k < cl.pass.size(); ++k) cl.pass[k] = int(k % 2);
    cl.split.reset();
    cl.nearest_first.clear();
  }
  return out;
}

// Strips that take vertical lanes: every strip that has any (Lane_direction::vertical),
// or (automatic) those where they need clearly fewer lanes than the horizontal ones
// (below 0.8 times): the horizontal lanes' turns follow the boundary, which is cheap.
inline std::vector<Spaced_lanes> choose_vertical_lanes(const Cell_lane_planner& planner, const Cell_decomposition& D,
                                                       const std::vector<Cell_lanes>& horizontal, bool all) {
  std::vector<Spaced_lanes> vertical(D.cells.size());
  for (std::size_t ci = 0; ci < D.cells.size(); ++ci) {
    if (D.cells[ci].kind != Cell_kind::strip) continue;
    Spaced_lanes v = planner.vertical_lanes(int(ci));
    if (all || double(v.lanes.size()) < 0.8 * double(horizontal[ci].spaced_lanes)) vertical[ci] = std::move(v);
  }
  return vertical;
}
} // namespace internal

/// \brief Plans one continuous coverage path (or `robots` paths) on a decomposed surface.
///
/// With `Lane_direction::automatic` each strip takes vertical lanes where they need
/// clearly fewer lanes (below 0.8 times the horizontal count); the result is kept only
/// if the whole path is then shorter (or, `Path_objective::turns`, has fewer turns)
/// than with horizontal lanes everywhere, so where a strip prefers vertical lanes the
/// path is assembled twice. `Coverage_plan::lane_direction` says which won.
template <class TriangleMesh>
Coverage_plan plan_coverage_path(const Surface_decomposition<TriangleMesh>& S, const Coverage_options& opt) {
  using namespace internal;
  check_coverage_options(opt);
  auto clock = std::chrono::steady_clock::now();
  std::vector<std::pair<std::string, double>> timings;
  const Mesh_arrays& A = S.arrays();
  const double delta = opt.radius, c = opt.clearance < 0 ? delta : opt.clearance;
  const std::array<double, 6> box = bounding_box(A);
  const double diag = (Vec3(box[3], box[4], box[5]) - Vec3(box[0], box[1], box[2])).norm();
  if (delta > 0.5 * diag) throw invalid_argument("the tool radius is larger than the domain");
  const bool planar = S.topology.planar;
  if (!opt.islands.empty() && !planar)
    throw invalid_argument("islands are planar polygons: they apply to planar domains only");
  // Lanes are traced on the decomposed mesh; the path runs in the free space, which is
  // that mesh without its islands (the same mesh when there are none).
  Path_space space(S.mesh.arrays, opt.islands, opt.island_faces, c, delta);
  std::vector<std::string> mesh_warnings;
  warn_if_coarse_near_boundary(space.mesh(), space.distance(), c, delta, mesh_warnings);
  timings.emplace_back("path_space", lap(clock));

  const std::size_t nc = S.cells.cells.size();
  // the step mode reproduces the paper, whose lanes are horizontal and interlaced
  const Lane_direction direction = opt.step > 0 && opt.lane_direction == Lane_direction::automatic
                                       ? Lane_direction::horizontal : opt.lane_direction;
  const Strip_sweep sweep = opt.step > 0 && opt.strip_sweep == Strip_sweep::automatic ? Strip_sweep::interlaced
                                                                                        : opt.strip_sweep;
  const bool strips_on_tour = std::any_of(S.cells.cells.begin(), S.cells.cells.end(), [](const Cell& c) {
    return c.kind == Cell_kind::strip && (c.zeros.size() == 1 || c.zeros.size() == 2);
  });
  auto better = [&](const Coverage_plan& a, const Coverage_plan& b) { return better_plan(a, b, opt); };
  // The lanes are planned once, for strips swept once when that may be kept: the
  // interlaced layout is the same lanes, alternately in the two crossings, without
  // the sub-strips and the run orders (interlaced_layout).
  const bool plan_once = strips_on_tour && sweep != Strip_sweep::interlaced;
  Coverage_options o = opt;
  o.strip_sweep = plan_once ? Strip_sweep::once : Strip_sweep::interlaced;
  const Cell_lane_options lane_options = cell_lane_options(o, planar);
  const Cell_lane_planner planner(S, space.free_space(), space.distance(), lane_options, box);
  std::vector<std::size_t> every_cell(nc);
  for (std::size_t ci = 0; ci < nc; ++ci) every_cell[ci] = ci;
  std::vector<Cell_lanes> horizontal(nc);
  std::vector<Spaced_lanes> vertical;
  std::vector<std::size_t> vertical_cells;
  if (direction != Lane_direction::vertical) {
    plan_cells(planner, {}, every_cell, o, horizontal, 0, nc);
    if (lane_options.reorder_runs) order_runs_as_driven(space, planar, lane_options, every_cell, horizontal);
  }
  if (direction != Lane_direction::horizontal) {
    vertical = choose_vertical_lanes(planner, S.cells, horizontal, direction == Lane_direction::vertical);
    for (std::size_t ci = 0; ci < nc; ++ci)
      if (!vertical[ci].lanes.empty() || direction == Lane_direction::vertical) vertical_cells.push_back(ci);
  }
  std::vector<Cell_lanes> mixed;
  if (!vertical_cells.empty()) {
    mixed = horizontal; // the cells that keep horizontal lanes
    const std::size_t done = direction == Lane_direction::vertical ? 0 : nc;
    plan_cells(planner, vertical, vertical_cells, o, mixed, done, done + vertical_cells.size());
    if (lane_options.reorder_runs) order_runs_as_driven(space, planar, lane_options, vertical_cells, mixed);
  }
  timings.emplace_back("lanes", lap(clock));

  // the path with horizontal lanes, or the mixed ones where they win (or all vertical)
  auto assemble_best = [&](const std::vector<Cell_lanes>& h, const std::vector<Cell_lanes>& m, const char* sweep_name) {
    Coverage_plan plan;
    if (direction == Lane_direction::vertical) {
      plan = assemble_plan(S, space, lane_options, m, o);
    } else {
      plan = assemble_plan(S, space, lane_options, h, o);
      if (direction == Lane_direction::automatic && !vertical_cells.empty()) {
        Coverage_plan M = assemble_plan(S, space, lane_options, m, o);
        if (better(M, plan)) plan = std::move(M);
      }
    }
    plan.strip_sweep = strips_on_tour ? sweep_name : "none";
    return plan;
  };
  Coverage_plan plan;
  if (!plan_once) {
    plan = assemble_best(horizontal, mixed, "interlaced");
  } else {
    plan = assemble_best(horizontal, mixed, "once");
    if (sweep == Strip_sweep::automatic) {
      Coverage_plan interlaced = assemble_best(interlaced_layout(S.cells, horizontal),
                                               interlaced_layout(S.cells, mixed), "interlaced");
      if (better(interlaced, plan)) plan = std::move(interlaced);
    }
  }
  plan.warnings.insert(plan.warnings.begin(), mesh_warnings.begin(), mesh_warnings.end());
  timings.emplace_back("assembly", lap(clock));
  plan.timings = std::move(timings);
  return plan;
}

} // namespace CGAL_QD

#endif // CGAL_QD_COVERAGE_PATH_H
