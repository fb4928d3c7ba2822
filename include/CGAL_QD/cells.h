// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_CELLS_H
#define CGAL_QD_CELLS_H

/// \file cells.h
/// Eighth stage: the cells, i.e. the connected pieces of the surface minus the
/// critical graph, and the dual graph (zeros as vertices, cells as edges).
///
/// Every critical trajectory is, inside a face, a chord at a level of that face's
/// linear h, so the chords of one face are parallel and cut it into slabs. A cell is
/// a connected set of slabs, glued across edges where their parameter intervals
/// overlap (a trajectory crosses an edge at the same point seen from both faces).
/// The partition is exact: cell areas sum to the surface area up to rounding.

#include <CGAL_QD/critical_graph.h>
#include <CGAL_QD/internal/boundary_loops.h>
#include <CGAL_QD/internal/lane_excess.h>
#include <CGAL_QD/internal/level_set_tracer.h>
#include <CGAL_QD/internal/union_find.h>
#include <CGAL_QD/natural_coordinates.h>

#include <boost/graph/adjacency_list.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <vector>

namespace CGAL_QD {

enum class Cell_kind { strip, ring, cylinder };
inline const char* to_string(Cell_kind k) {
  return k == Cell_kind::strip ? "strip" : k == Cell_kind::ring ? "ring" : "cylinder";
}

/// One slab of a face between two consecutive chord levels.
struct Face_piece {
  int face = -1;
  double lo = -1e300, hi = 1e300; ///< level interval (face's own values)
  int cell = -1;
  double area = 0;
  std::vector<internal::Vec3> polygon;
  /// Mean of the polygon's corners: a point inside the (convex) piece.
  internal::Vec3 centroid() const {
    internal::Vec3 c = internal::Vec3::Zero();
    for (const auto& q : polygon) c += q;
    return polygon.empty() ? c : internal::Vec3(c / double(polygon.size()));
  }
};

struct Cell {
  Cell_kind kind = Cell_kind::strip;
  double area = 0;
  std::vector<int> pieces;
  std::set<int> zeros;           ///< indices into Critical_graph::zeros on its closure
  std::set<int> boundary_loops;  ///< loops it touches along an arc of positive length
  double h_min = 1e300, h_max = -1e300, r_min = 1e300, r_max = -1e300; ///< extent in xi (per sheet)
};

/// Dual multigraph: a vertex per zero, an edge per cell (boost::adjacency_list).
using Dual_graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                         boost::property<boost::edge_index_t, int>>;

struct Cell_decomposition {
  std::vector<Face_piece> pieces;
  std::vector<Cell> cells;
  Dual_graph dual;
  std::vector<int> cells_with_irregular_sides; ///< cells touching other than 1 or 2 zeros
  double total_area = 0;
  std::vector<int> first_piece;  ///< pieces of face f are first_piece[f] .. first_piece[f+1]-1
  /// per face: (level, trajectory index) of each chord of a critical trajectory
  std::vector<std::vector<std::pair<double, int>>> chord_owner;

  /// The piece of face f holding level L (the first one, at a chord), or -1.
  int piece_at(int f, double L) const {
    for (int p = first_piece[f]; p < first_piece[f + 1]; ++p)
      if (L >= pieces[p].lo && L <= pieces[p].hi) return p;
    return -1;
  }
};

namespace internal {

/// Polygon of face f where lo <= h <= hi (Sutherland-Hodgman on the linear h).
inline std::vector<Vec3> slab_polygon(const Mesh_arrays& A, const Natural_coordinates& N, int f, double lo,
                                      double hi) {
  std::vector<Vec3> P;
  std::vector<double> H;
  for (int k = 0; k < 3; ++k) { P.push_back(A.position[A.corner[f][k]]); H.push_back(N.h_at(f, k)); }
  auto clip = [&](double L, bool keep_above) {
    std::vector<Vec3> Q;
    std::vector<double> HQ;
    const std::size_t n = P.size();
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t j = (i + 1) % n;
      bool in_i = keep_above ? H[i] >= L : H[i] <= L;
      bool in_j = keep_above ? H[j] >= L : H[j] <= L;
      if (in_i) { Q.push_back(P[i]); HQ.push_back(H[i]); }
      if (in_i != in_j) {
        double t = (L - H[i]) / (H[j] - H[i]);
        Q.push_back(P[i] + t * (P[j] - P[i]));
        HQ.push_back(L);
      }
    }
    P.swap(Q);
    H.swap(HQ);
  };
  if (lo > -1e299) clip(lo, true);
  if (hi < 1e299 && !P.empty()) clip(hi, false);
  return P;
}

inline double polygon_area(const std::vector<Vec3>& P) {
  Vec3 s = Vec3::Zero();
  for (std::size_t i = 1; i + 1 < P.size(); ++i) s += (P[i] - P[0]).cross(P[i + 1] - P[0]);
  return 0.5 * s.norm();
}

/// Parameter interval [t0, t1] (from corner j) of local edge j of face f where lo <= h <= hi.
inline bool edge_interval(const Natural_coordinates& N, int f, int j, double lo, double hi, double& t0, double& t1) {
  double a = N.h_at(f, j), b = N.h_at(f, (j + 1) % 3);
  if (a == b) {
    if (a < lo || a > hi) return false;
    t0 = 0; t1 = 1;
    return true;
  }
  double ta = (lo - a) / (b - a), tb = (hi - a) / (b - a);
  if (lo < -1e299) ta = b > a ? -1e300 : 1e300;
  if (hi > 1e299) tb = b > a ? 1e300 : -1e300;
  t0 = std::max(0.0, std::min(ta, tb));
  t1 = std::min(1.0, std::max(ta, tb));
  return t1 > t0;
}

} // namespace internal

