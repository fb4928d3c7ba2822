// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_CELL_LANES_H
#define CGAL_QD_INTERNAL_CELL_LANES_H

// The lanes of one cell: spaced along a transversal (or, vertical lanes, along the
// strip's middle leaf), split into sub-strips where the need changes, completed by the
// safety net, thinned where the leaves converge, and cut into the runs that keep the
// clearance.

#include <CGAL_QD/internal/coverage_safety_net.h>
#include <CGAL_QD/internal/free_space.h>
#include <CGAL_QD/internal/lane_density.h>
#include <CGAL_QD/internal/lane_spacing.h>
#include <CGAL_QD/internal/parallel_for.h>
#include <CGAL_QD/internal/run_order.h>
#include <CGAL_QD/internal/sub_strips.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// How the lanes of the cells are laid out (from `Coverage_options`).
struct Cell_lane_options {
  Lane_spacing_rule spacing;
  Miss_rule miss;
  bool thin = false;             ///< need-based density (partial lanes)
  bool sub_strips = false;       ///< strips split where the need changes (horizontal lanes, any surface)
  bool reorder_runs = false;     ///< cells swept once: offer their runs nearest first (Cell_lanes::nearest_first)
  /// Strips on the tour are swept on their first crossing (every lane in pass 0, the
  /// second crossing drives none), like the strips off the tour (Strip_sweep::once).
  bool sweep_strips_once = false;
  /// Open lanes end where they come this near the boundary (0: at the clearance).
  /// Planar domains end them at the inner edge of the perimeter pass's swath: the band
  /// below is the pass's, and a lane driven into it only sweeps it again.
  double lane_end_clearance = 0;
};

/// The lanes of a cell, each as its runs that keep the clearance, and what it took.
struct Cell_lanes {
  Transversal transversal;
  std::vector<std::vector<Lane>> lanes;
  /// Per lane, the interlaced pass of a strip crossed twice that drives it (0 or 1).
  /// Lanes are in driving order (with sub-strips, in a strip swept once: the first
  /// part's lanes along the guide, the second's back, and so on).
  std::vector<int> pass;
  std::size_t sub_strips = 1;
  /// Cells swept once: the same runs, one per entry, in the order nearest first
  /// (run_order.h); else empty. The plan keeps whichever order assembles shorter.
  std::vector<std::vector<Lane>> nearest_first;
  /// Cells swept once whose sub-strips are estimated not clearly longer to drive
  /// (within 6 % by straight joins, which miss the turns round the boundary): the
  /// cell split, for the plan to assemble too and keep if its path is shorter.
  std::shared_ptr<Cell_lanes> split;
  /// What the spacing and the thinning of these lanes warned of (the split: its own).
  std::vector<std::string> warnings;
  /// Lanes the spacing gave, before the safety net and the thinning (the lane count a
  /// strip's direction is chosen by).
  std::size_t spaced_lanes = 0;
  bool vertical = false;
  int extra_transversals = 0;
  std::size_t partial_lanes = 0;
  double lane_length_kept = 1;
};

/// Spaced lanes and what their spacing warned of.
struct Spaced_lanes {
  std::vector<Lane> lanes;
  std::vector<std::string> warnings;
};

/// Lays out the lanes of one cell at a time; the cells are independent. Horizontal
/// lanes by default; a strip may be given vertical ones (`vertical_lanes`), the
/// plan deciding where (coverage_path.h).
class Cell_lane_planner {
public:
  template <class Mesh>
  Cell_lane_planner(const Surface_decomposition<Mesh>& S, const Free_space& free_space, const Boundary_distance& dist,
                    const Cell_lane_options& opt, const std::array<double, 6>& box)
      : D_(S.cells), A_(S.arrays()), builder_(S), free_space_(free_space), dist_(dist), opt_(opt), box_(box) {}

  const Lane_builder& builder() const { return builder_; }

  /// A strip's vertical lanes: gradient lines of h spaced along its middle leaf, which
  /// runs from one boundary arc to the other; none for other cells.
  Spaced_lanes vertical_lanes(int cell) const {
    Spaced_lanes out;
    if (D_.cells[cell].kind != Cell_kind::strip) return out;
    const Transversal T = builder_.transversal(cell);
    if (T.length() <= 0) return out;
    const Transversal guide = as_guide(A_, builder_.leaf_through(T.at(0.5 * T.length())));
    const Lane_spacer spacer(builder_, opt_.spacing, dist_, free_space_.free_face, out.warnings);
    if (guide.length() > 0) spacer.space(cell, guide, out.lanes, true);
    return out;
  }

