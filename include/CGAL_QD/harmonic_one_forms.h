// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_HARMONIC_ONE_FORMS_H
#define CGAL_QD_HARMONIC_ONE_FORMS_H

/// \file harmonic_one_forms.h
/// Second stage: harmonic one-forms (DESIGN.md §3, paper Algorithms 2-3).
///
/// * genus 0 with b >= 2 boundary loops: exact forms du_k, u_k harmonic, 1 on
///   loop k and 0 on every other loop, for the b-1 loops other than the outer one
///   (any choice spans the same space, so which loop is "outer" does not matter);
///   all from one factorization.
/// * disk: there is no holomorphic form on its double; the substitute is du for the
///   harmonic u = 0 / 1 on two opposite boundary arcs with zero Neumann data on the
///   two others — the real part of the conformal map to a rectangle with four
///   boundary corners (doc/forms.md).
/// * closed genus g: a cohomology basis from a tree-cotree homology basis
///   (Boost.Graph BFS), projected onto harmonic forms by one Laplacian solve each.
///   Each form has integer periods (0 or 1) on the generator loops.

#include <CGAL_QD/cotangent_laplacian.h>
#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/internal/lane_excess.h>
#include <CGAL_QD/internal/boundary_loops.h>
#include <CGAL_QD/internal/mesh_arrays.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

namespace CGAL_QD {

enum class One_form_kind { exact_dirichlet, disk_rectangle, closed_cohomology };

/// \brief Harmonic one-forms on the mesh arrays.
struct Harmonic_one_forms {
  One_form_kind kind = One_form_kind::exact_dirichlet;
  std::vector<internal::Array_loop> loops;      ///< boundary loops (empty when closed)
  std::vector<int> form_loop;                   ///< exact forms: the loop where u_k = 1
  std::vector<std::vector<double>> potential;   ///< exact forms: u_k per vertex
  std::vector<std::vector<double>> edge_value;  ///< omega_k on edge e, oriented edge_vertices[e][0] -> [1]
  std::vector<std::vector<internal::Vec3>> face_gradient; ///< the constant covector of omega_k on each face
  Eigen::MatrixXd flux;            ///< exact forms: flux(k, m) of u_k through loop m (outward conormal)
  std::vector<std::array<int, 4>> disk_corners; ///< disk: the four corner vertices
  /// disk, corners chosen automatically: the lane excess (`internal::lane_spread`)
  /// of each candidate corner set tried; the one with the smallest is used
  std::vector<double> disk_corner_spreads;
  /// disk, corners chosen automatically: the candidate corner sets, as indices into
  /// `loops[0].vertices`, in the order of `disk_corner_spreads`
  std::vector<std::array<int, 4>> disk_corner_sets;
  std::vector<std::vector<int>> generator_loops; ///< closed: the 2g homology generators (vertex cycles)
  std::size_t negative_cotangent_edges = 0;

