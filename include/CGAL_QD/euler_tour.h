// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_EULER_TOUR_H
#define CGAL_QD_EULER_TOUR_H

/// \file euler_tour.h
/// Ninth stage: the order of the cells (paper §IV-E). Every edge of the dual graph
/// (zeros as vertices, cells as edges) is doubled, so every vertex has even degree,
/// and an Euler circuit (Hierholzer) visits each cell exactly twice.

#include <CGAL_QD/cells.h>

#include <boost/graph/adjacency_list.hpp>

#include <vector>

namespace CGAL_QD {

/// One step of the tour: cross `cell` from zero `from` to zero `to`; `pass` is 0 for
/// the first crossing of the cell and 1 for the second.
struct Tour_step {
  int cell = -1;
  int from = -1, to = -1;
  int pass = 0;
};

/// \brief Euler circuits of the doubled dual graph, one per connected component
/// (a component of the dual graph is a connected part of the surface).
inline std::vector<std::vector<Tour_step>> euler_tours_of_doubled_dual(const Dual_graph& G) {
  const std::size_t nv = boost::num_vertices(G);
  struct Half { int to; int edge; int cell; };
  std::vector<std::vector<Half>> adj(nv);
  std::vector<int> edge_cell;
  for (auto [it, end] = boost::edges(G); it != end; ++it) {
    const int a = int(boost::source(*it, G)), b = int(boost::target(*it, G));
    const int cell = boost::get(boost::edge_index, G, *it);
    for (int copy = 0; copy < 2; ++copy) {
      const int id = int(edge_cell.size());
      edge_cell.push_back(cell);
      adj[a].push_back({b, id, cell});
      adj[b].push_back({a, id, cell});
    }
  }
  std::vector<char> used(edge_cell.size(), 0);
  std::vector<std::size_t> next(nv, 0);
  std::vector<char> vertex_done(nv, 0);
  std::vector<std::vector<Tour_step>> tours;
  for (std::size_t start = 0; start < nv; ++start) {
    if (adj[start].empty() || vertex_done[start]) continue;
    // Hierholzer with an explicit stack of (vertex, edge used to arrive)
    std::vector<std::pair<int, int>> stack{{int(start), -1}};
    std::vector<std::pair<int, int>> circuit; // reversed order
    while (!stack.empty()) {
      const int v = stack.back().first;
      vertex_done[v] = 1;
      while (next[v] < adj[v].size() && used[adj[v][next[v]].edge]) ++next[v];
      if (next[v] == adj[v].size()) {
        circuit.push_back(stack.back());
        stack.pop_back();
      } else {
        const Half& h = adj[v][next[v]];
        used[h.edge] = 1;
        stack.push_back({h.to, h.edge});
      }
    }
    std::vector<Tour_step> tour;
    for (std::size_t i = circuit.size() - 1; i-- > 0;) {
      const int from = circuit[i + 1].first, to = circuit[i].first, e = circuit[i].second;
      tour.push_back({edge_cell[e], from, to, 0});
    }
    std::vector<int> count;
    for (Tour_step& s : tour) {
      if (int(count.size()) <= s.cell) count.resize(s.cell + 1, 0);
      s.pass = count[s.cell]++;
    }
    tours.push_back(std::move(tour));
  }
  return tours;
}

} // namespace CGAL_QD

#endif // CGAL_QD_EULER_TOUR_H
