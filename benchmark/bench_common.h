// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// bench_common.h: what bench_pipeline and bench_plan share, so that the two
// programs time, format and report alike and a fix to the plumbing lands in both:
// timing and peak memory, number formatting, the fork/pipe plumbing of a case run
// in a child process, the option loop, and the tables' common sections. POSIX
// (Linux) only, like the benchmarks themselves.

#ifndef CGAL_QD_BENCHMARK_BENCH_COMMON_H
#define CGAL_QD_BENCHMARK_BENCH_COMMON_H

#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace bench {

// ------------------------------------------------------------------ time, memory

// Wall clock, monotonic: the tables report elapsed time, not CPU time.
using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// ru_maxrss in MB; Linux reports it in kilobytes.
inline double maxrss_mb(const rusage& ru) { return double(ru.ru_maxrss) / 1024.0; }

// The peak resident memory of this process so far (in a forked case: of the case).
inline double peak_rss_mb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return maxrss_mb(ru);
}

// ------------------------------------------------------------------ numbers

// Three significant digits without exponent notation (0.000412, 0.0412, 4.12, 41.2,
// 412), so that columns of times of very different sizes stay readable; a negative
// value means "not measured" and prints as "–".
inline std::string fmt(double x) {
  if (x < 0) return "–";
  int digits = 2;
  for (double t = x; digits < 9 && t < 1 && t > 0; t *= 10) ++digits;
  if (x >= 100) digits = 0;
  else if (x >= 10) digits = 1;
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

// A fixed number of decimals (ratios, MB, percentages); negative or NaN: "–".
inline std::string fmt_fixed(double x, int digits) {
  if (!(x >= 0)) return "–";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

// ------------------------------------------------------------------ child process

// A case runs in a forked child so that its peak memory is its own (and, in
// bench_plan, so that it can be killed at a timeout); it reports to the parent
// over a pipe.
struct Child {
  pid_t pid = -1; ///< -1: pipe or fork failed, the caller runs the case in this process
  int fd = -1;    ///< the parent's read end of the pipe
};

// Forks a child that runs body(write_fd) and exits with status 0. The streams are
// flushed first so that the child does not print the parent's buffered output again;
// _exit skips the parent's atexit handlers and static destructors in the child.
template <class Body> Child fork_child(Body&& body) {
  int fd[2];
  if (pipe(fd) != 0) return {};
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid < 0) {
    close(fd[0]);
    close(fd[1]);
    return {};
  }
  if (pid == 0) {
    close(fd[0]);
    body(fd[1]);
    close(fd[1]);
    _exit(0);
  }
  close(fd[1]);
  return {pid, fd[0]};
}

// Writes all of text (write may take only part of it); gives up on an error, as
// the parent then notices the missing lines.
inline void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t k = write(fd, text.data() + done, text.size() - done);
    if (k <= 0) return;
    done += std::size_t(k);
  }
}

// One read of at most 4096 bytes appended to out; returns read's result (<= 0:
// end of file or error).
inline ssize_t read_some(int fd, std::string& out) {
  char chunk[4096];
  const ssize_t k = read(fd, chunk, sizeof chunk);
  if (k > 0) out.append(chunk, std::size_t(k));
  return k;
}

// Reads until end of file (the child closed its end, or died).
inline void read_all(int fd, std::string& out) {
  while (read_some(fd, out) > 0) {
  }
}

// Why a child did not end normally (from its wait status), or "" if it exited with 0:
// a crash or an out-of-memory kill of a case must show in the table.
inline std::string child_failure(int status) {
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  std::ostringstream s;
  if (WIFSIGNALED(status)) s << "child killed by signal " << WTERMSIG(status) << " (" << strsignal(WTERMSIG(status)) << ")";
  else s << "child exited with status " << WEXITSTATUS(status);
  return s.str();
}

// ------------------------------------------------------------------ options

// The option loop of both programs: handle(option, next) returns false for an
// option it does not know; next() returns the option's value. A missing value, an
// unknown option or a bad number (std::stoull and friends throw std::logic_error)
// ends in usage(argv0, 2); -h and --help in usage(argv0, 0).
template <class Usage, class Handle> void parse_options(int argc, char** argv, Usage usage, Handle handle) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) usage(argv[0], 2);
      return argv[++i];
    };
    try {
      if (handle(a, next)) continue;
      if (a == "-h" || a == "--help") usage(argv[0], 0);
      else usage(argv[0], 2);
    } catch (const std::logic_error&) {
      usage(argv[0], 2);
    }
  }
}

// Prints "usage: ARGV0" and text, then exits with code: help asked for (0) goes to
// stdout, a bad command line to stderr.
[[noreturn]] inline void print_usage(const char* argv0, int code, const char* text) {
  (code == 0 ? std::cout : std::cerr) << "usage: " << argv0 << text;
  std::exit(code);
}

// The domains --domain NAME selects, in the order of known: NAME itself, or all of
// them for "all"; none for an unknown name (the caller prints the usage).
inline std::vector<std::string> selected_domains(const std::string& name, const std::vector<std::string>& known) {
  if (name == "all") return known;
  for (const std::string& k : known)
    if (k == name) return {k};
  return {};
}

// The non-empty items of a comma-separated list (--sizes a,b,c).
inline std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> items;
  std::istringstream s(list);
  for (std::string item; std::getline(s, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

// ------------------------------------------------------------------ tables

// One row of the "decompose_surface per stage" table.
struct Stage_row {
  std::string domain, faces;
  const std::vector<std::pair<std::string, double>>* stages; ///< (name, seconds) as Decomposition::timings
  double total;                                              ///< decompose_surface as a whole
};

// decompose_surface's own stage timings, one column a stage; the stage names are
// taken from the rows in order of first appearance (a stage may be missing from a
// row: "–"). Nothing is printed without any stage.
inline void print_decompose_stages(const std::vector<Stage_row>& rows) {
  std::vector<std::string> names;
  for (const Stage_row& r : rows)
    for (const auto& st : *r.stages) {
      bool found = false;
      for (const auto& n : names) found = found || n == st.first;
      if (!found) names.push_back(st.first);
    }
  if (names.empty()) return;
  std::cout << "### decompose_surface per stage (seconds)\n\n| domain | faces |";
  for (const auto& n : names) std::cout << " " << n << " |";
  std::cout << " total |\n|---|---:|";
  for (std::size_t i = 0; i <= names.size(); ++i) std::cout << "---:|";
  std::cout << "\n";
  for (const Stage_row& r : rows) {
    std::cout << "| " << r.domain << " | " << r.faces << " |";
    for (const auto& n : names) {
      double t = -1;
      for (const auto& st : *r.stages)
        if (st.first == n) t = st.second;
      std::cout << " " << fmt(t) << " |";
    }
    std::cout << " " << fmt(r.total) << " |\n";
  }
  std::cout << "\n";
}

// The "Problems" section that ends the tables: one "* " line an item, nothing at
// all when every case went well, so a clean run has no empty heading.
inline void print_problems(const std::vector<std::string>& problems) {
  if (problems.empty()) return;
  std::cout << "### Problems\n\n";
  for (const std::string& p : problems) std::cout << "* " << p << "\n";
  std::cout << "\n";
}

// ------------------------------------------------------------------ exit

// The program's exit status: 1 if any case failed, so that benchmark/run_all.sh
// and scripts notice a failure even though the tables were printed.
template <class Results> int exit_status(const Results& results) {
  for (const auto& r : results)
    if (!r.error.empty()) return 1;
  return 0;
}

} // namespace bench

#endif // CGAL_QD_BENCHMARK_BENCH_COMMON_H