  /// The lanes of `cell`: the horizontal ones, or the `vertical` lanes given (when
  /// there are any). A strip that may be split into sub-strips uses up to `threads`.
  Cell_lanes plan(int cell, const Spaced_lanes* vertical_given = nullptr, unsigned threads = 1) const {
    Transversal T = builder_.transversal(cell);
    if (T.length() <= 0) {
      Cell_lanes none;
      none.warnings.push_back("cell " + std::to_string(cell) + ": no transversal (too thin)");
      none.transversal = std::move(T);
      return none;
    }
    const bool vertical = vertical_given && !vertical_given->lanes.empty();
    // Sub-strips are tried in strips swept once (off the dual graph, e.g. a field with
    // islands only, or all strips with Strip_sweep::once): there the parts are driven
    // one after the other.
    const Cell& c = D_.cells[cell];
    const bool on_tour = c.zeros.size() == 1 || c.zeros.size() == 2;
    const bool once = c.kind == Cell_kind::strip && (!on_tour || opt_.sweep_strips_once);
    const bool try_split = opt_.sub_strips && once && !vertical;
    const Lane_window everywhere;
    std::vector<std::string> whole_warnings;
    const Lane_spacer whole_spacer(builder_, opt_.spacing, dist_, free_space_.free_face, whole_warnings);
    std::vector<Lane> raw;
    if (vertical) {
      raw = vertical_given->lanes;
      whole_warnings = vertical_given->warnings;
    } else {
      whole_spacer.space(cell, T, raw, false, try_split ? &everywhere : nullptr);
    }
    const std::size_t spaced = raw.size();
    std::vector<std::string> split_warnings;
    const Lane_spacer split_spacer(builder_, opt_.spacing, dist_, free_space_.free_face, split_warnings);
    const Lane_groups one{{0, raw.size()}};
    const std::vector<std::pair<int, Vec3>> must_cover =
        points_lanes_must_cover(D_, cell, dist_, free_space_.free_face, opt_.miss);
    // the whole strip and its sub-strips are finished apart: one per thread
    Cell_lanes out;
    std::shared_ptr<Cell_lanes> split;
    parallel_for(try_split ? 2 : 1, threads, [&](std::size_t k) {
      if (k == 0) {
        out = finish(cell, T, raw, one, vertical, must_cover, whole_spacer, whole_warnings);
        return;
      }
      Lane_groups groups;
      std::vector<Lane> parts = split_into_sub_strips(cell, T, raw, split_spacer, groups);
      if (groups.size() >= 2)
        split = std::make_shared<Cell_lanes>(
            finish(cell, T, std::move(parts), groups, false, must_cover, split_spacer, split_warnings));
    });
    out.spaced_lanes = spaced;
    // The estimate the split was chosen by sees neither the turns nor where a part's
    // spacing falls back to the whole's; the straight joins here miss the turns round
    // the boundary (about 5 % of a field's length). So a split that is not clearly
    // longer is offered, and the assembled paths decide (nl_field_188, session 9:
    // estimated 4 % shorter, assembled 2 % shorter).
    if (split && driving_length(split->lanes) < 1.06 * driving_length(out.lanes)) {
      if (opt_.reorder_runs) offer_nearest_first(*split);
      split->warnings = std::move(split_warnings);
      split->transversal = T;
      split->spaced_lanes = spaced;
      out.split = std::move(split);
    }
    if (once && opt_.reorder_runs) offer_nearest_first(out);
    if (once && on_tour) {
      // the first crossing drives every lane; the tour's second one finds none
      std::fill(out.pass.begin(), out.pass.end(), 0);
      if (out.split) std::fill(out.split->pass.begin(), out.split->pass.end(), 0);
    }
    out.warnings = std::move(whole_warnings);
    out.transversal = std::move(T);
    return out;
  }

private:
  using Lane_groups = std::vector<std::pair<std::size_t, std::size_t>>; // ranges of lanes ordered across