  std::size_t size() const { return face_gradient.size(); }
};

namespace internal {

inline void edge_values_from_potential(const Mesh_arrays& A, const std::vector<double>& u, std::vector<double>& ev) {
  ev.resize(A.num_edges());
  for (int e = 0; e < A.num_edges(); ++e) ev[e] = u[A.edge_vertices[e][1]] - u[A.edge_vertices[e][0]];
}

/// Value of the edge 1-form on local edge j of face f, oriented corner j -> j+1.
inline double oriented_edge_value(const Mesh_arrays& A, const std::vector<double>& ev, int f, int j) {
  int e = A.edge_id[f][j];
  return A.edge_vertices[e][0] == A.corner[f][j] ? ev[e] : -ev[e];
}

inline std::vector<Vec3> face_gradients_of_closed_form(const Mesh_arrays& A, const std::vector<double>& ev) {
  std::vector<Vec3> g(A.num_faces());
  for (int f = 0; f < A.num_faces(); ++f) {
    double w01 = oriented_edge_value(A, ev, f, 0);
    double w20 = oriented_edge_value(A, ev, f, 2);
    g[f] = A.gradient(f, {0.0, w01, -w20});
  }
  return g;
}

/// Flux of u through each boundary loop: sum over the loop's vertices of (L u)_v.
inline Eigen::VectorXd loop_fluxes(const Mesh_arrays& A, const Cotangent_weights& W, const std::vector<double>& u,
                                   const std::vector<Array_loop>& loops) {
  std::vector<double> Lu(A.num_vertices(), 0.0);
  for (int e = 0; e < A.num_edges(); ++e) {
    int a = A.edge_vertices[e][0], b = A.edge_vertices[e][1];
    double d = W.edge_weight[e] * (u[a] - u[b]);
    Lu[a] += d;
    Lu[b] -= d;
  }
  Eigen::VectorXd F(loops.size());
  for (std::size_t m = 0; m < loops.size(); ++m) {
    double s = 0;
    for (int v : loops[m].vertices) s += Lu[v];
    F[m] = s;
  }
  return F;
}

/// Interior angle of the surface at a boundary vertex: the sum of its faces' corner angles.
inline double interior_angle(const Mesh_arrays& A, int v) {
  double ang = 0;
  for (int f : A.vertex_faces[v]) ang += corner_angle(A, f, corner_of(A, f, v));
  return ang;
}

/// Interior angle deviation |pi - angle| at every vertex of the loop.
inline std::vector<double> loop_turns(const Mesh_arrays& A, const Array_loop& L) {
  std::vector<double> turn(L.vertices.size(), 0.0);
  for (std::size_t i = 0; i < L.vertices.size(); ++i) turn[i] = std::abs(M_PI - interior_angle(A, L.vertices[i]));
  return turn;
}

/// The four sharpest turns of the loop, if it has four clear corners (above 20°).
inline bool sharpest_four_corners(const Mesh_arrays& A, const Array_loop& L, std::array<int, 4>& pick) {
  const int n = int(L.vertices.size());
  const std::vector<double> turn = loop_turns(A, L);
  std::vector<int> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  std::partial_sort(idx.begin(), idx.begin() + 4, idx.end(), [&](int a, int b) { return turn[a] > turn[b]; });
  if (turn[idx[3]] <= 20.0 * M_PI / 180.0) return false;
  pick = {idx[0], idx[1], idx[2], idx[3]};
  std::sort(pick.begin(), pick.end());
  return true;
}

/// The loop vertices at quarter arc lengths.
inline std::array<int, 4> quarter_arc_corners(const Mesh_arrays& A, const Array_loop& L) {
  const int n = int(L.vertices.size());
  std::vector<double> s(n + 1, 0.0);
  for (int i = 0; i < n; ++i) s[i + 1] = s[i] + (A.position[L.vertices[(i + 1) % n]] - A.position[L.vertices[i]]).norm();
  std::array<int, 4> pick;
  for (int q = 0; q < 4; ++q) pick[q] = int(std::lower_bound(s.begin(), s.end(), s[n] * q / 4.0) - s.begin()) % n;
  for (int q = 1; q < 4; ++q)
    if (pick[q] <= pick[q - 1]) pick[q] = std::min(n - 4 + q, pick[q - 1] + 1);
  return pick;
}

/// The loop vertices nearest to the corners of the smallest-area rectangle that
/// encloses the loop (in its best-fitting plane): a field that is roughly a
/// quadrilateral gets the rectangle map that is nearly affine on it, whatever the
/// small turns of its outline. False if two corners fall on one vertex.
inline bool enclosing_rectangle_corners(const Mesh_arrays& A, const Array_loop& L, std::array<int, 4>& pick) {
  const int n = int(L.vertices.size());
  Vec3 mean = Vec3::Zero();
  for (int v : L.vertices) mean += A.position[v];
  mean /= double(n);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int v : L.vertices) cov += (A.position[v] - mean) * (A.position[v] - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Vec3 ax = es.eigenvectors().col(2), ay = es.eigenvectors().col(1); // the two largest spreads
  std::vector<Eigen::Vector2d> q(n);
  for (int i = 0; i < n; ++i) q[i] = {(A.position[L.vertices[i]] - mean).dot(ax), (A.position[L.vertices[i]] - mean).dot(ay)};
  // The smallest enclosing rectangle has a side along an edge of the convex hull;
  // every loop edge direction is a superset of those, and loops are short.
  double best_area = std::numeric_limits<double>::infinity();
  std::array<Eigen::Vector2d, 4> rect;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector2d d = q[(i + 1) % n] - q[i];
    if (d.norm() <= 0) continue;
    d.normalize();
    const Eigen::Vector2d e(-d.y(), d.x());
    double lo0 = 1e300, hi0 = -1e300, lo1 = 1e300, hi1 = -1e300;
    for (const auto& p : q) {
      lo0 = std::min(lo0, p.dot(d)); hi0 = std::max(hi0, p.dot(d));
      lo1 = std::min(lo1, p.dot(e)); hi1 = std::max(hi1, p.dot(e));
    }
    const double area = (hi0 - lo0) * (hi1 - lo1);
    if (area < best_area) {
      best_area = area;
      rect = {lo0 * d + lo1 * e, hi0 * d + lo1 * e, hi0 * d + hi1 * e, lo0 * d + hi1 * e};
    }
  }
  if (!std::isfinite(best_area)) return false;
  for (int c = 0; c < 4; ++c) {
    int best = 0;
    for (int i = 1; i < n; ++i)
      if ((q[i] - rect[c]).squaredNorm() < (q[best] - rect[c]).squaredNorm()) best = i;
    pick[c] = best;
  }
  std::sort(pick.begin(), pick.end());
  return std::adjacent_find(pick.begin(), pick.end()) == pick.end();
}

/// Shortest-path lengths along the mesh edges (Boost.Graph's Dijkstra): a cheap
/// intrinsic distance, exact enough to find the ends of a domain.
class Edge_path_distances {
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                      boost::property<boost::edge_weight_t, double>>;
  Graph graph_;

public:
  explicit Edge_path_distances(const Mesh_arrays& A) : graph_(A.num_vertices()) {
    for (const auto& e : A.edge_vertices)
      boost::add_edge(e[0], e[1], (A.position[e[0]] - A.position[e[1]]).norm(), graph_);
  }
  std::vector<double> from(int source) const {
    std::vector<double> d(boost::num_vertices(graph_));
    boost::dijkstra_shortest_paths(
        graph_, boost::vertex(source, graph_),
        boost::distance_map(boost::make_iterator_property_map(d.begin(), boost::get(boost::vertex_index, graph_))));
    return d;
  }
};

/// The loop index farthest from `d`'s source.
inline int farthest_loop_vertex(const Array_loop& L, const std::vector<double>& d) {
  int far = 0;
  for (int i = 1; i < int(L.vertices.size()); ++i)
    if (d[L.vertices[i]] > d[L.vertices[far]]) far = i;
  return far;
}

/// The boundary arc at one end `e` of the domain, as two loop indices: the sharpest
/// convex turns (above 20°) within `window` arc length on either side; when `e`
/// is such a corner itself, the arc runs from it to the side's corner that lies
/// farther from the other end (`from_other`), so that the arc faces away from it.
inline std::array<int, 2> end_arc(const Mesh_arrays& A, const Array_loop& L, const std::vector<double>& s,
                                  int e, double window, const std::vector<double>& from_other) {
  const int n = int(L.vertices.size());
  const double sharp = 20.0 * M_PI / 180.0;
  auto arc_length = [&](int i, int j) { // forward from i to j
    const double d = s[j] - s[i];
    return d >= 0 ? d : d + s[n];
  };
  auto sharpest_side = [&](int dir) {
    int best = -1, halfway = e;
    double best_turn = sharp;
    for (int k = 1; k < n / 2; ++k) {
      const int i = ((e + dir * k) % n + n) % n;
      const double along = dir > 0 ? arc_length(e, i) : arc_length(i, e);
      if (along > window) break;
      if (along <= 0.5 * window) halfway = i;
      const double turn = M_PI - interior_angle(A, L.vertices[i]);
      if (turn > best_turn) { best_turn = turn; best = i; }
    }
    return best >= 0 ? best : halfway;
  };
  const int before = sharpest_side(-1), after = sharpest_side(+1);
  if (M_PI - interior_angle(A, L.vertices[e]) > sharp)
    return {e, from_other[L.vertices[before]] > from_other[L.vertices[after]] ? before : after};
  return {before, after};
}

/// Corners that put the two ends of the domain on the rectangle map's fixed arcs,
/// so that the leaves run along its length: along the arms of an L- or C-shaped
/// field, where the map across them fans out from the reflex corners. The ends are
/// the two boundary vertices of a double-sweep diameter of the edge graph. False
/// if the arcs are not four distinct corners.
inline bool domain_end_corners(const Mesh_arrays& A, const Array_loop& L, std::array<int, 4>& pick) {
  const int n = int(L.vertices.size());
  std::vector<double> s(n + 1, 0.0);
  for (int i = 0; i < n; ++i) s[i + 1] = s[i] + (A.position[L.vertices[(i + 1) % n]] - A.position[L.vertices[i]]).norm();
  const Edge_path_distances distances(A);
  const int a = farthest_loop_vertex(L, distances.from(L.vertices[0]));
  const std::vector<double> from_a = distances.from(L.vertices[a]);
  const int b = farthest_loop_vertex(L, from_a);
  const std::vector<double> from_b = distances.from(L.vertices[b]);
  const double window = s[n] / 8.0;
  const std::array<int, 2> at_a = end_arc(A, L, s, a, window, from_b), at_b = end_arc(A, L, s, b, window, from_a);
  pick = {at_a[0], at_a[1], at_b[0], at_b[1]};
  std::sort(pick.begin(), pick.end());
  return std::adjacent_find(pick.begin(), pick.end()) == pick.end();
}

/// The rectangle map's boundary data: u = 0 on the arc [c0, c1], 1 on [c2, c3]
/// (fixed), zero Neumann data on the two other arcs. The corners are in the loop's
/// cyclic order; an arc may pass the loop's first vertex.
inline void rectangle_map_boundary(const Array_loop& L, const std::array<int, 4>& c, int nv, std::vector<char>& fixed,
                                   std::vector<double>& val) {
  val.assign(nv, 0.0);
  const int n = int(L.vertices.size());
  auto arc = [&](int from, int to, double value) {
    for (int i = from;; i = (i + 1) % n) {
      fixed[L.vertices[i]] = 1;
      val[L.vertices[i]] = value;
      if (i == to) break;
    }
  };
  arc(c[0], c[1], 0.0);
  arc(c[2], c[3], 1.0);
}

/// Candidate corner sets of a disk, each four increasing indices into L.vertices:
/// the enclosing rectangle's, the domain's two ends, the four sharpest turns, the
/// quarter arc lengths.
inline std::vector<std::array<int, 4>> disk_corner_candidates(const Mesh_arrays& A, const Array_loop& L) {
  if (L.vertices.size() < 4) throw invalid_input("the disk's boundary has fewer than four vertices");
  std::vector<std::array<int, 4>> c;
  std::array<int, 4> pick;
  if (enclosing_rectangle_corners(A, L, pick)) c.push_back(pick);
  if (domain_end_corners(A, L, pick)) c.push_back(pick);
  if (sharpest_four_corners(A, L, pick)) c.push_back(pick);
  c.push_back(quarter_arc_corners(A, L));
  std::sort(c.begin(), c.end());
  c.erase(std::unique(c.begin(), c.end()), c.end());
  return c;
}

/// How many more lanes than the area needs a rectangle map would take
/// (internal/lane_excess.h), over 40 bands of u. (The ratio of |grad u|'s percentiles
/// over the whole disk, used before, also counts the change of spacing from one lane
/// to the next, which costs nothing, and chose worse on the four-hole domain and on
/// C-shaped fields.)
inline double lane_spread(const Mesh_arrays& A, const std::vector<double>& u) {
  constexpr int bands = 40;
  std::vector<Banded_gradient> pieces(A.num_faces());
  for (int f = 0; f < A.num_faces(); ++f) {
    const std::array<double, 3> uf = {u[A.corner[f][0]], u[A.corner[f][1]], u[A.corner[f][2]]};
    pieces[f] = {A.gradient(f, uf).norm(), A.area[f],
                 std::size_t(std::clamp(int(std::floor((uf[0] + uf[1] + uf[2]) / 3.0 * bands)), 0, bands - 1))};
  }
  return lane_excess(pieces);
}

/// Tree-cotree (Eppstein): a BFS spanning tree of the vertices, a BFS spanning tree
/// of the faces across edges not in the first tree; the 2g remaining edges close
/// the homology generators.
struct Tree_cotree {
  std::vector<int> vertex_parent_edge; // -1 at the root
  std::vector<char> in_tree, in_cotree;
  std::vector<int> face_order;          // BFS order of the cotree
  std::vector<int> face_parent_edge;    // cotree edge to the parent face, -1 at the root
  std::vector<int> generators;          // edges in neither tree
};

/// Records the tree edge by which BFS discovers each vertex (and, optionally, the order).
struct Bfs_tree_recorder : boost::default_bfs_visitor {
  std::vector<int>* parent_edge = nullptr;
  std::vector<int>* order = nullptr;
  template <class Edge, class G>
  void tree_edge(Edge e, const G& g) const {
    (*parent_edge)[boost::target(e, g)] = boost::get(boost::edge_index, g, e);
  }
  template <class V, class G>
  void discover_vertex(V v, const G&) const {
    if (order) order->push_back(int(v));
  }
};

inline Tree_cotree tree_cotree(const Mesh_arrays& A) {
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                      boost::property<boost::edge_index_t, int>>;
  Tree_cotree T;
  const int nv = A.num_vertices(), nf = A.num_faces(), ne = A.num_edges();
  T.in_tree.assign(ne, 0);
  T.in_cotree.assign(ne, 0);
  T.vertex_parent_edge.assign(nv, -1);
  T.face_parent_edge.assign(nf, -1);

  {
    Graph G(nv);
    for (int e = 0; e < ne; ++e) boost::add_edge(A.edge_vertices[e][0], A.edge_vertices[e][1], e, G);
    Bfs_tree_recorder vis;
    vis.parent_edge = &T.vertex_parent_edge;
    boost::breadth_first_search(G, boost::vertex(0, G), boost::visitor(vis));
    for (int v = 0; v < nv; ++v)
      if (T.vertex_parent_edge[v] >= 0) T.in_tree[T.vertex_parent_edge[v]] = 1;
  }
  {
    Graph D(nf);
    for (int e = 0; e < ne; ++e)
      if (!T.in_tree[e] && A.edge_faces[e][0] >= 0 && A.edge_faces[e][1] >= 0)
        boost::add_edge(A.edge_faces[e][0], A.edge_faces[e][1], e, D);
    Bfs_tree_recorder vis;
    vis.parent_edge = &T.face_parent_edge;
    vis.order = &T.face_order;
    boost::breadth_first_search(D, boost::vertex(0, D), boost::visitor(vis));
    for (int f = 0; f < nf; ++f)
      if (T.face_parent_edge[f] >= 0) T.in_cotree[T.face_parent_edge[f]] = 1;
  }
  for (int e = 0; e < ne; ++e)
    if (!T.in_tree[e] && !T.in_cotree[e]) T.generators.push_back(e);
  return T;
}

/// The closed 1-form equal to 1 on generator edge `g`, 0 on the other generators and
/// on the tree; cotree edges are solved leaf to root so every face sums to zero.
inline std::vector<double> cohomology_form(const Mesh_arrays& A, const Tree_cotree& T, int g) {
  std::vector<double> ev(A.num_edges(), 0.0);
  ev[g] = 1.0;
  for (auto it = T.face_order.rbegin(); it != T.face_order.rend(); ++it) {
    int f = *it, pe = T.face_parent_edge[f];
    if (pe < 0) continue;
    double sum = 0;
    int jp = -1;
    for (int j = 0; j < 3; ++j) {
      if (A.edge_id[f][j] == pe) { jp = j; continue; }
      sum += oriented_edge_value(A, ev, f, j);
    }
    // oriented value on jp must be -sum
    ev[pe] = (A.edge_vertices[pe][0] == A.corner[f][jp]) ? -sum : sum;
  }
  return ev;
}

/// Vertex cycle of the generator through edge g: tree path, g, tree path back.
inline std::vector<int> generator_loop(const Mesh_arrays& A, const Tree_cotree& T, int g) {
  auto path_to_root = [&](int v) {
    std::vector<int> p{v};
    for (int guard = 0; guard < A.num_vertices() && T.vertex_parent_edge[v] >= 0; ++guard) {
      int e = T.vertex_parent_edge[v];
      v = A.edge_vertices[e][0] == v ? A.edge_vertices[e][1] : A.edge_vertices[e][0];
      p.push_back(v);
    }
    return p;
  };
  std::vector<int> a = path_to_root(A.edge_vertices[g][0]), b = path_to_root(A.edge_vertices[g][1]);
  while (a.size() > 1 && b.size() > 1 && a[a.size() - 2] == b[b.size() - 2]) { a.pop_back(); b.pop_back(); }
  // a = v0 ... lca, b = v1 ... lca; the cycle is v0, v1 ... lca ... a[1] (then back to v0)
  std::vector<int> loop{a[0]};
  loop.insert(loop.end(), b.begin(), b.end());
  for (std::size_t i = a.size() - 1; i-- > 1;) loop.push_back(a[i]);
  return loop;
}

} // namespace internal

