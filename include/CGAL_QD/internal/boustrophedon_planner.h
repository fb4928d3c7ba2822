// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_BOUSTROPHEDON_PLANNER_H
#define CGAL_QD_INTERNAL_BOUSTROPHEDON_PLANNER_H

// The boustrophedon path at one sweep direction (sweep frame): the decomposition
// (boustrophedon_decomposition.h) and its lanes (boustrophedon_lanes.h), the parts
// of the free space (boustrophedon_free_space.h), each part's headland loops and
// cells along a short tour (open_tour.h, shared with the QD planner), the moves between them
// routed at the clearance or through narrow passages (boustrophedon_routing.h), and
// the pockets that are left (boustrophedon_pockets.h). boustrophedon.h rotates the
// rings into this frame and chooses the direction.

#include <CGAL_QD/boustrophedon_result.h>
#include <CGAL_QD/internal/open_tour.h>
#include <CGAL_QD/internal/boustrophedon_decomposition.h>
#include <CGAL_QD/internal/boustrophedon_free_space.h>
#include <CGAL_QD/internal/boustrophedon_lanes.h>
#include <CGAL_QD/internal/boustrophedon_pockets.h>
#include <CGAL_QD/internal/boustrophedon_routing.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_QD {
namespace internal {

class Boustrophedon_planner {
public:
  using P2 = Kernel::Point_2;

  /// `rings` in the sweep frame (outer counter-clockwise, holes clockwise, cleaned).
  /// `shared`: a router in the input frame, from which the rings are rotated by
  /// (cos_a, sin_a); none: the planner builds its own in the sweep frame.
  Boustrophedon_planner(std::vector<std::vector<P2>> rings, double radius, const Boustrophedon_options& opt,
                        Bcd_passage_router* shared = nullptr, double cos_a = 1, double sin_a = 0)
    : rule_(lane_rule(radius, opt)),
      // the grid reaches as far as the lanes are held off the boundary
      g_(std::move(rings), std::max(rule_.lane_clearance(), radius)), d_(g_.rings()), lanes_(g_, d_, rule_),
      order_(opt.cell_order), shared_(shared), cos_a_(cos_a), sin_a_(sin_a) {}

  /// A cheap stand-in for the path at this sweep direction (`Bcd_lanes::estimate`).
  std::pair<double, std::size_t> estimate() const { return lanes_.estimate(); }

  Boustrophedon_result run() {
    Boustrophedon_result R;
    R.clearance = rule_.clearance;
    R.bcd_cell_count = d_.cell_count();
    R.trapezoid_count = d_.trapezoid_count();
    for (const Bcd_decomposition::Cell& c : d_.cells()) {
      Boustrophedon_cell bc;
      bc.x_min = c.x_open;
      bc.x_max = c.x_close;
      bc.neighbors = c.nbrs;
      R.cells.push_back(bc);
    }
    plan(R);
    return R;
  }

private:
  static Bcd_lane_rule lane_rule(double radius, const Boustrophedon_options& opt) {
    Bcd_lane_rule r;
    r.delta = radius;
    r.clearance = opt.clearance < 0 ? radius : opt.clearance;
    r.spacing = opt.lane_spacing > 0 ? opt.lane_spacing : 2 * radius;
    r.headland = opt.perimeter_pass;
    return r;
  }

  /// Drives the pockets the lanes and the headland left (`bcd_missed_pockets`),
  /// nearest first, after the rest of the path.
  void cover_missed_pockets(Boustrophedon_result& R) {
    std::vector<std::vector<Vec3d>> chains = bcd_missed_pockets(g_, R.path, rule_.delta, rule_.clearance);
    std::vector<char> driven(chains.size(), 0);
    for (std::size_t it = 0; it < chains.size(); ++it) {
      std::size_t best = chains.size();
      bool reversed = false;
      double bd = std::numeric_limits<double>::infinity();
      for (std::size_t c = 0; c < chains.size(); ++c) {
        if (driven[c]) continue;
        const double d0 = norm3(sub3(chains[c].front(), cur_)), d1 = norm3(sub3(chains[c].back(), cur_));
        if (std::min(d0, d1) < bd) { bd = std::min(d0, d1); best = c; reversed = d1 < d0; }
      }
      driven[best] = 1;
      std::vector<Vec3d>& chain = chains[best];
      if (reversed) std::reverse(chain.begin(), chain.end());
      current_ = space_->part_of(chain.front());
      if (move_to(chain.front(), Path_tag::transfer, Path_tag::transfer, R) == Move::none) {
        ++R.unreachable_lanes;
        continue;
      }
      for (std::size_t j = 1; j < chain.size(); ++j)
        if (move_to(chain[j], Path_tag::lane, Path_tag::lane, R) == Move::none) break;
      ++R.lane_count;
      ++R.pocket_count;
    }
  }

