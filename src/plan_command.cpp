// `cgal_qd plan` with the quadratic-differential method: decomposition, lanes, tour,
// one continuous path; writes the path, a picture and a JSON report.
#include "analysis_report.h"
#include "commands.h"
#include "progress_line.h"

#include <CGAL_QD/coverage_measures.h>
#include <CGAL_QD/coverage_path.h>
#include <CGAL_QD/decompose_surface.h>
#include <CGAL_QD/flat_differential.h>
#include <CGAL_QD/islands.h>
#include <CGAL_QD/mesh_islands.h>
#include <CGAL_QD/internal/parallel_for.h>
#include <CGAL_QD/path_io.h>
#include <CGAL_QD/plan_svg.h>
#include <CGAL_QD/remesh_for_tool.h>
#include <CGAL_QD/report_json.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <memory>
#include <vector>
#include <optional>
#include <cmath>
#include <limits>
#include <iostream>

namespace cgal_qd_cli {

Plan_outputs reserve_plan_outputs(Output_files& outputs, const std::string& input, const std::string& out_path,
                                  const std::string& svg, const std::string& report_file) {
  check_path_output_format(out_path, "-o");
  outputs.add_input(input);
  Plan_outputs tmp;
  tmp.path = outputs.add(out_path, "-o");
  tmp.svg = outputs.add(svg, "--svg");
  tmp.report = outputs.add(report_file, "--report");
  return tmp;
}

namespace {

// One decomposition and plan of the domain with one choice of islands, in the
// computation's units. Not movable: the decomposition refers to `filled`.
struct Island_run {
  double island_size = 0; ///< in input units
  CGAL_QD::Island_split polygon_islands;  ///< polygon domains: the split
  std::vector<std::size_t> island_faces;  ///< mesh domains: the faces of `filled` that fill the islands
  std::vector<std::size_t> island_hole;   ///< per island: its index among the holes
  std::vector<double> island_diameter;    ///< per island, in input units
  std::vector<int> disk_corners; ///< a disk's rectangle corners (empty: chosen by the decomposition)
  /// the flat candidate's rectangle corners (input units, then the computation's): the disk's corners
  std::vector<std::array<double, 3>> disk_corner_points;
  std::vector<double> disk_corner_excess; ///< a disk's candidate corner sets: their lane excess
  int disk_corner_set = -1;               ///< which of them this run used
  /// The flat candidate (polygon domains): the decomposition runs on a rectangle round
  /// the domain whose sides follow this sweep direction (degrees), the domain's
  /// outside and its holes being islands; NaN for the other runs.
  double flat_sweep_deg = std::numeric_limits<double>::quiet_NaN();
  std::string flat_from; ///< why that direction: "estimate", "perpendicular" (of the best) or "given"
  /// Closed surfaces of genus >= 1: the harmonic basis form of the Strebel differential
  /// (Quadratic_differential_options::strebel_form); -1 for the other surfaces.
  int strebel_form = -1;
  /// Or, when not empty, the combination of basis forms that builds it
  /// (Quadratic_differential_options::strebel_combination; `strebel_form` is then its
  /// first form).
  std::vector<int> strebel_combination;
  double lane_excess = 0; ///< its decomposition's CGAL_QD::cell_lane_excess
  /// A harmonic split beside flat runs: planned only if its lane excess is at most
  /// CGAL_QD::harmonic_candidate_excess_limit (a disk's other corners, variants of a
  /// split kept, are not held to it)
  bool excess_decides = false;
  bool excess_too_high = false; ///< decomposed, not planned
  /// Screened: `filled` is a coarse mesh (screening_input_options) that decides the
  /// lane excess first; `fine_mesh` makes the run's own mesh when the excess passes.
  bool screening = false;
  std::function<CGAL_QD::Surface_mesh()> fine_mesh; ///< (normalized once planned); empty: the domain's own mesh
  CGAL_QD::Surface_mesh filled; ///< the domain with the islands meshed through or filled (unused without islands)
  std::optional<CGAL_QD::Surface_decomposition<CGAL_QD::Surface_mesh>> S;
  CGAL_QD::Coverage_options options; ///< in the computation's units, with the islands
  CGAL_QD::Coverage_plan plan;
  CGAL_QD::Coverage_measures measures;
  /// Points of the domain's mesh a disk inside the domain reaches but the path misses
  /// (check_point_coverage), when there are several runs to choose from.
  std::size_t missed_points = 0;
  double point_coverage = 1; ///< the fraction of the reachable points of the domain's mesh covered
  std::optional<CGAL_QD::Point_coverage> point_check; ///< the check behind both (kept for --check)
  bool measured = false;     ///< `measures` taken (the kept run only)
  double decompose_seconds = 0, plan_seconds = 0, measure_seconds = 0;