/// \brief Options of `compute_harmonic_one_forms()`.
struct Harmonic_one_form_options {
  /// Disk only: indices (into the boundary loop's vertices, increasing) of the four
  /// rectangle corners; empty = chosen automatically.
  std::vector<int> disk_corners;
  /// Disk only, when `disk_corners` is empty: four points (x, y, z) whose nearest
  /// boundary-loop vertices are the corners, in the boundary's order (counterclockwise
  /// on a planar mesh); u = 0 from the first to the second, 1 from the third to the
  /// fourth, so the leaves Im xi = const run from the first side to the third. For a
  /// rectangle's own corners (the flat foliation's enclosure): no candidate is tried,
  /// one solve instead of one per candidate and one more.
  std::vector<std::array<double, 3>> disk_corner_points;
};

/// \brief Computes the harmonic one-forms of an indexed mesh whose topology is
/// `num_loops` boundary loops and genus `genus` (see `compute_topology()`).
template <class SparseSolver = Default_sparse_solver>
Harmonic_one_forms compute_harmonic_one_forms(const internal::Mesh_arrays& A, long genus,
                                              const Harmonic_one_form_options& opt = {},
                                              SparseSolver solver = SparseSolver()) {
  using namespace internal;
  Harmonic_one_forms H;
  const Cotangent_weights W = cotangent_weights(A);
  H.negative_cotangent_edges = W.negative;
  H.loops = boundary_loops(A, is_planar_z(A));
  const int nv = A.num_vertices();

  if (H.loops.empty()) {
    if (genus < 1)
      throw unsupported_topology("a closed surface of genus 0 (a sphere) has no harmonic one-form");
    H.kind = One_form_kind::closed_cohomology;
    Tree_cotree T = tree_cotree(A);
    if (long(T.generators.size()) != 2 * genus)
      throw numerical_failure("tree-cotree found " + std::to_string(T.generators.size()) +
                              " generators, expected 2g = " + std::to_string(2 * genus));
    std::vector<char> fixed(nv, 0);
    fixed[0] = 1; // the Laplacian of a closed surface is singular: pin one vertex
    Dirichlet_solver<SparseSolver> D(A, W, fixed, solver);
    for (int g : T.generators) {
      std::vector<double> ev = cohomology_form(A, T, g);
      // harmonic projection: omega - df with L f = -sum_w w_vw omega(v->w)
      std::vector<double> rhs(nv, 0.0);
      for (int e = 0; e < A.num_edges(); ++e) {
        double w = W.edge_weight[e] * ev[e];
        rhs[A.edge_vertices[e][0]] -= w;
        rhs[A.edge_vertices[e][1]] += w;
      }
      std::vector<double> fpot = D.solve_rhs(rhs);
      for (int e = 0; e < A.num_edges(); ++e) ev[e] -= fpot[A.edge_vertices[e][1]] - fpot[A.edge_vertices[e][0]];
      H.face_gradient.push_back(face_gradients_of_closed_form(A, ev));
      H.edge_value.push_back(std::move(ev));
      H.generator_loops.push_back(generator_loop(A, T, g));
    }
    return H;
  }

  if (genus != 0)
    throw unsupported_topology("open surfaces of genus " + std::to_string(genus) + " are not supported");

  std::vector<char> fixed(nv, 0);
  std::vector<std::vector<double>> boundary_values;
  if (H.loops.size() == 1) {
    H.kind = One_form_kind::disk_rectangle;
    const Array_loop& L = H.loops[0];
    std::array<int, 4> c;
    if (opt.disk_corners.size() == 4) {
      for (int q = 0; q < 4; ++q) c[q] = opt.disk_corners[q];
      if (!std::is_sorted(c.begin(), c.end()) || c[0] < 0 || c[3] >= int(L.vertices.size()))
        throw invalid_argument("disk corners must be four increasing indices into the boundary loop");
    } else if (!opt.disk_corner_points.empty()) {
      if (opt.disk_corner_points.size() != 4) throw invalid_argument("a disk needs four corner points");
      for (int q = 0; q < 4; ++q) {
        const Vec3 p(opt.disk_corner_points[q][0], opt.disk_corner_points[q][1], opt.disk_corner_points[q][2]);
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < L.vertices.size(); ++i) {
          const double d2 = (A.position[std::size_t(L.vertices[i])] - p).squaredNorm();
          if (d2 < best) { best = d2; c[q] = int(i); }
        }
      }
      // (the loop's cyclic order: u = 0 from the first to the second, 1 from the third to the fourth)
      std::array<int, 4> sorted = c;
      std::rotate(sorted.begin(), std::min_element(sorted.begin(), sorted.end()), sorted.end());
      if (!std::is_sorted(sorted.begin(), sorted.end()) || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
        throw invalid_argument("the four disk corner points must be nearest to four boundary vertices, in the "
                               "boundary's order");
    } else {
      // the candidate whose lanes are most evenly spaced (one more solve each); the
      // first if none has a finite excess
      const std::vector<std::array<int, 4>> candidates = disk_corner_candidates(A, L);
      c = candidates.front();
      double best = std::numeric_limits<double>::infinity();
      for (const std::array<int, 4>& cand : candidates) {
        std::vector<char> fx(nv, 0);
        std::vector<double> val;
        rectangle_map_boundary(L, cand, nv, fx, val);
        Dirichlet_solver<SparseSolver> D(A, W, fx, solver);
        const double spread = lane_spread(A, D.solve(val));
        H.disk_corner_spreads.push_back(spread);
        H.disk_corner_sets.push_back(cand);
        if (spread < best) { best = spread; c = cand; }
      }
    }
    H.disk_corners.push_back({L.vertices[c[0]], L.vertices[c[1]], L.vertices[c[2]], L.vertices[c[3]]});
    std::vector<double> val;
    rectangle_map_boundary(L, c, nv, fixed, val);
    boundary_values.push_back(val);
    H.form_loop.push_back(0);
  } else {
    H.kind = One_form_kind::exact_dirichlet;
    for (const Array_loop& L : H.loops)
      for (int v : L.vertices) fixed[v] = 1;
    for (std::size_t k = 0; k < H.loops.size(); ++k) {
      if (H.loops[k].is_outer) continue;
      std::vector<double> val(nv, 0.0);
      for (int v : H.loops[k].vertices) val[v] = 1.0;
      boundary_values.push_back(val);
      H.form_loop.push_back(int(k));
    }
  }
  // (factored only for values with no affine harmonic extension: the flat foliation's
  // rectangles have one)
  std::optional<Dirichlet_solver<SparseSolver>> D;
  H.flux.resize(boundary_values.size(), H.loops.size());
  for (std::size_t k = 0; k < boundary_values.size(); ++k) {
    std::optional<std::vector<double>> affine = affine_harmonic_extension(A, W, fixed, boundary_values[k]);
    if (!affine && !D) D.emplace(A, W, fixed, solver);
    std::vector<double> u = affine ? std::move(*affine) : D->solve(boundary_values[k]);
    std::vector<double> ev;
    edge_values_from_potential(A, u, ev);
    std::vector<Vec3> g(A.num_faces());
    for (int f = 0; f < A.num_faces(); ++f)
      g[f] = A.gradient(f, {u[A.corner[f][0]], u[A.corner[f][1]], u[A.corner[f][2]]});
    H.flux.row(k) = loop_fluxes(A, W, u, H.loops).transpose();
    H.face_gradient.push_back(std::move(g));
    H.edge_value.push_back(std::move(ev));
    H.potential.push_back(std::move(u));
  }
  return H;
}