  enum class Move { direct, passage, none };

  /// Drives from the robot's position to p, in part `current_`: keeping the
  /// clearance if any route does (tag `t`, or `t_direct` when the route is one
  /// straight segment), else through the narrowest necks it must (tagged and
  /// measured), else not at all. Between two parts no route keeps the clearance, so
  /// none is searched for.
  Move move_to(const Vec3d& p, Path_tag t, Path_tag t_direct, Boustrophedon_result& R) {
    if (pos_comp_ == current_ && router_->route(cur_, p, hop_)) {
      for (const Vec3d& h : hop_) emit(h, hop_.size() == 1 ? t_direct : t, R);
      return Move::direct;
    }
    Boustrophedon_passage ps;
    if (!router_->passage(cur_, p, hop_, ps.length_below_clearance, ps.clearance_kept)) return Move::none;
    pos_comp_ = current_;
    if (!(ps.length_below_clearance > 0)) {  // the offset split what the clearance does not: a transfer
      for (const Vec3d& h : hop_) emit(h, Path_tag::transfer, R);
      return Move::direct;
    }
    ps.component = current_;
    const Vec3d from = cur_;
    ps.from = Point_2(from[0], from[1]);
    for (const Vec3d& h : hop_) {
      ps.length += norm3(sub3(h, cur_));
      emit(h, Path_tag::passage, R);
    }
    ps.to = Point_2(p[0], p[1]);
    R.passages.push_back(ps);
    R.components[current_].passage_length += ps.length;
    return Move::passage;
  }

  void emit(const Vec3d& p, Path_tag t, Boustrophedon_result& R) {
    Coverage_path& path = R.path;
    if (!path.points.empty()) {
      path.tags.back() = t;
      R.components[current_].path_length += norm3(sub3(p, cur_));
    }
    path.push_back(Point_3(p[0], p[1], 0), Path_tag::lane);
    cur_ = p;
    have_pos_ = true;
  }

  struct Piece { double y0, y1; std::size_t comp; };
  struct Cell_pieces {
    std::vector<double> xs;
    std::vector<std::vector<Piece>> pieces;  // per abscissa, bottom to top
  };

  /// Drives headland loop `loop` of part k once around from its vertex `first`;
  /// the length of the move to it.
  double drive_loop(std::size_t k, const std::vector<Vec3d>& loop, std::size_t first, Boustrophedon_result& R) {
    double move = 0;
    if (have_pos_) {
      const double before = R.components[k].path_length;
      if (move_to(loop[first], Path_tag::transfer, Path_tag::transfer, R) == Move::none) {
        ++R.unreachable_lanes;
        return 0;
      }
      move = R.components[k].path_length - before;
    } else {
      emit(loop[first], Path_tag::perimeter, R);
      pos_comp_ = k;
    }
    for (std::size_t j = 1; j <= loop.size(); ++j) {
      const Vec3d& q = loop[(first + j) % loop.size()];
      if (!router_->route(cur_, q, hop_)) break;  // cannot happen for a mitred offset; keep the path valid
      for (const Vec3d& h : hop_) emit(h, Path_tag::perimeter, R);
    }
    ++R.lane_count;
    ++R.components[k].perimeter_loops;
    return move;
  }

  /// The vertex of a loop nearest the robot (0 before the path begins).
  std::size_t nearest_vertex(const std::vector<Vec3d>& loop) const {
    std::size_t first = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < loop.size() && have_pos_; ++i) {
      const double d = norm3(sub3(loop[i], cur_));
      if (d < best) { best = d; first = i; }
    }
    return first;
  }