  Island_run() = default;
  Island_run(const Island_run&) = delete;
  Island_run& operator=(const Island_run&) = delete;
  bool has_islands() const { return !island_hole.empty(); }
  bool flat() const { return !std::isnan(flat_sweep_deg); }
  const CGAL_QD::Surface_mesh& decomposed(const CGAL_QD::Surface_mesh& domain) const {
    return has_islands() || flat() || screening ? filled : domain;
  }
};

// The island sizes to plan with, in input units, for a domain with holes
// `hole_diameters` across: the user's, or those of automatic_island_sizes
// (infinity: every hole an island).
std::vector<double> island_sizes(double outer_diameter, const std::vector<double>& hole_diameters,
                                 const Input_options& in_opt, double largest_fraction = 1) {
  if (hole_diameters.empty() || in_opt.island_size == 0) return {0};
  if (in_opt.island_size < 0)
    return CGAL_QD::automatic_island_sizes(outer_diameter, hole_diameters, largest_fraction);
  if (std::isinf(in_opt.island_size)) return {CGAL_QD::every_hole_island_size(hole_diameters)};
  return {in_opt.island_size};
}

// Whether run a is the better plan: fewer missed points first, then coverage of the
// reachable points (more than half a point apart), then the objective
// (CGAL_QD::better_plan).
bool better_run(const Island_run& a, const Island_run& b) {
  if (a.missed_points != b.missed_points) return a.missed_points < b.missed_points;
  if (std::abs(a.point_coverage - b.point_coverage) > 0.005) return a.point_coverage > b.point_coverage;
  return CGAL_QD::better_plan(a.plan, b.plan, a.options);
}

std::string islands_label(const Island_run& r, std::size_t holes) {
  return std::to_string(r.island_hole.size()) + " of " + std::to_string(holes) + " holes as islands";
}

// A mesh's runs (after its remeshing): one per island size, each with its holes of
// that size filled (mesh_islands.h); holes over half the outer loop's diameter are
// the ends of tubes, never filled unasked. Returns the seconds the filling took.
double add_mesh_island_runs(const CGAL_QD::Surface_mesh& mesh, const Normalization& n, const Input_options& in_opt,
                            Progress_line& progress, std::vector<std::unique_ptr<Island_run>>& runs,
                            std::size_t& holes) {
  CGAL_QD::Mesh_loop_diameters D = CGAL_QD::mesh_loop_diameters(mesh);
  D.outer = n.to_input(D.outer);
  for (double& x : D.holes) x = n.to_input(x);
  holes = D.holes.size();
  double seconds = 0;
  for (double size : island_sizes(D.outer, D.holes, in_opt, 0.5)) {
    runs.push_back(std::make_unique<Island_run>());
    Island_run& r = *runs.back();
    r.island_size = size;
    if (!(size > 0)) continue;
    progress.stage("filling the holes at most " + std::to_string(size) + " across");
    const auto f0 = std::chrono::steady_clock::now();
    CGAL_QD::Mesh_island_fill fill = CGAL_QD::fill_mesh_islands(mesh, n.to_internal(size));
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - f0).count();
    r.filled = std::move(fill.filled);
    r.island_faces = std::move(fill.island_faces);
    r.island_hole = fill.island_hole;
    for (double x : fill.island_diameter) r.island_diameter.push_back(n.to_input(x));
  }
  return seconds;
}

// The harmonic basis forms of a closed surface of genus g >= 1, 2g (0 for the other
// surfaces); checks --strebel-form against them (before any remeshing, which keeps
// the topology).
int strebel_forms(const CGAL_QD::Surface_mesh& mesh, const Input_options& in_opt) {
  const auto T = CGAL_QD::compute_topology(mesh);
  const bool strebel = T.surface_class == CGAL_QD::Surface_class::closed_genus_one ||
                       T.surface_class == CGAL_QD::Surface_class::closed_higher_genus;
  if (!strebel && in_opt.strebel_form >= 0)
    throw CGAL_QD::invalid_argument(std::string("--strebel-form is for closed surfaces of genus >= 1; this one is ") +
                                    CGAL_QD::to_string(T.surface_class));
  const int forms = strebel ? int(2 * T.genus) : 0;
  if (strebel && in_opt.strebel_form >= forms)
    throw CGAL_QD::invalid_argument("--strebel-form " + std::to_string(in_opt.strebel_form) + ": a surface of genus " +
                                    std::to_string(T.genus) + " has the harmonic basis forms 0 .. " +
                                    std::to_string(forms - 1));
  return forms;
}

// A closed surface of genus g >= 1 (which has no holes, so one run): that run once per
// harmonic basis form of the Strebel differential, or with the form asked for. The
// forms' lanes differ by much: on a torus of revolution one form's leaves are the
// meridians, crowded on the inside, the other's the parallels, even along each
// (torus.obj: 1.50 and 1.33 x the lower bound).
void add_strebel_form_runs(int forms, const Input_options& in_opt, std::vector<std::unique_ptr<Island_run>>& runs) {
  if (forms == 0) return;
  runs.front()->strebel_form = std::max(0, in_opt.strebel_form);
  for (int k = 1; in_opt.strebel_form < 0 && k < forms; ++k) {
    runs.push_back(std::make_unique<Island_run>());
    runs.back()->island_size = runs.front()->island_size;
    runs.back()->strebel_form = k;
  }
}

// A Strebel run's form: "harmonic form 3" or "omega_0 - omega_3".
std::string strebel_name(const Island_run& r) {
  return r.strebel_combination.empty() ? "harmonic form " + std::to_string(r.strebel_form)
                                       : CGAL_QD::strebel_combination_name(r.strebel_combination);
}

std::string run_label(const Island_run& r, std::size_t holes) {
  if (r.flat()) return "flat, sweep " + std::to_string(r.flat_sweep_deg) + " deg";
  if (r.strebel_form >= 0) return "Strebel differential of " + strebel_name(r);
  return islands_label(r, holes) + (r.disk_corners.empty() ? std::string() : ", other disk corners");
}

// How many candidate runs `budget` affords (Input_options::candidate_budget): each
// costs about A / (2 R^2), its path's lower bound in tool radii, as the lanes, the
// tour and the measures grow with the path. At least one.
double candidate_work(double area, double radius) { return area / (2 * radius * radius); }
std::size_t affordable_runs(double work, double budget) {
  if (!(work > 0) || !(budget / work < 1e6)) return 1000000;
  return std::max<std::size_t>(1, std::size_t(budget / work));
}

// Keeps `affordable` of the runs, noting what the others were: first the island split
// with the most islands and the best-estimated flat direction (on a field each of
// them wins somewhere: the harmonic foliation where the outline curves, the flat one
// where it is straight), then the others in their order; the kept ones keep theirs.
// (A closed surface's Strebel forms are ranked by their decompositions first:
// keep_promising_strebel_forms keeps the best affordable ones.)
void keep_affordable_runs(std::vector<std::unique_ptr<Island_run>>& runs, std::size_t affordable, std::size_t holes,
                          std::vector<std::string>& skipped) {
  if (runs.size() <= affordable || runs.front()->strebel_form >= 0) return;
  std::vector<std::size_t> priority;
  std::size_t splits = 0;
  while (splits < runs.size() && !runs[splits]->flat()) ++splits;
  if (splits > 0) priority.push_back(splits - 1);
  if (splits < runs.size()) priority.push_back(splits);
  for (std::size_t k = 0; k < runs.size(); ++k)
    if (std::find(priority.begin(), priority.end(), k) == priority.end()) priority.push_back(k);
  std::vector<char> keep(runs.size(), 0);
  for (std::size_t k = 0; k < affordable; ++k) keep[priority[k]] = 1;
  std::vector<std::unique_ptr<Island_run>> kept;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (keep[k]) kept.push_back(std::move(runs[k]));
    else skipped.push_back(run_label(*runs[k], holes));
  }
  runs = std::move(kept);
}

