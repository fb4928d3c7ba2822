// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_UNION_FIND_H
#define CGAL_QD_INTERNAL_UNION_FIND_H

// Disjoint sets over 0..n-1: the face components of a mesh (topology.h), the sheets
// of the natural coordinates (natural_coordinates.h), the cells of the critical
// graph (cells.h), the pockets of missed points (boustrophedon_pockets.h). Iterative
// find with path halving: no recursion depth, whatever the chains.

#include <cstddef>
#include <numeric>
#include <vector>

namespace CGAL_QD {
namespace internal {

template <class Index = std::size_t>
class Union_find {
public:
  explicit Union_find(Index n) : parent_(std::size_t(n)) { std::iota(parent_.begin(), parent_.end(), Index(0)); }
  Index find(Index i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void unite(Index a, Index b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[a] = b;
  }
  /// How many sets there are.
  std::size_t count() {
    std::size_t n = 0;
    for (std::size_t i = 0; i < parent_.size(); ++i) n += find(Index(i)) == Index(i);
    return n;
  }

private:
  std::vector<Index> parent_;
};

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_UNION_FIND_H