/// \brief Disk, corners chosen automatically: the candidate used (the first with
/// the least lane excess), an index into `disk_corner_sets`; -1 otherwise.
inline int chosen_disk_corner_set(const Harmonic_one_forms& H) {
  if (H.disk_corner_spreads.empty()) return -1;
  return int(std::min_element(H.disk_corner_spreads.begin(), H.disk_corner_spreads.end()) -
             H.disk_corner_spreads.begin());
}

/// \brief Disk, corners chosen automatically: the other candidate corner sets whose
/// lane excess is within `tolerance` (relative) of the chosen one's, as indices into
/// `disk_corner_sets`. The excess estimates the lanes, not the path (turns, partial
/// lanes and sub-strips are not in it): a planner that can afford it plans these too
/// (`Harmonic_one_form_options::disk_corners`) and keeps the best path.
inline std::vector<std::size_t> close_disk_corner_sets(const Harmonic_one_forms& H, double tolerance = 0.1) {
  std::vector<std::size_t> close;
  const int chosen = chosen_disk_corner_set(H);
  for (std::size_t k = 0; chosen >= 0 && k < H.disk_corner_spreads.size(); ++k)
    if (int(k) != chosen && H.disk_corner_spreads[k] <= H.disk_corner_spreads[chosen] * (1 + tolerance))
      close.push_back(k);
  return close;
}

} // namespace CGAL_QD

#endif // CGAL_QD_HARMONIC_ONE_FORMS_H