// The meshing of a harmonic run's screening mesh: six times coarser than the run's
// own (a 36th of the faces). The lane excess on it came out up to 14 % lower than on
// the run's own mesh (the fields of scripts/field-comparison, f10_lobes 1.30 and 1.12;
// ee_field_103 1.112 and 1.059, nl_field_188 2.25 and 2.00) and at most 2 % higher
// (f01_L 3.99 and 4.07; the donut's disk 1.000 on both). So only a run within about
// 2 % of the limit can be screened out wrongly, where the two foliations' paths are
// about even anyway (the donut's disk won by 0.2 %, splits at 1.12 lost by 3 %); a run
// it lets through is decided again on its own mesh.
Input_options screening_input_options(const Input_options& in_opt) {
  constexpr double coarser = 6;
  Input_options o = in_opt;
  o.tool_radius *= coarser;
  o.max_edge *= coarser;
  o.target_faces = std::max<std::size_t>(500, std::size_t(double(in_opt.target_faces) / (coarser * coarser)));
  return o;
}

// Makes `r`, a flat candidate with its sweep direction set (CGAL_QD/flat_differential.h),
// ready to plan: the domain meshed inside a rectangle whose sides follow that
// direction, 2 radii beyond the outer ring, whose corners are the disk's; the faces
// outside the domain are islands. In input units.
void mesh_flat_run(const CGAL_QD::Polygon_domain& poly, double radius, const Input_options& in_opt,
                   const std::string& input, Island_run& r) {
  const CGAL_QD::Flat_enclosure E = CGAL_QD::flat_enclosure(poly, r.flat_sweep_deg, 2 * radius);
  if (!poly.holes.empty()) r.island_size = CGAL_QD::every_hole_island_size(poly);
  r.filled = mesh_polygon_input(E.rectangle, in_opt, input, E.rings, &poly);
  r.island_faces = CGAL_QD::faces_outside_domain(r.filled, poly);
  for (const CGAL_QD::Point_2& p : E.rectangle.outer) r.disk_corner_points.push_back({p.x(), p.y(), 0});
  for (std::size_t k = 0; k < poly.holes.size(); ++k) {
    r.island_hole.push_back(k);
    r.island_diameter.push_back(CGAL_QD::ring_diameter(poly.holes[k]));
  }
}

// The same islands with the disk corners of the decomposition's candidate `set`.
std::unique_ptr<Island_run> with_disk_corners(const Island_run& r, std::size_t set) {
  const CGAL_QD::Harmonic_one_forms& H = r.S->harmonic;
  auto alt = std::make_unique<Island_run>();
  alt->island_size = r.island_size;
  alt->polygon_islands = r.polygon_islands;
  alt->island_faces = r.island_faces;
  alt->island_hole = r.island_hole;
  alt->island_diameter = r.island_diameter;
  alt->disk_corners.assign(H.disk_corner_sets[set].begin(), H.disk_corner_sets[set].end());
  alt->disk_corner_excess = r.disk_corner_excess;
  alt->disk_corner_set = int(set);
  alt->filled = r.filled;
  alt->options = r.options;
  return alt;
}

// The point check behind the choice between runs: how many reachable points of the
// domain's mesh the run's path misses, and the covered fraction of them.
void check_points_of_run(const CGAL_QD::Surface_mesh& domain, Island_run& r) {
  auto c0 = std::chrono::steady_clock::now();
  const CGAL_QD::Point_coverage& pc =
      r.point_check.emplace(CGAL_QD::check_point_coverage(domain, r.plan.path, r.options.radius));
  r.missed_points = pc.uncovered_reachable;
  const std::size_t reachable = pc.points - pc.unreachable;
  r.point_coverage = reachable > 0 ? double(pc.covered) / double(reachable) : 1.0;
  r.measure_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
}

// Decomposes `r` (its islands, disk corners and Strebel form), reporting the stages to
// `stages` (when set).
void decompose_run(const CGAL_QD::Surface_mesh& domain, Island_run& r,
                   const std::function<void(const std::string&)>& stages) {
  CGAL_QD::Decomposition_options dopt;
  dopt.forms.disk_corners = r.disk_corners;
  dopt.forms.disk_corner_points = r.disk_corner_points;
  dopt.phi.strebel_form = std::max(0, r.strebel_form);
  dopt.phi.strebel_combination = r.strebel_combination;
  dopt.progress = stages;
  auto c0 = std::chrono::steady_clock::now();
  r.S.emplace(CGAL_QD::decompose_surface(r.decomposed(domain), dopt));
  if (r.disk_corners.empty()) {
    r.disk_corner_excess = r.S->harmonic.disk_corner_spreads;
    r.disk_corner_set = CGAL_QD::chosen_disk_corner_set(r.S->harmonic);
  }
  r.lane_excess = CGAL_QD::cell_lane_excess(r.S->arrays(), r.S->coordinates, r.S->cells);
  r.decompose_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
}

// The Strebel runs of the sums and differences omega_i +- omega_j of the `best` basis
// forms of runs (sorted by lane excess), undecomposed. Their periods are integers too,
// so their leaves close; their lanes wind across both forms' cycles, and can be more
// even than either's (eight.off: omega_0 - omega_3 has excess 1.53 and a path 1.71 x
// the lower bound, against 2.12 / 1.83 and 2.20 / 1.81 for the two forms).
std::vector<std::unique_ptr<Island_run>> strebel_pair_runs(const std::vector<std::unique_ptr<Island_run>>& runs,
                                                          int forms, std::size_t best) {
  std::vector<std::unique_ptr<Island_run>> pairs;
  const std::size_t n = std::min(best, runs.size());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const int a = std::min(runs[i]->strebel_form, runs[j]->strebel_form);
      const int b = std::max(runs[i]->strebel_form, runs[j]->strebel_form);
      for (int sign : {1, -1}) {
        auto r = std::make_unique<Island_run>();
        r->island_size = runs[i]->island_size;
        r->strebel_form = a;
        r->strebel_combination.assign(std::size_t(forms), 0);
        r->strebel_combination[std::size_t(a)] = 1;
        r->strebel_combination[std::size_t(b)] = sign;
        r->options = runs[i]->options;
        pairs.push_back(std::move(r));
      }
    }
  return pairs;
}

// At most this many Strebel runs are planned (a plan costs several decompositions):
// on the genus-4 pillow five of its fourteen candidates are within 10 % of the least
// excess, and the path kept is the fourth's.
constexpr std::size_t max_strebel_runs_planned = 4;

