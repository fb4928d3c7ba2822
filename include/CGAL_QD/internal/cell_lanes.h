// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_CELL_LANES_H
#define CGAL_QD_INTERNAL_CELL_LANES_H

// The lanes of one cell: spaced along a transversal (or, vertical lanes, along the
// strip's middle leaf), completed by the safety net, thinned where the leaves
// converge, and cut into the runs that keep the clearance.

#include <CGAL_QD/internal/coverage_safety_net.h>
#include <CGAL_QD/internal/free_space.h>
#include <CGAL_QD/internal/lane_density.h>
#include <CGAL_QD/internal/lane_spacing.h>

#include <algorithm>
#include <string>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// How the lanes of the cells are laid out (from `Coverage_options`).
struct Cell_lane_options {
  Lane_spacing_rule spacing;
  Miss_rule miss;
  bool vertical = false;         ///< vertical lanes in every strip
  bool horizontal_only = false;  ///< never vertical lanes
  bool per_strip_choice = false; ///< vertical lanes in strips where they need clearly fewer lanes
  bool thin = false;             ///< need-based density (partial lanes); planar domains only
};

/// The lanes of a cell, each as its runs that keep the clearance, and what it took.
struct Cell_lanes {
  Transversal transversal;
  std::vector<std::vector<Lane>> lanes;
  bool vertical = false;
  int extra_transversals = 0;
  std::size_t partial_lanes = 0;
  double lane_length_kept = 1;
};

class Cell_lane_planner {
public:
  template <class Mesh>
  Cell_lane_planner(const Surface_decomposition<Mesh>& S, const Free_space& free_space, const Boundary_distance& dist,
                    const Cell_lane_options& opt, const std::array<double, 6>& box, std::vector<std::string>& warnings)
      : D_(S.cells), A_(S.arrays()), builder_(S), spacer_(builder_, opt.spacing, dist, free_space.free_face, warnings),
        free_space_(free_space), dist_(dist), opt_(opt), box_(box), warnings_(warnings) {}

  const Lane_builder& builder() const { return builder_; }

  Cell_lanes plan(int cell) const {
    Cell_lanes out;
    out.transversal = builder_.transversal(cell);
    const Transversal& T = out.transversal;
    if (T.length() <= 0) {
      warnings_.push_back("cell " + std::to_string(cell) + ": no transversal (too thin)");
      return out;
    }
    std::vector<Lane> raw = spaced_lanes(cell, T, out.vertical);
    const std::size_t main_lanes = raw.size();
    out.extra_transversals = add_lanes_for_missed_parts(D_, cell, builder_, spacer_, out.vertical, dist_,
                                                        free_space_.free_face, opt_.miss, box_, raw, warnings_);
    const std::vector<Kept_spans> spans = needed_lane_parts(cell, raw, main_lanes);
    double traced = 0, kept_length = 0;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      const Lane& l = raw[k];
      traced += l.length();
      std::vector<Lane> runs;
      for (const auto& [a, b] : spans[k]) {
        Lane part;
        part.points.assign(l.points.begin() + a, l.points.begin() + b + 1);
        part.faces.assign(l.faces.begin() + a, l.faces.begin() + b + 1);
        part.closed = l.closed && a == 0 && b + 1 == l.points.size();
        kept_length += part.length();
        // the interpolated cut point may sit a hair inside
        for (Lane& run : trim_to_clearance(part, dist_, opt_.spacing.clearance * (1 + 1e-4), &free_space_.free_face))
          if (std::find(run.faces.begin(), run.faces.end(), -1) == run.faces.end()) runs.push_back(std::move(run));
      }
      if (spans[k].size() != 1 || spans[k].front().first != 0 || spans[k].front().second + 1 != l.points.size())
        ++out.partial_lanes;
      if (!runs.empty()) out.lanes.push_back(std::move(runs));
    }
    out.lane_length_kept = traced > 0 ? kept_length / traced : 1;
    return out;
  }

private:
  // Horizontal lanes along the transversal, or vertical ones along the strip's middle
  // leaf (which runs from one boundary arc to the other) where asked or, per strip,
  // where they need clearly fewer lanes: the horizontal lanes' turns follow the
  // boundary, which is cheap.
  std::vector<Lane> spaced_lanes(int cell, const Transversal& T, bool& vertical) const {
    const bool strip = D_.cells[cell].kind == Cell_kind::strip;
    std::vector<Lane> raw;
    if (!opt_.vertical || !strip) spacer_.space(cell, T, raw);
    vertical = false;
    if (opt_.horizontal_only || !strip) return raw;
    const Transversal guide = as_guide(A_, builder_.leaf_through(T.at(0.5 * T.length())));
    std::vector<Lane> lanes;
    if (guide.length() > 0) spacer_.space(cell, guide, lanes, true);
    const bool take = !lanes.empty() && (opt_.vertical || (opt_.per_strip_choice && double(lanes.size()) < 0.8 * double(raw.size())));
    if (!take) return raw;
    vertical = true;
    return lanes;
  }

  // Which parts of each lane are kept: all of it, or (need-based density, open lanes
  // of the main guide) the parts the neighbours do not cover. Planar domains only for
  // now: on curved surfaces the routed hop from a lane end inside the cell to a mesh
  // vertex came within 0.989 of the clearance (shark), where straight planar moves
  // keep it.
  std::vector<Kept_spans> needed_lane_parts(int cell, const std::vector<Lane>& raw, std::size_t main_lanes) const {
    std::vector<Kept_spans> spans(raw.size());
    for (std::size_t k = 0; k < raw.size(); ++k)
      if (raw[k].points.size() >= 2) spans[k] = {{0, raw[k].points.size() - 1}};
    const bool open = std::none_of(raw.begin(), raw.begin() + main_lanes, [](const Lane& l) { return l.closed; });
    if (!opt_.thin || !open || main_lanes < 3) return spans;
    std::vector<std::vector<Vec3>> pts;
    for (std::size_t k = 0; k < main_lanes; ++k) pts.push_back(raw[k].points);
    std::vector<Vec3> checks;
    for (int pi : D_.cells[cell].pieces) {
      const Vec3 p = D_.pieces[pi].centroid();
      if (dist_(p) > opt_.miss.perimeter_band && free_space_.free_face[D_.pieces[pi].face] >= 0) checks.push_back(p);
    }
    Lane_thinning_options to;
    to.target = opt_.spacing.target;
    to.extension = opt_.spacing.delta;
    to.bridge = 4 * opt_.spacing.delta;
    to.miss_distance = 1.05 * opt_.spacing.side_target;
    const std::vector<Kept_spans> thinned = thin_lanes(pts, checks, to);
    std::copy(thinned.begin(), thinned.end(), spans.begin());
    return spans;
  }

  const Cell_decomposition& D_;
  const Mesh_arrays& A_;
  Lane_builder builder_;
  Lane_spacer spacer_;
  const Free_space& free_space_;
  const Boundary_distance& dist_;
  Cell_lane_options opt_;
  std::array<double, 6> box_;
  std::vector<std::string>& warnings_;
};

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_CELL_LANES_H
