// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_LEVEL_SET_TRACER_H
#define CGAL_QD_INTERNAL_LEVEL_SET_TRACER_H

// Traces one level set of the piecewise-linear height h = Im xi across the cut mesh.
// A vertex whose value equals the level counts as "above" (simulation of
// simplicity), so a level through a vertex is followed without getting stuck.

#include <CGAL_QD/internal/mesh_arrays.h>
#include <CGAL_QD/natural_coordinates.h>

#include <algorithm>
#include <vector>

namespace CGAL_QD {

/// How a traced trajectory ends.
enum class Leaf_end { boundary, zero, closed, bound_reached, stuck };

inline const char* to_string(Leaf_end e) {
  switch (e) {
    case Leaf_end::boundary: return "boundary";
    case Leaf_end::zero: return "zero";
    case Leaf_end::closed: return "loop";
    case Leaf_end::bound_reached: return "bound_reached";
    case Leaf_end::stuck: return "stuck";
  }
  return "stuck";
}

/// The part of a leaf inside one face: a chord of the face at level `level` (in the
/// face's own wedge values), from (edge_in, t_in) to (edge_out, t_out); edge -1 means
/// the chord starts or ends at corner `corner` (a zero).
struct Leaf_segment {
  int face = -1;
  double level = 0;
  int edge_in = -1, edge_out = -1;
  double t_in = 0, t_out = 0;
  int corner_in = -1, corner_out = -1;
};

struct Leaf {
  std::vector<internal::Vec3> points;
  std::vector<Leaf_segment> segments;
  Leaf_end end = Leaf_end::stuck;
  int end_edge = -1;   ///< boundary: the border edge hit
  int end_zero = -1;   ///< zero: the vertex reached
  double length = 0;
  double closure_gap = 0; ///< closed: distance between the start and the end of the turn
};

namespace internal {

inline double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

class Level_set_tracer {
public:
  Level_set_tracer(const Mesh_arrays& A, const Natural_coordinates& N, const std::vector<char>& is_zero_vertex)
      : A_(A), N_(N), zero_(is_zero_vertex) {}

  std::size_t max_steps = 0;       ///< 0: 4 * faces + 100
  double max_length = 0;           ///< 0: unbounded (the step bound still holds)
  bool snap_to_zeros = true;       ///< end when the level passes within `snap_distance` of a zero
  int only_zero = -1;              ///< if >= 0, the only zero vertex that ends a leaf
  double snap_distance = 0;        ///< 0: a quarter of the mean edge length

  static bool above(double v, double L) { return v >= L; }

  /// Exit edge of face f at level L other than `entry` (-1 for none), or -1.
  int exit_edge(int f, double L, int entry) const {
    for (int j = 0; j < 3; ++j) {
      if (j == entry) continue;
      if (above(N_.h_at(f, j), L) != above(N_.h_at(f, (j + 1) % 3), L)) return j;
    }
    return -1;
  }
  double crossing(int f, int j, double L) const {
    double a = N_.h_at(f, j) - L, b = N_.h_at(f, (j + 1) % 3) - L;
    return a == b ? 0.5 : a / (a - b);
  }
  Vec3 point_on_edge(int f, int j, double t) const {
    return (1 - t) * A_.position[A_.corner[f][j]] + t * A_.position[A_.corner[f][(j + 1) % 3]];
  }

  /// Continues a leaf that has just reached local edge j of face f at parameter t,
  /// level L (in f's values), moving into the neighbour. `start` marks the first
  /// crossing, for closing detection.
  void continue_leaf(Leaf& leaf, int f, int j, double t, double L) const {
    const std::size_t bound = max_steps ? max_steps : 4 * std::size_t(A_.num_faces()) + 100;
    const double snap = snap_distance > 0 ? snap_distance : 0.25 * A_.mean_edge_length;
    const int f0 = f, j0 = j;
    const double t0 = t;
    // A discrete leaf that crosses a cut continues at the level read off the other
    // side; where that differs from its own (the levels settled at a zero) it can be
    // drawn onto a cycle that misses its start, and would go round it to the step bound
    // (a genus-4 surface: one lane 550 times the length of its loop). Brent's cycle
    // detection on the crossings ends it at a checkpoint on the cycle instead.
    struct Checkpoint { int f = -1, j = -1; double t = 0, length = 0; std::size_t points = 0, segments = 0; } cp;
    std::size_t power = 1, since_checkpoint = 0;
    for (std::size_t step = 0; step < bound; ++step) {
      int g = A_.neighbor[f][j];
      if (g < 0) {
        leaf.end = Leaf_end::boundary;
        leaf.end_edge = A_.edge_id[f][j];
        return;
      }
      int jj = A_.neighbor_edge[f][j];
      double tg = 1 - t;
      double Lg = L;
      if (N_.cut_edge[A_.edge_id[f][j]])
        Lg = (1 - tg) * N_.h_at(g, jj) + tg * N_.h_at(g, (jj + 1) % 3);
      const int out = exit_edge(g, Lg, jj);
      const Vec3 q_in = point_on_edge(g, jj, tg);
      // A zero among g's corners that the chord passes within `snap` of ends a critical
      // leaf there (not in the first rings of the start, or a prong would end at its
      // own zero).
      if (snap_to_zeros && leaf.length > 2 * A_.mean_edge_length) {
        const Vec3 q_out = out >= 0 ? point_on_edge(g, out, crossing(g, out, Lg)) : q_in;
        for (int k = 0; k < 3; ++k) {
          int v = A_.corner[g][k];
          if (!zero_[v] || (only_zero >= 0 && v != only_zero)) continue;
          if (distance_to_segment(A_.position[v], q_in, q_out) < snap) {
            leaf.segments.push_back({g, N_.h_at(g, k), jj, -1, tg, 0, -1, k});
            leaf.length += (A_.position[v] - q_in).norm();
            leaf.points.push_back(A_.position[v]);
            leaf.end = Leaf_end::zero;
            leaf.end_zero = v;
            return;
          }
        }
      }
      if (out < 0) {
        leaf.end = Leaf_end::stuck;
        return;
      }
      double to = crossing(g, out, Lg);
      Vec3 q = point_on_edge(g, out, to);
      leaf.segments.push_back({g, Lg, jj, out, tg, to, -1, -1});
      leaf.length += (q - leaf.points.back()).norm();
      leaf.points.push_back(q);
      f = g; j = out; t = to; L = Lg;
      // Back at the first crossed edge: the leaf has made one turn. On an exact closed
      // leaf t == t0; a discrete one misses by a little and would spiral, so one turn ends it.
      if (f == f0 && j == j0) {
        leaf.end = Leaf_end::closed;
        leaf.closure_gap = std::abs(t - t0) * (A_.position[A_.corner[f][j]] - A_.position[A_.corner[f][(j + 1) % 3]]).norm();
        return;
      }
      if (f == cp.f && j == cp.j && std::abs(t - cp.t) < 1e-7) {
        leaf.points.resize(cp.points);
        leaf.segments.resize(cp.segments);
        leaf.length = cp.length;
        leaf.end = Leaf_end::bound_reached;
        return;
      }
      if (++since_checkpoint == power) {
        power *= 2;
        since_checkpoint = 0;
        cp = {f, j, t, leaf.length, leaf.points.size(), leaf.segments.size()};
      }
      if (max_length > 0 && leaf.length > max_length) break;
    }
    leaf.end = Leaf_end::bound_reached;
  }

private:
  const Mesh_arrays& A_;
  const Natural_coordinates& N_;
  const std::vector<char>& zero_;
};

} // namespace internal
} // namespace CGAL_QD

#endif