// A closed surface's Strebel forms, when there are several to choose from: each is
// decomposed (the cheap part of a run), then the sums and differences of the three
// best (strebel_pair_runs) are, and in order of lane excess those within 10 % of the
// least are kept to be planned, at most `affordable` of them and
// max_strebel_runs_planned; the others are noted in `skipped`. (eight.off: the four forms' paths are 30.9, 60.3, 41.0 and 30.5 long,
// their excess 2.12, 28.7, 24.3 and 2.20; omega_0 - omega_3's 26.6 and 1.53.)
void keep_promising_strebel_forms(const CGAL_QD::Surface_mesh& domain, const CGAL_QD::Coverage_options& opt,
                                  std::size_t holes, std::size_t affordable, Progress_line& progress,
                                  std::vector<std::unique_ptr<Island_run>>& runs, std::vector<std::string>& skipped) {
  if (runs.size() < 2 || runs.front()->strebel_form < 0) return;
  const int forms = int(runs.size());
  auto by_excess = [](const auto& a, const auto& b) { return a->lane_excess < b->lane_excess; };
  progress.stage("decomposing with each of " + std::to_string(runs.size()) + " Strebel forms");
  CGAL_QD::internal::parallel_for(runs.size(), opt.threads, [&](std::size_t k) { decompose_run(domain, *runs[k], {}); });
  std::stable_sort(runs.begin(), runs.end(), by_excess);
  std::vector<std::unique_ptr<Island_run>> pairs = strebel_pair_runs(runs, forms, 3);
  progress.stage("decomposing with " + std::to_string(pairs.size()) + " sums and differences of the best forms");
  CGAL_QD::internal::parallel_for(pairs.size(), opt.threads, [&](std::size_t k) { decompose_run(domain, *pairs[k], {}); });
  for (auto& r : pairs) runs.push_back(std::move(r));
  std::stable_sort(runs.begin(), runs.end(), by_excess);
  const double least = runs.front()->lane_excess;
  std::vector<std::unique_ptr<Island_run>> kept;
  for (auto& r : runs) {
    const bool close = r->lane_excess <= least * 1.1;
    if (close && kept.size() < std::min(affordable, max_strebel_runs_planned)) kept.push_back(std::move(r));
    else skipped.push_back(run_label(*r, holes) + " (lane excess " + std::to_string(r->lane_excess) + ", least " +
                           std::to_string(least) + (close ? "; over the candidate budget)" : ")"));
  }
  runs = std::move(kept);
}

// Decomposes and plans runs[first ...], side by side (a core each) when there are
// several: the plans do not depend on the threads. A run whose lane excess decides
// (Island_run::excess_decides) and is above CGAL_QD::harmonic_candidate_excess_limit
// is only decomposed: it is marked `excess_too_high`, not planned.
void decompose_and_plan(const CGAL_QD::Surface_mesh& domain, const CGAL_QD::Coverage_options& opt,
                        std::size_t holes, Progress_line& progress, std::vector<std::unique_ptr<Island_run>>& runs,
                        std::size_t first) {
  const std::size_t count = runs.size() - first;
  const bool side_by_side = count > 1 && CGAL_QD::internal::thread_count(opt.threads) > 1;
  if (side_by_side)
    progress.stage("planning " + std::to_string(count) +
                   (first > 0                       ? " other rectangle corner sets of the disk"
                    : runs[0]->strebel_form >= 0 ? " Strebel forms"
                                                 : " candidates (choices of islands, flat directions)") + ", side by side");
  auto which = [&](const Island_run& r) { return runs.size() > 1 ? " (" + run_label(r, holes) + ")" : std::string(); };
  CGAL_QD::internal::parallel_for(count, side_by_side ? opt.threads : 1, [&](std::size_t k) {
    Island_run& r = *runs[first + k];
    r.options.threads = side_by_side ? 1 : opt.threads;
    std::function<void(const std::string&)> stages;
    if (!side_by_side) {
      stages = [&progress, w = which(r)](const std::string& stage) { progress.stage(stage + w); };
      r.options.progress = [&progress](std::size_t done, std::size_t cells, std::size_t lanes) {
        progress.cells(done, cells, lanes);
      };
    }
    auto excess_too_high = [&] { return r.excess_decides && r.lane_excess > CGAL_QD::harmonic_candidate_excess_limit; };
    if (!r.S) decompose_run(domain, r, stages);
    if (r.screening && !excess_too_high()) { // (the run's own mesh and decomposition decide again)
      r.S.reset();
      r.filled = r.fine_mesh ? r.fine_mesh() : CGAL_QD::Surface_mesh();
      r.screening = false;
      decompose_run(domain, r, stages);
    }
    if (excess_too_high()) {
      r.excess_too_high = true;
      return;
    }
    if (!side_by_side) progress.stage("lanes and tour" + which(r));
    auto c1 = std::chrono::steady_clock::now();
    r.plan = CGAL_QD::plan_coverage_path(*r.S, r.options);
    r.plan_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - c1).count();
  });
}

// Notes in `skipped` the runs that decompose_and_plan decomposed but did not plan, and
// drops them.
void drop_runs_whose_excess_is_too_high(std::size_t holes, std::vector<std::unique_ptr<Island_run>>& runs,
                                        std::vector<std::string>& skipped) {
  std::vector<std::unique_ptr<Island_run>> planned;
  for (auto& r : runs) {
    if (!r->excess_too_high) planned.push_back(std::move(r));
    else skipped.push_back(run_label(*r, holes) + " (lane excess " + std::to_string(r->lane_excess) + " > " +
                           std::to_string(CGAL_QD::harmonic_candidate_excess_limit) +
                           (r->screening ? " on a coarse mesh" : "") +
                           ": its leaves fan out, the flat runs' lanes are straight)");
  }
  runs = std::move(planned);
}