  /// The headland loops of part k from `from` on, each entered at its vertex
  /// nearest the robot (the depth-first order drives them all before the lanes).
  void plan_perimeter(std::size_t k, std::size_t from, std::size_t to, Boustrophedon_result& R) {
    for (std::size_t i = from; i < to && i < space_->parts()[k].loops.size(); ++i)
      drive_loop(k, space_->parts()[k].loops[i], nearest_vertex(space_->parts()[k].loops[i]), R);
  }

  /// The lanes of one cell in one part, as (abscissa, pieces bottom to top).
  using Cell_sweep = std::vector<std::pair<double, std::vector<std::pair<double, double>>>>;

  /// The lanes of part k in cell ci (empty lanes left out).
  static Cell_sweep sweep_of(std::size_t k, const Cell_pieces& cl) {
    Cell_sweep s;
    for (std::size_t l = 0; l < cl.xs.size(); ++l) {
      std::vector<std::pair<double, double>> ps;
      for (const Piece& p : cl.pieces[l])
        if (p.comp == k) ps.emplace_back(p.y0, p.y1);
      if (!ps.empty()) s.emplace_back(cl.xs[l], std::move(ps));
    }
    return s;
  }

  /// The pieces of a cell in the order variant v drives them: v & 1 sweeps right to
  /// left, v & 2 starts downwards; the direction alternates from lane to lane.
  static std::vector<std::pair<Vec3d, Vec3d>> driven(const Cell_sweep& s, int v) {
    std::vector<std::pair<Vec3d, Vec3d>> out;
    bool up = !(v & 2);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const auto& [x, ps] = s[(v & 1) ? s.size() - 1 - i : i];
      for (std::size_t j = 0; j < ps.size(); ++j) {
        const auto& pr = ps[up ? j : ps.size() - 1 - j];
        out.push_back(up ? std::pair{Vec3d{x, pr.first, 0}, Vec3d{x, pr.second, 0}}
                         : std::pair{Vec3d{x, pr.second, 0}, Vec3d{x, pr.first, 0}});
      }
      up = !up;
    }
    return out;
  }

  /// The order of the cells of part k and the variant of each: depth first, each
  /// entered at its corner nearest the robot (the old order), or a short tour.
  std::vector<std::pair<std::size_t, int>> cell_order(const std::vector<Tour_stop>& tc,
                                                      Boustrophedon_result& R) const {
    Open_tour_solver solver(tc, have_pos_ ? std::optional<Vec3d>(cur_) : std::nullopt);
    R.cell_tour_lower_bound += solver.lower_bound();
    Open_tour t;
    if (order_ == Boustrophedon_cell_order::tour) {
      t = solver.solve();
    } else {
      bool placed = have_pos_;  // (a plain flag: GCC warns on an optional here)
      Vec3d at = cur_;
      for (std::size_t i = 0; i < tc.size(); ++i) {
        int best_v = -1;
        double best = std::numeric_limits<double>::infinity();
        for (int v = 0; v < 4; ++v) {
          const double d = !tc[i].valid[v] ? best : placed ? norm3(sub3(tc[i].entry[v], at)) : 0.0;
          if (d < best) { best = d; best_v = v; }
        }
        if (best_v < 0) continue;
        t.order.push_back(i);
        t.variant.push_back(best_v);
        at = tc[i].exit[best_v];
        placed = true;
      }
    }
    R.cell_tour_length += solver.length(t);
    std::vector<std::pair<std::size_t, int>> out;
    for (std::size_t i = 0; i < t.order.size(); ++i) out.emplace_back(t.order[i], t.variant[i]);
    return out;
  }

  /// The ways through a cell (its four corners) and round a headland loop (entered
  /// and left at one of its four extreme vertices), for the tour.
  static Tour_stop tour_cell(const Cell_sweep& s) {
    Tour_stop c;
    for (int v = 0; v < 4; ++v) {
      const auto d = driven(s, v);
      c.valid[v] = !d.empty();
      if (d.empty()) continue;
      c.entry[v] = d.front().first;
      c.exit[v] = d.back().second;
    }
    return c;
  }
  static std::array<std::size_t, 4> loop_vertices(const std::vector<Vec3d>& loop) {
    std::array<std::size_t, 4> e = {0, 0, 0, 0};
    for (std::size_t i = 0; i < loop.size(); ++i) {
      if (loop[i][0] < loop[e[0]][0]) e[0] = i;
      if (loop[i][0] > loop[e[1]][0]) e[1] = i;
      if (loop[i][1] < loop[e[2]][1]) e[2] = i;
      if (loop[i][1] > loop[e[3]][1]) e[3] = i;
    }
    return e;
  }
  static Tour_stop tour_loop(const std::vector<Vec3d>& loop) {
    Tour_stop c;
    const auto e = loop_vertices(loop);
    for (int v = 0; v < 4; ++v) {
      c.valid[v] = !loop.empty();
      if (!loop.empty()) c.entry[v] = c.exit[v] = loop[e[std::size_t(v)]];
    }
    return c;
  }

  /// The lane pieces of part k, cell by cell in the order of `cell_order`, and in a
  /// tour also its headland loops round the holes.
  void plan_lanes(std::size_t k, const std::vector<std::size_t>& order, const std::vector<Cell_pieces>& all,
                  Boustrophedon_result& R) {
    std::vector<std::size_t> cells;
    std::vector<Cell_sweep> sweeps;
    std::vector<Tour_stop> tc;
    for (std::size_t ci : order) {
      Cell_sweep s = sweep_of(k, all[ci]);
      if (s.empty()) continue;
      cells.push_back(ci);
      tc.push_back(tour_cell(s));
      sweeps.push_back(std::move(s));
    }
    const auto& loops = space_->parts()[k].loops;
    const bool with_loops = rule_.headland && order_ == Boustrophedon_cell_order::tour;
    for (std::size_t j = 1; j < loops.size() && with_loops; ++j) tc.push_back(tour_loop(loops[j]));
    for (const auto& [i, v] : cell_order(tc, R)) {
      const double before = R.components[k].path_length;
      if (i >= sweeps.size()) {  // a headland loop
        const auto& loop = loops[i - sweeps.size() + 1];
        R.cell_transfer_length += drive_loop(k, loop, loop_vertices(loop)[std::size_t(v)], R);
        continue;
      }
      R.visit_order.push_back(cells[i]);
      ++R.components[k].cells;
      bool first_piece = true;
      for (const auto& [a, b] : driven(sweeps[i], v)) {
        if (have_pos_) {
          // a short straight hop to the next lane is a turn; anything else a transfer
          const Path_tag t = norm3(sub3(a, cur_)) <= 2.5 * rule_.spacing ? Path_tag::turn : Path_tag::transfer;
          if (move_to(a, Path_tag::transfer, t, R) == Move::none) { ++R.unreachable_lanes; continue; }
          if (first_piece) R.cell_transfer_length += R.components[k].path_length - before;
        } else {
          emit(a, Path_tag::lane, R);
          pos_comp_ = k;
        }
        first_piece = false;
        if (norm3(sub3(b, a)) > 0) emit(b, Path_tag::lane, R);
        ++R.lane_count;
        ++R.components[k].lane_pieces;
      }
    }
  }

  void plan(Boustrophedon_result& R) {
    if (!shared_) {
      own_router_ = std::make_unique<Bcd_passage_router>(g_, rule_.clearance);
      cos_a_ = 1;
      sin_a_ = 0;
    }
    router_ = std::make_unique<Bcd_frame_router>(shared_ ? *shared_ : *own_router_, cos_a_, sin_a_);
    space_.emplace(g_, rule_.clearance);
    const std::vector<Bcd_free_part>& parts = space_->parts();
    const std::vector<std::size_t> order = d_.depth_first_order();
    // every lane piece, with the part of the free space that holds it
    std::vector<Cell_pieces> all(d_.cells().size());
    std::vector<std::vector<Vec3d>> anchors(parts.size());  // where a part can be entered
    std::size_t first = parts.size();
    for (std::size_t ci : order) {
      Cell_pieces& cl = all[ci];
      cl.xs = lanes_.positions(ci);
      for (double X : cl.xs) {
        cl.pieces.emplace_back();
        for (const auto& [a, b] : lanes_.pieces(ci, X)) {
          const std::size_t k = space_->part_of(Vec3d{X, 0.5 * (a + b), 0});
          cl.pieces.back().push_back({a, b, k});
          anchors[k].push_back(Vec3d{X, a, 0});
          anchors[k].push_back(Vec3d{X, b, 0});
          if (first == parts.size()) first = k;
          ++R.cells[ci].lanes;
        }
      }
    }
    if (rule_.headland)
      for (std::size_t k = 0; k < parts.size(); ++k)
        for (const auto& loop : space_->parts()[k].loops) anchors[k].insert(anchors[k].end(), loop.begin(), loop.end());
    R.components.assign(parts.size(), Boustrophedon_component{});
    for (std::size_t k = 0; k < parts.size(); ++k) R.components[k].area = parts[k].area;
    if (first == parts.size()) first = 0;
    // the part of the first cell's first lane first (as before, when the free space
    // is in one piece), then always the part nearest to the robot
    std::vector<char> done(parts.size(), 0);
    for (std::size_t it = 0; it < parts.size(); ++it) {
      std::size_t k = first;
      if (it > 0) {
        double best = std::numeric_limits<double>::infinity();
        k = parts.size();
        for (std::size_t j = 0; j < parts.size(); ++j) {
          if (done[j]) continue;
          for (const Vec3d& a : anchors[j]) {
            const double d = norm3(sub3(a, cur_));
            if (d < best) { best = d; k = j; }
          }
        }
        if (k == parts.size()) break;  // the rest hold nothing
      }
      done[k] = 1;
      if (anchors[k].empty()) continue;
      current_ = k;
      R.components[k].order = R.component_order.size();
      R.component_order.push_back(k);
      // the outer headland first; in a tour, the loops round the holes are stops of
      // the tour (driven where the path passes them), else all of them first
      const bool tour = order_ == Boustrophedon_cell_order::tour;
      if (rule_.headland) plan_perimeter(k, 0, tour ? 1 : space_->parts()[k].loops.size(), R);
      plan_lanes(k, order, all, R);
    }
    if (rule_.headland) cover_missed_pockets(R);
    // what the user must know: moves below the clearance, and anything left out
    if (!R.passages.empty()) {
      double len = 0, below = 0, kept = rule_.clearance;
      for (const auto& p : R.passages) { len += p.length; below += p.length_below_clearance; kept = std::min(kept, p.clearance_kept); }
      // unit-free, so that it reads the same whatever the caller's scale
      double total = 0;
      for (const auto& c : R.components) total += c.path_length;
      auto pct = [](double x) {
        char b[32];
        std::snprintf(b, sizeof b, "%.1f %%", 100 * x);
        return std::string(b);
      };
      R.warnings.push_back("the free space at the clearance is in " + std::to_string(parts.size()) + " parts; " +
                           std::to_string(R.passages.size()) + " narrow passages join them (" +
                           pct(len / std::max(total, 1e-300)) + " of the path length, " +
                           pct(below / std::max(total, 1e-300)) + " closer to the boundary than the clearance, down to " +
                           pct(kept / rule_.clearance) + " of it)");
    }
    if (R.unreachable_lanes > 0)
      R.warnings.push_back(std::to_string(R.unreachable_lanes) +
                           " lane pieces or headland loops cannot be reached from the rest of the path, not even "
                           "through a narrow passage; they are not on the path");
  }

  Bcd_lane_rule rule_;
  Bcd_geometry g_;
  Bcd_decomposition d_;
  Bcd_lanes lanes_;
  Boustrophedon_cell_order order_;
  std::optional<Bcd_free_space> space_;
  Bcd_passage_router* shared_;
  double cos_a_, sin_a_;
  std::unique_ptr<Bcd_passage_router> own_router_;
  std::unique_ptr<Bcd_frame_router> router_;
  // the robot while the path is planned: where it is, and the part it covers
  Vec3d cur_{0, 0, 0};
  bool have_pos_ = false;
  std::size_t current_ = 0, pos_comp_ = 0;  // the part being covered, the part the robot is in
  std::vector<Vec3d> hop_;
};

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_BOUSTROPHEDON_PLANNER_H