/// \brief The regular leaf through the middle of a face piece (at the mean of its
/// level interval within the face), traced in one direction. False if the piece is
/// too thin to hold one.
inline bool leaf_through_piece(const internal::Level_set_tracer& tracer, const Natural_coordinates& N,
                               const Face_piece& p, Leaf& leaf) {
  const auto hf = N.h_face(p.face);
  const double lo = std::max(p.lo, std::min({hf[0], hf[1], hf[2]}));
  const double hi = std::min(p.hi, std::max({hf[0], hf[1], hf[2]}));
  const double L = 0.5 * (lo + hi);
  const int j = tracer.exit_edge(p.face, L, -1);
  if (j < 0) return false;
  const double t = tracer.crossing(p.face, j, L);
  leaf.points.push_back(tracer.point_on_edge(p.face, j, t));
  tracer.continue_leaf(leaf, p.face, j, t, L);
  return true;
}

inline Cell_decomposition decompose_into_cells(const internal::Mesh_arrays& A, const Natural_coordinates& N,
                                               const Critical_graph& G, bool closed_leaves_expected) {
  using namespace internal;
  Cell_decomposition D;
  const int nf = A.num_faces();
  std::vector<std::vector<double>> chords(nf);
  D.chord_owner.assign(nf, {});
  for (std::size_t ti = 0; ti < G.trajectories.size(); ++ti)
    for (const auto& s : G.trajectories[ti].leaf.segments) {
      chords[s.face].push_back(s.level);
      D.chord_owner[s.face].emplace_back(s.level, int(ti));
    }
  std::vector<int> first_piece(nf + 1, 0);
  for (int f = 0; f < nf; ++f) {
    auto& c = chords[f];
    std::sort(c.begin(), c.end());
    // a critical leaf traced from both of its ends gives the same chord twice, up to
    // rounding: merge levels closer than a tiny fraction of the face's range of h
    const auto hf = N.h_face(f);
    const double tol = 1e-9 * (std::max({hf[0], hf[1], hf[2]}) - std::min({hf[0], hf[1], hf[2]}));
    c.erase(std::unique(c.begin(), c.end(), [tol](double a, double b) { return b - a <= tol; }), c.end());
    first_piece[f] = int(D.pieces.size());
    std::vector<double> cuts{-1e300};
    cuts.insert(cuts.end(), c.begin(), c.end());
    cuts.push_back(1e300);
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      Face_piece p;
      p.face = f;
      p.lo = cuts[i];
      p.hi = cuts[i + 1];
      p.polygon = slab_polygon(A, N, f, p.lo, p.hi);
      p.area = polygon_area(p.polygon);
      if (p.polygon.size() < 3 || p.area <= 0) continue;
      D.pieces.push_back(std::move(p));
    }
  }
  first_piece[nf] = int(D.pieces.size());
  D.first_piece = first_piece;

  // Glue pieces across edges with overlapping parameter intervals.
  internal::Union_find<int> uf(int(D.pieces.size()));
  const double eps = 1e-12;
  for (int f = 0; f < nf; ++f)
    for (int j = 0; j < 3; ++j) {
      int g = A.neighbor[f][j];
      if (g < f) continue; // border (-1) or done from the other side
      int jj = A.neighbor_edge[f][j];
      // Both sides place a chord's end where h equals its level; recomputing that
      // parameter loses about eps * |h| / |dh| along the edge, large when h is nearly
      // constant on the edge. Overlaps below that are the same point, not a passage.
      auto rounding = [&](int face, int e) {
        double a = N.h_at(face, e), b = N.h_at(face, (e + 1) % 3);
        double d = std::abs(b - a);
        return d > 0 ? 1e-10 * (std::max(std::abs(a), std::abs(b)) / d) : 0.0;
      };
      // (capped: an edge covered by one piece on each side overlaps fully whatever h does)
      const double tol = std::min(0.25, eps + rounding(f, j) + rounding(g, jj));
      for (int p = first_piece[f]; p < first_piece[f + 1]; ++p) {
        double a0, a1;
        if (!edge_interval(N, f, j, D.pieces[p].lo, D.pieces[p].hi, a0, a1)) continue;
        for (int q = first_piece[g]; q < first_piece[g + 1]; ++q) {
          double b0, b1;
          if (!edge_interval(N, g, jj, D.pieces[q].lo, D.pieces[q].hi, b0, b1)) continue;
          // g's parameter runs the other way
          double c0 = 1 - b1, c1 = 1 - b0;
          if (std::min(a1, c1) - std::max(a0, c0) > tol) uf.unite(p, q);
        }
      }
    }
  std::map<int, int> cell_of_root;
  for (std::size_t p = 0; p < D.pieces.size(); ++p) {
    int r = uf.find(int(p));
    auto it = cell_of_root.find(r);
    if (it == cell_of_root.end()) {
      it = cell_of_root.emplace(r, int(D.cells.size())).first;
      D.cells.emplace_back();
    }
    D.pieces[p].cell = it->second;
    Cell& c = D.cells[it->second];
    c.pieces.push_back(int(p));
    c.area += D.pieces[p].area;
    D.total_area += D.pieces[p].area;
  }
  // Boundary arcs, zeros on the closure, extents.
  std::vector<int> loop_of_edge(A.num_edges(), -1);
  {
    auto loops = boundary_loops(A, is_planar_z(A));
    for (std::size_t l = 0; l < loops.size(); ++l)
      for (int e : loops[l].edges) loop_of_edge[e] = int(l);
  }
  std::map<int, int> zero_index;
  for (std::size_t z = 0; z < G.zeros.size(); ++z) zero_index[G.zeros[z].vertex] = int(z);
  for (auto& p : D.pieces) {
    Cell& c = D.cells[p.cell];
    for (int j = 0; j < 3; ++j) {
      double t0, t1;
      if (A.neighbor[p.face][j] < 0 && edge_interval(N, p.face, j, p.lo, p.hi, t0, t1) && t1 - t0 > eps)
        c.boundary_loops.insert(loop_of_edge[A.edge_id[p.face][j]]);
      int v = A.corner[p.face][j];
      auto it = zero_index.find(v);
      double hv = N.h_at(p.face, j);
      if (it != zero_index.end() && hv >= p.lo && hv <= p.hi) c.zeros.insert(it->second);
      c.h_min = std::min(c.h_min, std::max(p.lo, hv));
      c.h_max = std::max(c.h_max, std::min(p.hi, hv));
      c.r_min = std::min(c.r_min, N.r_at(p.face, j));
      c.r_max = std::max(c.r_max, N.r_at(p.face, j));
    }
  }
  // Kind: follow the regular leaf through the middle of the cell's largest piece. A
  // leaf that closes makes a ring (touching a boundary loop) or a cylinder; one that
  // runs into the boundary makes a strip.
  std::vector<char> no_zero(A.num_vertices(), 0);
  Level_set_tracer tracer(A, N, no_zero);
  tracer.snap_to_zeros = false;
  for (std::size_t i = 0; i < D.cells.size(); ++i) {
    Cell& c = D.cells[i];
    int largest = *std::max_element(c.pieces.begin(), c.pieces.end(),
                                    [&](int a, int b) { return D.pieces[a].area < D.pieces[b].area; });
    Leaf leaf;
    bool closes = closed_leaves_expected;
    if (leaf_through_piece(tracer, N, D.pieces[largest], leaf)) closes = leaf.end == Leaf_end::closed;
    c.kind = !closes ? Cell_kind::strip : c.boundary_loops.empty() ? Cell_kind::cylinder : Cell_kind::ring;
  }
  // Dual graph: a cell joins the zeros on its two sides.
  D.dual = Dual_graph(G.zeros.size());
  for (std::size_t i = 0; i < D.cells.size(); ++i) {
    const auto& z = D.cells[i].zeros;
    if (z.size() == 2) boost::add_edge(*z.begin(), *z.rbegin(), int(i), D.dual);
    else if (z.size() == 1) boost::add_edge(*z.begin(), *z.begin(), int(i), D.dual);
    else D.cells_with_irregular_sides.push_back(int(i));
  }
  return D;
}