// Decomposes, plans and measures every run, in the computation's units: first the
// island splits; then, for a split that is a disk, its other rectangle corners whose
// lane excess is within 10 % of the chosen ones' (CGAL_QD::close_disk_corner_sets:
// the excess only estimates the path), while there are fewer than `affordable` runs
// (the others are noted in `skipped`). Only the runs without islands read the
// domain's mesh while planning; the measures, which all read it, come after.
std::size_t plan_island_runs(const CGAL_QD::Surface_mesh& domain, bool polygon, const Normalization& n,
                      const CGAL_QD::Coverage_options& opt, bool lane_margin_given,
                      const CGAL_QD::Measure_options& measure_options,
                      std::size_t holes, std::size_t affordable, Progress_line& progress,
                      std::vector<std::unique_ptr<Island_run>>& runs, std::vector<std::string>& skipped) {
  // the points the point check takes on the domain's mesh: its vertices and face centroids
  std::vector<CGAL_QD::Point_3> measured_points;
  for (auto v : domain.vertices()) measured_points.push_back(domain.point(v));
  for (auto f : domain.faces()) {
    double x = 0, y = 0, z = 0;
    for (auto v : CGAL::vertices_around_face(domain.halfedge(f), domain)) {
      x += domain.point(v).x() / 3; y += domain.point(v).y() / 3; z += domain.point(v).z() / 3;
    }
    measured_points.emplace_back(x, y, z);
  }
  for (auto& run : runs) {
    Island_run& r = *run;
    if ((r.has_islands() || r.flat() || r.screening) && polygon) apply_normalization(n, r.filled);
    if (r.fine_mesh)
      r.fine_mesh = [input_units = std::move(r.fine_mesh), &n] {
        CGAL_QD::Surface_mesh m = input_units();
        apply_normalization(n, m);
        return m;
      };
    for (auto& p : r.disk_corner_points) p = {n.to_internal(p[0]), n.to_internal(p[1]), n.to_internal(p[2])};
    r.options = opt;
    for (auto ring : r.polygon_islands.islands) {
      for (auto& p : ring) p = CGAL_QD::Point_2(n.to_internal(p.x()), n.to_internal(p.y()));
      r.options.islands.push_back(std::move(ring));
    }
    r.options.island_faces = r.island_faces;
    if (r.has_islands() || r.flat()) r.options.check_points = measured_points; // the measures' mesh is not the decomposed one
    r.options.radius = n.to_internal(opt.radius);
    if (opt.clearance >= 0) r.options.clearance = n.to_internal(opt.clearance);
    r.options.step = n.to_internal(opt.step);
    // (straight lanes: their gaps are exact, see flat_lane_margin)
    if (r.flat() && !lane_margin_given) r.options.margin = CGAL_QD::flat_lane_margin;
  }
  keep_promising_strebel_forms(domain, opt, holes, affordable, progress, runs, skipped);
  decompose_and_plan(domain, opt, holes, progress, runs, 0);
  drop_runs_whose_excess_is_too_high(holes, runs, skipped);
  const std::size_t splits = runs.size();
  for (std::size_t k = 0; k < splits; ++k)
    if (!runs[k]->flat())
      for (std::size_t set : CGAL_QD::close_disk_corner_sets(runs[k]->S->harmonic, 0.1)) {
        if (runs.size() < affordable) runs.push_back(with_disk_corners(*runs[k], set));
        else skipped.push_back(islands_label(*runs[k], holes) + ", other disk corners (set " + std::to_string(set) + ")");
      }
  if (runs.size() > splits) decompose_and_plan(domain, opt, holes, progress, runs, splits);
  // The choice (when there are several): the point check of every run, a fraction
  // of the sampled measures' cost; the sampled coverage's error would also hide the
  // few missed points near the boundary that decide between two plans.
  std::size_t kept = 0;
  if (runs.size() > 1) {
    progress.stage("checking the points of " + std::to_string(runs.size()) + " plans");
    CGAL_QD::internal::parallel_for(runs.size(), opt.threads, [&](std::size_t k) { check_points_of_run(domain, *runs[k]); });
    for (std::size_t k = 1; k < runs.size(); ++k)
      if (better_run(*runs[k], *runs[kept])) kept = k;
  }
  Island_run& r = *runs[kept];
  progress.stage("measuring the path");
  auto c2 = std::chrono::steady_clock::now();
  r.measures = CGAL_QD::measure_coverage(domain, r.plan.path, r.options.radius, measure_options);
  r.measured = true;
  r.measure_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - c2).count();
  return kept;
}

} // namespace

