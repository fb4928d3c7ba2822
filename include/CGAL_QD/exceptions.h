// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_EXCEPTIONS_H
#define CGAL_QD_EXCEPTIONS_H

#include <stdexcept>
#include <string>

namespace CGAL_QD {

/// \brief Error kinds, mapped to the exit codes of the `cgal_qd` program.
enum class Error_kind {
  invalid_input = 2,        ///< unreadable, malformed or geometrically invalid input
  unsupported_topology = 3, ///< valid input on which the method is not defined (e.g. a sphere)
  numerical_failure = 4,    ///< a solve or a trace did not converge within its bound
  invalid_argument = 5      ///< a parameter outside its domain (radius <= 0, ...)
};

/// \brief The one exception type thrown by CGAL_QD. `what()` is a message for a
/// person: it says what is wrong and, where possible, what to do about it.
class Error : public std::runtime_error {
public:
  Error(Error_kind kind, const std::string& message)
    : std::runtime_error(message), kind_(kind) {}
  Error_kind kind() const { return kind_; }
  int exit_code() const { return static_cast<int>(kind_); }

private:
  Error_kind kind_;
};

inline Error invalid_input(const std::string& m) { return Error(Error_kind::invalid_input, m); }
inline Error unsupported_topology(const std::string& m) { return Error(Error_kind::unsupported_topology, m); }
inline Error numerical_failure(const std::string& m) { return Error(Error_kind::numerical_failure, m); }
inline Error invalid_argument(const std::string& m) { return Error(Error_kind::invalid_argument, m); }

} // namespace CGAL_QD

#endif // CGAL_QD_EXCEPTIONS_H
