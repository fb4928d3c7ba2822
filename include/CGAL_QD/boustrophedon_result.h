// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_BOUSTROPHEDON_RESULT_H
#define CGAL_QD_BOUSTROPHEDON_RESULT_H

/// \file boustrophedon_result.h
/// The options and the result of `boustrophedon_coverage()` (boustrophedon.h): what
/// the caller sets and reads, apart from the planner's rooms (internal/boustrophedon_*.h).

#include <CGAL_QD/default_types.h>
#include <CGAL_QD/path.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace CGAL_QD {

/// \brief What the automatic sweep direction minimises.
enum class Boustrophedon_objective {
  length,  ///< the path length
  turns    ///< the heading changes above 45° (as `Coverage_measures::turns` counts them)
};

/// \brief The order in which the cells of a part of the free space are swept.
enum class Boustrophedon_cell_order {
  tour,        ///< a short tour over the cells' entry and exit corners (greedy, 2-opt, Or-opt)
  depth_first  ///< depth first over the adjacency graph, each cell entered at its corner nearest the robot
};

/// \brief Options of `boustrophedon_coverage()`.
struct Boustrophedon_options {
  /// Distance the path keeps from the boundary; negative means the tool radius δ
  /// (the tool then touches the boundary but never crosses it).
  double clearance = -1;
  /// Direction in which the sweep line moves, degrees from the x axis; the lanes
  /// are perpendicular to it. Empty (the default): chosen among candidates, see
  /// `objective`, `sweep_angle_step_deg`, `max_sweep_candidates`. Set it to 0 for
  /// the fixed direction of old.
  std::optional<double> sweep_angle_deg;
  /// What the chosen sweep direction minimises.
  Boustrophedon_objective objective = Boustrophedon_objective::length;
  /// Spacing of the uniform candidate directions (degrees, in (0, 180]).
  double sweep_angle_step_deg = 15;
  /// Most candidate directions tried. Each is first estimated from its lanes alone
  /// (decomposition, no routing); the `planned_sweep_candidates` best estimates and
  /// 0° are then planned in full (without measures) and the best plan kept.
  std::size_t max_sweep_candidates = 24;
  /// How many of the best-estimated directions are planned in full (at least 1).
  std::size_t planned_sweep_candidates = 3;
  /// Distance between neighbouring lanes; 0 means 2δ (no gap, no overlap).
  double lane_spacing = 0;
  /// First drive once around every boundary ring at the clearance (a headland
  /// pass). Straight lanes that end on a slanted boundary leave a cusp between
  /// every other pair of lane ends (the ends are joined alternately at the two
  /// sides); this pass sweeps them, as field robots and mowers do.
  bool perimeter_pass = true;
  /// How the cells are ordered (internal/open_tour.h).
  Boustrophedon_cell_order cell_order = Boustrophedon_cell_order::tour;
};

/// \brief One cell of the boustrophedon decomposition (in the sweep frame: x along
/// the sweep direction).
struct Boustrophedon_cell {
  double x_min = 0, x_max = 0;         ///< extent along the sweep direction
  std::vector<std::size_t> neighbors;  ///< cells sharing a split or merge event
  std::size_t lanes = 0;               ///< lane pieces planned in the cell
};

/// \brief A part of the free space at the clearance (see the file comment) and what
/// the path does in it.
struct Boustrophedon_component {
  double area = 0;                 ///< area of the part (the mitred offset polygon with holes)
  std::size_t order = 0;           ///< its rank in `Boustrophedon_result::component_order`
  std::size_t cells = 0;           ///< cell visits with lanes in it
  std::size_t lane_pieces = 0;     ///< lane pieces on the path in it
  std::size_t perimeter_loops = 0; ///< headland loops driven in it
  double path_length = 0;          ///< path length from entering it to leaving it, passages into it included
  double passage_length = 0;       ///< length of the narrow passages that lead into (or within) it
};

/// \brief A move through a neck narrower than twice the clearance.
struct Boustrophedon_passage {
  std::size_t component = 0;         ///< the part it leads into
  Point_2 from, to;                  ///< its ends (input coordinates)
  double length = 0;                 ///< its length
  double length_below_clearance = 0; ///< the length of its part closer than the clearance to the boundary
  double clearance_kept = 0;         ///< the clearance it keeps there (at least)
};

/// \brief One sweep direction tried (`Boustrophedon_options::sweep_angle_deg` empty).
struct Boustrophedon_sweep_candidate {
  double angle_deg = 0;
  double estimated_length = 0;  ///< lane length plus a spacing per lane end (no transfers, no headland)
  std::size_t estimated_turns = 0;  ///< two per lane piece
  bool planned = false;         ///< planned in full: the three below are set
  double length = 0;            ///< path length
  std::size_t turns = 0;        ///< heading changes above 45°
  std::size_t unreachable = 0;  ///< pieces left out (`Boustrophedon_result::unreachable_lanes`)
};

/// \brief The decomposition and the path.
struct Boustrophedon_result {
  std::size_t bcd_cell_count = 0;        ///< cells of positive width
  std::size_t trapezoid_count = 0;       ///< cells of the trapezoidal decomposition (positive width)
  std::vector<Boustrophedon_cell> cells; ///< all cells, including zero-width ones
  /// Cells with lanes in the order they are swept (depth first within each part of
  /// the free space; a cell that several parts cross appears once per part).
  std::vector<std::size_t> visit_order;
  Coverage_path path;                    ///< z = 0, in the input coordinates
  std::size_t lane_count = 0;            ///< lane pieces (and headland loops) on the path
  /// Pockets that neither the lanes nor the headland swept (slivers where a bump
  /// of the boundary clips a lane), driven at the end of the path.
  std::size_t pocket_count = 0;
  /// Lane pieces and loops that no move reaches, not even a narrow passage (only
  /// where the domain itself is disconnected by rounding); they are not on the path.
  std::size_t unreachable_lanes = 0;
  double clearance = 0;
  double sweep_angle_deg = 0;                               ///< the sweep direction used
  std::vector<Boustrophedon_sweep_candidate> sweep_candidates; ///< the directions tried, in order
  std::vector<Boustrophedon_component> components;          ///< the parts of the free space
  std::vector<std::size_t> component_order;                 ///< the parts in the order the path covers them
  std::vector<Boustrophedon_passage> passages;              ///< the narrow passages on the path
  std::vector<std::string> warnings;                        ///< for the user: passages, pieces left out
  /// The moves into the cells (from the previous cell, the headland or the start
  /// of a part), as routed: what the cell order decides.
  double cell_transfer_length = 0;
  /// The same moves as straight lines (the length the cell order minimises), and a
  /// lower bound on it for any order (each cell entered from the nearest other exit).
  double cell_tour_length = 0, cell_tour_lower_bound = 0;
};

} // namespace CGAL_QD

#endif // CGAL_QD_BOUSTROPHEDON_RESULT_H