/// \brief How many more lanes than the area needs whole leaves of the horizontal
/// foliation would take in the cells (internal/lane_excess.h: 40 bands of Im xi per
/// cell): about 1 when the leaves are evenly spaced along each of them. Ranks candidate
/// differentials (a closed surface's Strebel forms) before their lanes are traced.
inline double cell_lane_excess(const internal::Mesh_arrays& A, const Natural_coordinates& N,
                               const Cell_decomposition& D) {
  constexpr std::size_t bands = 40;
  std::vector<internal::Banded_gradient> pieces;
  pieces.reserve(D.pieces.size());
  for (const Face_piece& p : D.pieces) {
    if (p.cell < 0) continue;
    const Cell& c = D.cells[p.cell];
    const std::array<double, 3> h = N.h_face(p.face);
    const double level = std::clamp((h[0] + h[1] + h[2]) / 3, p.lo, p.hi);
    const double t = c.h_max > c.h_min ? (level - c.h_min) / (c.h_max - c.h_min) : 0.0;
    const std::size_t band = std::min(bands - 1, std::size_t(std::clamp(t, 0.0, 1.0) * bands));
    pieces.push_back({A.gradient(p.face, h).norm(), p.area, std::size_t(p.cell) * bands + band});
  }
  return internal::lane_excess(pieces);
}

} // namespace CGAL_QD

#endif // CGAL_QD_CELLS_H