  // A cell swept once may be driven run by run, nearest first (run_order.h): offered
  // as an alternative order, which the plan keeps if the assembled path is shorter
  // (straight joins chose wrongly on a field with islands: ee_field_103 at 1.003).
  static void offer_nearest_first(Cell_lanes& cl) {
    if (cl.lanes.empty() || std::any_of(cl.lanes.begin(), cl.lanes.end(), [](const std::vector<Lane>& runs) {
          return std::any_of(runs.begin(), runs.end(), [](const Lane& r) { return r.closed; });
        }))
      return;
    cl.nearest_first = nearest_run_order(cl.lanes);
  }

  // The safety net's lanes added, the lanes thinned (each group on its own) and cut
  // into the runs that keep the clearance.
  Cell_lanes finish(int cell, const Transversal& T, std::vector<Lane> raw, const Lane_groups& groups, bool vertical,
                    const std::vector<std::pair<int, Vec3>>& must_cover, const Lane_spacer& spacer,
                    std::vector<std::string>& warnings) const {
    Cell_lanes out;
    out.vertical = vertical;
    out.sub_strips = groups.size();
    out.extra_transversals =
        add_lanes_for_missed_parts(cell, must_cover, builder_, spacer, vertical, opt_.miss, box_, raw, warnings);
    bool out_of_work = false;
    // (needed by the thinning and by the shortened ends)
    std::vector<Vec3> checks;
    if (opt_.thin || shortening_ends())
      for (const auto& fp : must_cover) checks.push_back(fp.second);
    const std::vector<Kept_spans> spans = needed_lane_parts(T, raw, groups, checks, out_of_work);
    if (out_of_work)
      warnings.push_back("cell " + std::to_string(cell) + ": the lane thinning reached its work bound (lanes winding "
                         "in a few faces: is the mesh coarser than the tool radius?); some lanes are kept whole");
    double traced = 0, kept_length = 0;
    std::vector<Shortened_run> shortened;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      const Lane& l = raw[k];
      traced += l.length();
      const bool kept_whole = is_whole(l, spans[k]);
      std::vector<Lane> runs;
      for (Lane& part : kept_parts(l, spans[k])) {
        kept_length += part.length();
        // the interpolated cut point may sit a hair inside
        for (Lane& run : trim_to_clearance(part, dist_, opt_.spacing.clearance * (1 + 1e-4), &free_space_.free_face)) {
          if (std::find(run.faces.begin(), run.faces.end(), -1) != run.faces.end()) continue;
          if (shortening_ends()) {
            Lane whole = run;
            Run_end_cuts cuts = shorten_run_ends(run, dist_, opt_.lane_end_clearance, max_end_cut());
            if (cuts.any()) shortened.push_back({out.lanes.size(), runs.size(), std::move(whole), std::move(cuts)});
          }
          runs.push_back(std::move(run));
        }
      }
      if (!kept_whole) ++out.partial_lanes;
      if (!runs.empty()) { out.lanes.push_back(std::move(runs)); out.pass.push_back(int(out.pass.size() % 2)); }
    }
    out.lane_length_kept = traced > 0 ? kept_length / traced : 1;
    if (!shortened.empty()) restore_needed_ends(checks, out.lanes, shortened);
    return out;
  }

  // ---- kept parts of a lane

  // A closed lane is thinned as the open lane that drives round it, its first point
  // repeated at the end; the spans index that.
  static Lane opened(const Lane& l) {
    Lane open = l;
    if (l.closed && !l.points.empty()) {
      open.points.push_back(l.points.front());
      open.faces.push_back(l.faces.front());
      open.closed = false;
    }
    return open;
  }
  static bool is_whole(const Lane& l, const Kept_spans& spans) {
    const std::size_t n = l.points.size() + (l.closed ? 1 : 0);
    return spans.size() == 1 && spans.front().first == 0 && spans.front().second + 1 == n;
  }
  // The lane, whole, or the open runs of its kept spans; on a closed lane the spans
  // through its first point are one run.
  static std::vector<Lane> kept_parts(const Lane& l, Kept_spans spans) {
    if (is_whole(l, spans)) return {l};
    const Lane src = opened(l);
    const std::size_t n = src.points.size();
    std::vector<Lane> parts;
    auto slice = [&](std::size_t a, std::size_t b, Lane& part) {
      part.points.insert(part.points.end(), src.points.begin() + a, src.points.begin() + b + 1);
      part.faces.insert(part.faces.end(), src.faces.begin() + a, src.faces.begin() + b + 1);
    };
    if (l.closed && spans.size() >= 2 && spans.front().first == 0 && spans.back().second + 1 == n) {
      Lane round_seam; // the last span, then on past the first point (src's last) through the first span
      slice(spans.back().first, n - 1, round_seam);
      if (spans.front().second >= 1) slice(1, spans.front().second, round_seam);
      parts.push_back(std::move(round_seam));
      spans.pop_back();
      spans.erase(spans.begin());
    }
    for (const auto& [a, b] : spans) {
      Lane part;
      slice(a, b, part);
      parts.push_back(std::move(part));
    }
    return parts;
  }

  // ---- lane ends at the inner edge of the perimeter pass's swath

  struct Shortened_run {
    std::size_t lane, run; // where it is in Cell_lanes::lanes
    Lane whole;            // before shortening
    Run_end_cuts cuts;
  };
  bool shortening_ends() const { return opt_.lane_end_clearance > opt_.spacing.clearance; }
  // an end cut across the band at up to 60 degrees from its normal
  double max_end_cut() const { return 2 * (opt_.lane_end_clearance - opt_.spacing.clearance); }

  // The band below the lane ends is the perimeter pass's, but where the clearance
  // curve bends (round a small island, in a corner) a point beyond a shortened end
  // may be farther than the pass sweeps and than the next lane: such an end gets its
  // cut part back. Measured on the cell's check points beyond the pass's swath.
  void restore_needed_ends(const std::vector<Vec3>& checks, std::vector<std::vector<Lane>>& lanes,
                           const std::vector<Shortened_run>& shortened) const {
    // (the margin of the lane spacing: the witnesses are samples, the lens's deepest
    // point falls between them)
    const double reach = opt_.spacing.side_target;
    // The pass sweeps up to c + delta from the true clearance curve, but it drives the
    // curve's chords, which round a small island lie up to a few hundredths of delta
    // inside it: the points from half the margin below c + delta (at least 0.025 delta
    // below) are checked too.
    const double swept_by_pass =
        opt_.spacing.clearance +
        std::min(0.975 * opt_.spacing.delta, 0.5 * (opt_.spacing.delta + opt_.spacing.side_target));
    std::vector<Seg3d> kept, dropped;
    std::vector<std::size_t> dropped_end; // 2 * record + end
    for (const auto& runs : lanes)
      for (const Lane& r : runs) append_polyline_segments(kept, r.points);
    for (std::size_t k = 0; k < shortened.size(); ++k)
      for (int e = 0; e < 2; ++e) {
        append_polyline_segments(dropped, shortened[k].cuts.dropped[e]);
        dropped_end.resize(dropped.size(), 2 * k + std::size_t(e));
      }
    const Segment_distance to_kept(std::move(kept), reach, box_), to_dropped(dropped, reach, box_);
    // witnesses: the cell's check points, and points beside each cut part (the lens
    // it swept may hold no check point)
    std::vector<Vec3> witnesses = checks;
    for (const Shortened_run& r : shortened)
      for (const std::vector<Vec3>& cut : r.cuts.dropped)
        for (std::size_t i = 0; i + 1 < cut.size(); ++i) {
          const Vec3 t = cut[i + 1] - cut[i];
          const Vec3 n = Vec3(-t.y(), t.x(), 0).normalized();
          if (!n.allFinite()) continue;
          for (const double f : {0.0, 0.5, 1.0})
            for (const double side : {-0.6, 0.6, -0.9, 0.9})
              witnesses.push_back(cut[i] + f * t + side * opt_.spacing.delta * n);
        }
    std::vector<char> restore(2 * shortened.size(), 0);
    for (const Vec3& p : witnesses) {
      if (!(dist_(p) > swept_by_pass)) continue;
      const auto [d2, id] = to_dropped.squared_distance_and_nearest(p);
      if (id < 0 || to_kept(p) < reach) continue;
      restore[dropped_end[std::size_t(id)]] = 1;
    }
    for (std::size_t k = 0; k < shortened.size(); ++k) {
      if (!restore[2 * k] && !restore[2 * k + 1]) continue;
      Lane run = shortened[k].whole;
      shorten_run_ends(run, dist_, opt_.lane_end_clearance, max_end_cut(), {!restore[2 * k], !restore[2 * k + 1]});
      lanes[shortened[k].lane][shortened[k].run] = std::move(run);
    }
  }

  // Sub-strips where they save lane length (sub_strips.h): each part spaced on its own
  // within its window of Re xi, its lanes cut to it; the parts in driving order, every
  // other one backwards along the guide, so that each part starts on the side where
  // the previous one ended. `groups` gets each part's range of lanes (none: no split).
  std::vector<Lane> split_into_sub_strips(int cell, const Transversal& T, const std::vector<Lane>& whole,
                                          const Lane_spacer& spacer, Lane_groups& groups) const {
    groups.clear();
    if (std::any_of(whole.begin(), whole.end(), [](const Lane& l) { return l.closed || l.abscissa.empty(); }))
      return {};
    Sub_strip_options so;
    so.target = opt_.spacing.target;
    const std::vector<Lane_window> windows = choose_sub_strips(whole, so);
    if (windows.size() < 2) return {};
    std::vector<Lane> out;
    for (std::size_t j = 0; j < windows.size(); ++j) {
      std::vector<Lane> spaced, part;
      spacer.space(cell, T, spaced, false, &windows[j]);
      for (const Lane& l : spaced) {
        Lane piece = cut_to_window(A_, l, windows[j]);
        if (piece.points.size() >= 2 && piece.length() > 0) part.push_back(std::move(piece));
      }
      if (j % 2 == 1) std::reverse(part.begin(), part.end());
      groups.push_back({out.size(), out.size() + part.size()});
      for (Lane& l : part) out.push_back(std::move(l));
    }
    return out;
  }

  // Which parts of each lane are kept: all of it, or (need-based density; a closed
  // lane as the open lane round it) the parts the neighbours do not cover, each group of lanes
  // (ordered across) on its own. (On curved surfaces the hops between the lane ends
  // inside the cell are walked face by face, keeping the clearance as straight planar
  // moves do; a route through mesh vertices came within 0.989 of it on the shark.)
  std::vector<Kept_spans> needed_lane_parts(const Transversal& T, const std::vector<Lane>& raw,
                                            const Lane_groups& groups,
                                            const std::vector<Vec3>& checks,
                                            bool& out_of_work) const {
    std::vector<Kept_spans> spans(raw.size());
    for (std::size_t k = 0; k < raw.size(); ++k)
      if (raw[k].points.size() >= 2) spans[k] = {{0, raw[k].points.size() - (raw[k].closed ? 0 : 1)}};
    if (!opt_.thin) return spans;
    Lane_thinning_options to;
    to.target = opt_.spacing.target;
    to.extension = opt_.spacing.delta;
    to.bridge = 4 * opt_.spacing.delta;
    to.miss_distance = 1.05 * opt_.spacing.side_target;
    // the outermost lanes of a part whose side is on the boundary have the perimeter
    // pass beyond them: at distance d - c from a point at distance d >= c
    const std::function<double(const Vec3&)> pass = [&](const Vec3& p) { return std::max(0.0, dist_(p) - opt_.spacing.clearance); };
    for (std::size_t j = 0; j < groups.size(); ++j) {
      const auto [first, last] = groups[j];
      if (last - first < 3) continue;
      const bool forward = j % 2 == 0; // every other part runs backwards along the guide
      to.pass_below = (forward ? T.zero_at_start : T.zero_at_end) < 0 ? pass : nullptr;
      to.pass_above = (forward ? T.zero_at_end : T.zero_at_start) < 0 ? pass : nullptr;
      std::vector<std::vector<Vec3>> pts;
      for (std::size_t k = first; k < last; ++k) pts.push_back(opened(raw[k]).points);
      const std::vector<Kept_spans> thinned = thin_lanes(pts, checks, to, &out_of_work);
      std::copy(thinned.begin(), thinned.end(), spans.begin() + first);
    }
    return spans;
  }

  const Cell_decomposition& D_;
  const Mesh_arrays& A_;
  Lane_builder builder_;
  const Free_space& free_space_;
  const Boundary_distance& dist_;
  Cell_lane_options opt_;
  std::array<double, 6> box_;
};

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_CELL_LANES_H
