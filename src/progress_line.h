// What `cgal_qd plan` says on stderr while it works: one line per stage, and on a
// terminal a progress line for the lanes (cells done / cells, lanes), rewritten in
// place. `--quiet` silences both; warnings and errors are printed regardless.
#ifndef CGAL_QD_SRC_PROGRESS_LINE_H
#define CGAL_QD_SRC_PROGRESS_LINE_H

#include <unistd.h>

#include <chrono>
#include <cstddef>
#include <iostream>
#include <string>

namespace cgal_qd_cli {

class Progress_line {
public:
  explicit Progress_line(bool quiet) : quiet_(quiet), terminal_(isatty(STDERR_FILENO) == 1) {}
  Progress_line(const Progress_line&) = delete;
  Progress_line& operator=(const Progress_line&) = delete;
  ~Progress_line() { end_line(); }

  void stage(const std::string& name) {
    if (quiet_) return;
    end_line();
    std::cerr << "cgal_qd: " << name << "\n";
  }

  // Redrawn at most five times a second: a field has thousands of cells at most,
  // but the terminal should not be the bottleneck.
  void cells(std::size_t done, std::size_t total, std::size_t lanes) {
    if (quiet_ || !terminal_) return;
    const auto now = std::chrono::steady_clock::now();
    if (open_ && done < total && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    std::cerr << "\rcgal_qd: lanes: cell " << done << " / " << total << ", " << lanes << " lanes\033[K" << std::flush;
    open_ = true;
  }

  void end_line() {
    if (!open_) return;
    std::cerr << "\n";
    open_ = false;
  }

private:
  bool quiet_, terminal_, open_ = false;
  std::chrono::steady_clock::time_point last_{};
};

} // namespace cgal_qd_cli

#endif // CGAL_QD_SRC_PROGRESS_LINE_H
