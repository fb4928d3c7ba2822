// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_PARALLEL_FOR_H
#define CGAL_QD_INTERNAL_PARALLEL_FOR_H

// Work split over a few threads where the pieces are independent (the rows of the
// measures' sample grid, the layouts of one assembly). The results must not depend
// on the number of threads: every caller writes piece i's result into slot i and
// combines the slots in index order afterwards, so a plan is byte-identical with 1
// or 2 threads. std::thread, not TBB: two cores do not need a scheduler, and the
// library stays header-only with no extra dependency.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace CGAL_QD {
namespace internal {

/// The threads to use for a request of `threads` (0: the hardware's, at least 1).
inline unsigned thread_count(unsigned threads) {
  if (threads > 0) return threads;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw > 0 ? hw : 1;
}

/// Calls `f(i)` once for every i in [0, n), on up to `threads` threads (the calling
/// one among them), taking indices in increasing order as threads come free. If
/// some calls throw, the exception of the smallest such index is rethrown after all
/// threads have stopped (the others stop taking new indices), so the error a caller
/// sees does not depend on timing.
template <class F>
void parallel_for(std::size_t n, unsigned threads, F&& f) {
  const unsigned t = unsigned(std::min<std::size_t>(thread_count(threads), n));
  if (t <= 1) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::vector<std::exception_ptr> errors(n);
  auto work = [&] {
    for (std::size_t i; !failed.load(std::memory_order_relaxed) && (i = next.fetch_add(1)) < n;) {
      try {
        f(i);
      } catch (...) {
        errors[i] = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(t - 1);
  for (unsigned k = 1; k < t; ++k) pool.emplace_back(work);
  work();
  for (std::thread& th : pool) th.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

} // namespace internal
} // namespace CGAL_QD

#endif // CGAL_QD_INTERNAL_PARALLEL_FOR_H