int run_plan_qd(const std::string& input, const Input_options& in_opt, const CGAL_QD::Coverage_options& opt,
                const std::string& out_path, const std::string& svg, const std::string& report_file, bool check,
                bool quiet) {
  // everything that can be checked before the (possibly long) computation
  check_radius(opt.radius);
  if (!std::isfinite(opt.clearance))
    throw CGAL_QD::invalid_argument("--clearance must be a finite number (negative: the tool radius)");
  if (!std::isfinite(opt.step) || opt.step < 0)
    throw CGAL_QD::invalid_argument("--step must be a positive finite number (0: guaranteed-coverage spacing)");
  Output_files outputs;
  const Plan_outputs tmp = reserve_plan_outputs(outputs, input, out_path, svg, report_file);
  auto t0 = std::chrono::steady_clock::now();
  Loaded_domain d = load_domain(input, in_opt, false);
  if (d.polygon && in_opt.strebel_form >= 0)
    throw CGAL_QD::invalid_argument("--strebel-form is for closed surfaces of genus >= 1, not polygon domains");
  const int forms = d.polygon ? 0 : strebel_forms(d.mesh, in_opt);
  // Holes that are islands: the decomposition runs on the domain with them meshed
  // through (polygons) or filled (meshes), the path goes round them, the measures are
  // taken on the domain. With no size given, each split of automatic_island_sizes is
  // planned and the better kept.
  std::vector<std::unique_ptr<Island_run>> runs;
  std::size_t holes = 0;
  double work_each = 0;       // a candidate run's work (candidate_work)
  std::size_t affordable = 1; // the candidate runs the budget affords
  std::vector<std::string> skipped_runs;
  if (d.polygon) {
    holes = d.polygon->holes.size();
    for (double size : island_sizes(CGAL_QD::outer_diameter(*d.polygon), CGAL_QD::hole_diameters(*d.polygon), in_opt)) {
      runs.push_back(std::make_unique<Island_run>());
      Island_run& r = *runs.back();
      r.island_size = size;
      if (size > 0) r.polygon_islands = CGAL_QD::split_islands(*d.polygon, size);
      r.island_hole = r.polygon_islands.island_hole;
      r.island_diameter = r.polygon_islands.island_diameter;
    }
    // the flat differential's runs (meshed here too, one per core with the others)
    std::vector<double> flat_angles;
    std::size_t estimated = 0;
    if (in_opt.foliation != "harmonic" && in_opt.flat_sweep_deg) {
      flat_angles = {*in_opt.flat_sweep_deg};
    } else if (in_opt.foliation != "harmonic") { // (estimated at the computation's scale)
      const Normalization pn = normalization_for(*d.polygon, input);
      CGAL_QD::Polygon_domain scaled = *d.polygon;
      apply_normalization(pn, scaled);
      flat_angles = CGAL_QD::flat_sweep_angles(scaled, pn.to_internal(opt.radius),
                                               opt.clearance < 0 ? -1.0 : pn.to_internal(opt.clearance),
                                               in_opt.flat_directions > 0 ? in_opt.flat_directions : 2);
      // By default also the best one's perpendicular, lanes along instead of across:
      // the estimate (the boustrophedon's lanes and turns) ranks them within a few
      // per cent of each other, while the plans differ by more (four-hole domain: the
      // two best 336.5 and 343.4, the perpendicular of the best 327.8). On two cores
      // the fourth run takes the core the third leaves idle.
      estimated = flat_angles.size();
      if (in_opt.flat_directions == 0 && !flat_angles.empty()) {
        const double across = std::fmod(flat_angles.front() + 90.0, 180.0);
        bool apart = true;
        for (double a : flat_angles) apart = apart && CGAL_QD::internal::bcd_angle_gap(a, across) >= 5.0;
        if (apart) flat_angles.push_back(across);
      }
    }
    if (in_opt.foliation == "flat") runs.clear();
    for (std::size_t k = 0; k < flat_angles.size(); ++k) {
      runs.push_back(std::make_unique<Island_run>());
      runs.back()->flat_sweep_deg = flat_angles[k];
      runs.back()->flat_from = in_opt.flat_sweep_deg ? "given" : k < estimated ? "estimate" : "perpendicular";
    }
    work_each = candidate_work(d.polygon->area(), opt.radius);
    affordable = affordable_runs(work_each, in_opt.candidate_budget);
    keep_affordable_runs(runs, affordable, holes, skipped_runs);
    // Beside flat runs, the harmonic ones are screened on a coarse mesh first (their
    // lane excess, CGAL_QD::harmonic_candidate_excess_limit): on fields every one of
    // them loses, and most of their meshing and decomposition is saved.
    bool flat_runs = false;
    for (const auto& r : runs) flat_runs = flat_runs || r->flat();
    const bool screen = flat_runs && in_opt.foliation == "auto";
    const Input_options coarse = screening_input_options(in_opt);
    auto mesh_harmonic_run = [&](const Input_options& io, const Island_run& r) {
      return r.has_islands() ? mesh_polygon_input(r.polygon_islands.domain, io, input, r.polygon_islands.islands,
                                                  &*d.polygon)
                             : mesh_polygon_input(*d.polygon, io, input);
    };
    // the meshes are independent: one per core
    CGAL_QD::internal::parallel_for(runs.size() + 1, opt.threads, [&](std::size_t k) {
      if (k == 0) d.mesh = mesh_polygon_input(*d.polygon, in_opt, input);
      else if (runs[k - 1]->flat()) mesh_flat_run(*d.polygon, opt.radius, in_opt, input, *runs[k - 1]);
      else if (screen) {
        runs[k - 1]->excess_decides = runs[k - 1]->screening = true;
        runs[k - 1]->filled = mesh_harmonic_run(coarse, *runs[k - 1]);
      } else if (runs[k - 1]->has_islands())
        runs[k - 1]->filled = mesh_harmonic_run(in_opt, *runs[k - 1]);
    });
    for (auto& run : runs)
      if (run->screening && run->has_islands())
        run->fine_mesh = [mesh_harmonic_run, &in_opt, &r = *run] { return mesh_harmonic_run(in_opt, r); };
  }
  check_tool_fits(d.mesh, opt.radius, opt.clearance);
  auto t_read = std::chrono::steady_clock::now();
  // The computation runs on the domain scaled by a power of two (see Normalization);
  // each run's options hold the tool in those units, every output is scaled back.
  const Normalization n = normalization_for(d.mesh, input);
  apply_normalization(n, d.mesh);
  Progress_line progress(quiet);
  // Mesh inputs too coarse for the tool are remeshed (polygons were meshed for it).
  std::optional<CGAL_QD::Tool_remeshing> remeshing;
  const auto t_remesh = std::chrono::steady_clock::now();
  if (!d.from_polygon && in_opt.tool_radius > 0) {
    progress.stage("remeshing for the tool");
    remeshing = CGAL_QD::remesh_for_tool(d.mesh, n.to_internal(in_opt.tool_radius));
  }
  const auto t_decompose = std::chrono::steady_clock::now();
  double fill_seconds = 0;
  if (!d.polygon) {
    fill_seconds = add_mesh_island_runs(d.mesh, n, in_opt, progress, runs, holes);
    add_strebel_form_runs(forms, in_opt, runs);
    work_each = candidate_work(CGAL::Polygon_mesh_processing::area(d.mesh), n.to_internal(opt.radius));
    affordable = affordable_runs(work_each, in_opt.candidate_budget);
    keep_affordable_runs(runs, affordable, holes, skipped_runs);
  }
  CGAL_QD::Measure_options measure_options = CGAL_QD::report_measure_options(n.to_internal(opt.radius));
  measure_options.threads = opt.threads;
  const std::size_t kept =
      plan_island_runs(d.mesh, bool(d.polygon), n, opt, in_opt.lane_margin_given, measure_options, holes, affordable,
                       progress, runs, skipped_runs);
  Island_run& run = *runs[kept];
  const auto& S = *run.S;
  CGAL_QD::Coverage_plan& plan = run.plan;
  const CGAL_QD::Coverage_options& iopt = run.options;
  const CGAL_QD::Surface_mesh& decomposed = run.decomposed(d.mesh);
  // every island split's length and turns (with the decomposition's disk corners), in input units
  nlohmann::json island_candidates = nlohmann::json::array();
  auto run_summary = [&n](const Island_run& r) {
    // (the kept run's from its measures, the others' from their paths: the same counts)
    nlohmann::json s{{"length", n.to_input(r.measured ? r.measures.length : r.plan.path.length())},
                     {"turns", r.measured ? r.measures.turns : CGAL_QD::internal::path_turns(r.plan.path)},
                     {"point_coverage", r.point_coverage},
                     {"missed_points", r.missed_points},
                     {"lane_excess", r.lane_excess}};
    if (r.measured) s["coverage_rate"] = r.measures.coverage_rate;
    return s;
  };
  // (all three lists before the kept run's measures are scaled to input units)
  nlohmann::json flat_planned = nlohmann::json::array(), disk_corners_planned = nlohmann::json::array(),
                 strebel_planned = nlohmann::json::array();
  auto add_summary = [&run_summary](nlohmann::json& list, nlohmann::json entry, const Island_run& r) {
    entry.update(run_summary(r));
    list.push_back(std::move(entry));
  };
  for (const auto& r : runs) {
    if (r->flat())
      add_summary(flat_planned, {{"sweep_angle_deg", r->flat_sweep_deg}, {"from", r->flat_from}}, *r);
    else if (r->strebel_form >= 0)
      add_summary(strebel_planned,
                r->strebel_combination.empty()
                    ? nlohmann::json{{"form", r->strebel_form}, {"lane_excess", r->lane_excess}}
                    : nlohmann::json{{"combination", r->strebel_combination}, {"name", strebel_name(*r)},
                                     {"lane_excess", r->lane_excess}},
                *r);
    else if (r->island_size == run.island_size) add_summary(disk_corners_planned, {{"set", r->disk_corner_set}}, *r);
    if (r->disk_corners.empty() && !r->flat() && r->strebel_form < 0)
      add_summary(island_candidates, {{"size", r->island_size}, {"islands", r->island_hole.size()}}, *r);
  }
  CGAL_QD::Coverage_measures& M = run.measures;
  auto t3 = std::chrono::steady_clock::now();
  std::optional<CGAL_QD::Point_coverage> point_check; // (the choice's, when there was one)
  if (check && run.point_check) {
    point_check = std::move(run.point_check);
  } else if (check) {
    progress.stage("checking every vertex and face centroid");
    point_check = CGAL_QD::check_point_coverage(d.mesh, plan.path, iopt.radius);
  }
  progress.end_line();
  const double point_check_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t3).count();
  // the picture is drawn on the normalized domain: the same drawing, only its
  // coordinate system differs by the power of two
  if (!svg.empty()) {
    CGAL_QD::Plan_svg_options so;
    if (point_check) so.missed_points = point_check->missed;
    CGAL_QD::write_plan_svg(tmp.svg, S, plan, iopt.radius, so);
  }
  nlohmann::json j = analysis_json(decomposed, S);
  denormalize_report(j, n);
  denormalize_measures(M, n);
  if (point_check) denormalize_point_coverage(*point_check, n, d.polygon_projection.get());
  denormalize_path(plan.path, n);

  if (!out_path.empty()) {
    CGAL_QD::Path_write_options w;
    if (d.polygon_projection) {
      auto proj = d.polygon_projection;
      w.to_file = [proj](const CGAL_QD::Point_2& p) { return proj->inverse(p); };
    }
    CGAL_QD::write_path(tmp.path, plan.path, w);
  }
  j["input"] = input;
  if (remeshing) // (the reason's lengths are in the computation's units, see normalization)
    j["remeshing"] = {{"done", remeshing->done}, {"mean_edge_before", n.to_input(remeshing->mean_edge)},
                      {"mean_border_edge_before", n.to_input(remeshing->mean_border_edge)},
                      {"target_edge", n.to_input(remeshing->target_edge)}, {"faces_before", remeshing->faces_before},
                      {"faces_after", remeshing->faces_after}, {"why", remeshing->reason}};
  if (n.active()) j["normalization"] = {{"unit", n.unit}, {"why", "computed on the domain divided by unit; every "
                                                                  "length and area of this report is in input units"}};
  j["method"] = "quadratic_differential";
  j["radius"] = opt.radius;
  j["clearance"] = opt.clearance < 0 ? opt.radius : opt.clearance;
  j["spacing"] = plan.spacing;
  if (opt.step > 0) j["step"] = opt.step;
  else j["lane_margin"] = plan.margin;
  j["lane_direction"] = plan.lane_direction;
  j["strip_sweep"] = plan.strip_sweep;
  j["objective"] = opt.objective == CGAL_QD::Path_objective::turns ? "turns" : "length";
  if (opt.objective == CGAL_QD::Path_objective::length) j["turn_cost"] = CGAL_QD::turn_cost(opt);
  j["lane_density"] = opt.lane_density == CGAL_QD::Lane_density::need      ? "need"
                      : opt.lane_density == CGAL_QD::Lane_density::partial ? "partial"
                                                                           : "full";
  j["foliation"] = run.flat() ? "flat" : "harmonic";
  if (in_opt.foliation != "harmonic" && d.polygon) {
    j["flat"] = {{"planned", flat_planned},
                 {"why", "the flat differential e^{2i theta} dz^2: straight lanes across the sweep direction, the "
                         "domain meshed inside a rectangle along it whose faces outside the domain (and inside "
                         "every hole) are islands; directions ranked by the boustrophedon planner's estimate "
                         "(the two best, and the best one's perpendicular: `from`), "
                         "planned beside the harmonic foliation (--foliation auto) and the better path kept"}};
    if (run.flat()) j["flat"]["used"] = run.flat_sweep_deg;
  }
  if (holes > 0) {
    nlohmann::json isl = nlohmann::json::array();
    for (std::size_t k = 0; k < run.island_hole.size(); ++k)
      isl.push_back({{"hole", run.island_hole[k] + 1}, {"diameter", run.island_diameter[k]}});
    j["islands"] = {{"size", run.island_size}, {"islands", isl}, {"candidates", island_candidates},
                    {"why", std::string("holes at most `size` across are islands: the decomposition ignores them "
                                        "(") + (d.polygon ? "meshed through" : "filled") +
                                "), the path goes round them (hole numbers are 1-based, in file order for polygons, "
                                "in the order of the report's boundary loops without the outer one for meshes); "
                                "without --island-size, each of the candidates (a tenth of the outer boundary's "
                                "diameter, every hole) is planned, and so is the flat foliation (key `flat`); the "
                                "kept plan has the fewest missed points (point check), then the higher coverage "
                                "of the reachable points (by more than 0.5 %), then the better objective; only "
                                "the kept one is measured"}};
  }
  if (!run.disk_corner_excess.empty() && !run.flat()) {
    j["disk_corners"] = {{"lane_excess", run.disk_corner_excess}, {"used", run.disk_corner_set}, {"planned", disk_corners_planned},
                         {"why", "a disk's rectangle map: candidate corner sets (the enclosing rectangle's, the "
                                 "domain's two ends, the four sharpest turns, the quarter arcs) ranked by the "
                                 "lanes' excess over the area's need; those within 10 % of the least are all "
                                 "planned and the better path kept"}};
  }
  if (run.strebel_form >= 0)
    j["strebel_forms"] = {{"planned", strebel_planned},
                          {"used", run.strebel_combination.empty() ? nlohmann::json(run.strebel_form)
                                                                   : nlohmann::json(strebel_name(run))},
                          {"why", "a closed surface of genus g: the Strebel differential -zeta^2 with Re zeta = "
                                  "harmonic basis form k (integer periods) has closed leaves, which the lanes follow; "
                                  "the 2g forms' lanes differ by much in length (the leaves' spacing varies along "
                                  "them by a different factor): each is decomposed, those whose lane excess (the "
                                  "area mean of the leaves' density over the least needed, per band of leaves) is "
                                  "within 10 % of the least are planned (within --candidate-budget; the others are "
                                  "in candidates.skipped) and the better path kept; the sums and differences "
                                  "omega_i +- omega_j of the three best forms are candidates too (integer periods "
                                  "as well: `combination`, `name`); --strebel-form K plans one"}};
  {
    nlohmann::json planned = nlohmann::json::array();
    for (const auto& r : runs) planned.push_back(run_label(*r, holes));
    j["candidates"] = {{"budget", in_opt.candidate_budget}, {"work_each", work_each},
                       {"affordable", affordable}, {"planned", planned}, {"skipped", skipped_runs},
                       {"why", "the candidate plans (island splits, flat directions, other rectangle corners of a "
                               "disk, a closed surface's Strebel forms) are planned while their work, A/(2R^2) each (the path's lower bound in tool "
                               "radii), stays within the budget (--candidate-budget): the split with the most "
                               "islands and the best flat direction first, then the others in that order"}};
  }
  nlohmann::json cells = nlohmann::json::array();
  for (std::size_t i = 0; i < plan.cells.size(); ++i)
    cells.push_back({{"lanes", plan.cells[i].lanes}, {"visits", plan.cells[i].visits},
                     {"transversal_length", n.to_input(plan.cells[i].transversal_length)},
                     {"lane_direction", plan.cells[i].vertical_lanes ? "vertical" : "horizontal"},
                     {"extra_transversals", plan.cells[i].extra_transversals},
                     {"partial_lanes", plan.cells[i].partial_lanes},
                     {"sub_strips", plan.cells[i].sub_strips},
                     {"lane_length_kept", plan.cells[i].lane_length_kept}});
  j["plan_cells"] = cells;
  j["tour"] = nlohmann::json::array();
  for (const auto& s : plan.tour) j["tour"].push_back({{"cell", s.cell}, {"from_zero", s.from}, {"to_zero", s.to}, {"pass", s.pass}});
  j["path"] = {{"length", M.length}, {"points", plan.path.points.size()}, {"turns", M.turns},
               {"lanes", plan.lanes}, {"per_robot_lengths", M.robot_lengths},
               {"narrow_passages", plan.narrow_passages},
               {"narrow_passage_length", n.to_input(plan.narrow_passage_length)},
               {"spurs", plan.spurs}, {"spur_length", n.to_input(plan.spur_length)}};
  if (!out_path.empty()) j["path"]["file"] = out_path;
  j["measures"] = CGAL_QD::to_json(M);
  if (point_check) {
    j["point_check"] = CGAL_QD::to_json(*point_check);
    j["timings"]["point_check"] = point_check_seconds;
  }
  j["warnings"] = nlohmann::json::array();  // always present, so that a reader need not test for it
  for (const auto& w : plan.warnings) j["warnings"].push_back(w);
  for (std::size_t i = 0; i < plan.warnings.size() && i < 3; ++i) std::cerr << "cgal_qd: warning: " << plan.warnings[i] << "\n";
  if (plan.warnings.size() > 3) std::cerr << "cgal_qd: " << plan.warnings.size() - 3 << " more warnings in the report\n";
  j["timings"]["read_and_mesh"] = std::chrono::duration<double>(t_read - t0).count();
  if (remeshing) j["timings"]["remesh"] = std::chrono::duration<double>(t_decompose - t_remesh).count();
  // every run's time: the candidates not kept were part of the work
  double decompose_seconds = 0, plan_seconds = 0, measure_seconds = 0;
  for (const auto& r : runs) {
    decompose_seconds += r->decompose_seconds;
    plan_seconds += r->plan_seconds;
    measure_seconds += r->measure_seconds;
  }
  if (fill_seconds > 0) j["timings"]["fill_islands"] = fill_seconds;
  if (runs.size() > 1) { // every run planned: decomposition, plan, point check (and measures)
    j["timings"]["runs"] = nlohmann::json::array();
    for (const auto& r : runs)
      j["timings"]["runs"].push_back({{"run", run_label(*r, holes)},
                                      {"seconds", r->decompose_seconds + r->plan_seconds + r->measure_seconds},
                                      {"decompose", r->decompose_seconds},
                                      {"plan", r->plan_seconds},
                                      {"check_and_measure", r->measure_seconds}});
  }
  j["timings"]["decompose"] = decompose_seconds;
  j["timings"]["plan"] = plan_seconds;
  for (const auto& [stage, seconds] : plan.timings) j["timings"]["plan_" + stage] = seconds;
  j["timings"]["measure"] = measure_seconds;
  j["timings"]["total"] = std::chrono::duration<double>(t3 - t0).count();
  if (!report_file.empty()) write_json_report(tmp.report, report_file, j);
  if (remeshing && remeshing->done)
    std::cout << "remeshed for the tool: " << remeshing->faces_before << " -> " << remeshing->faces_after
              << " triangles, edges of " << n.to_input(remeshing->target_edge) << " (--no-remesh keeps the input mesh)\n";
  if (run.flat())
    std::cout << "flat foliation, sweep " << run.flat_sweep_deg << " deg (holes and outside as islands); ";
  else if (run.strebel_form >= 0)
    std::cout << "Strebel differential of " << strebel_name(run) << "; ";
  else if (run.has_islands())
    std::cout << run.island_hole.size() << " of " << holes << " holes are islands (at most " << run.island_size
              << " across); ";
  std::cout << S.zeros.zeros.size() << " zeros, " << S.cells.cells.size() << " cells, " << plan.lanes << " lanes; path "
            << M.length << " long (" << M.length_ratio << " x the lower bound A/2delta), " << M.turns << " turns; coverage "
            << 100 * M.coverage_rate << " %, overlap " << 100 * M.overlap_rate << " %\n";
  outputs.commit(&std::cerr);
  return 0;
}

} // namespace cgal_qd_cli
