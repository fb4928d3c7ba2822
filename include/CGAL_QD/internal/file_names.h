// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_INTERNAL_FILE_NAMES_H
#define CGAL_QD_INTERNAL_FILE_NAMES_H

#include <cctype>
#include <string>

namespace CGAL_QD {
namespace internal {

/// The extension of a file name, lower case, without the dot ("" if none).
inline std::string lower_extension(const std::string& path)
{
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot + 1);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

} // namespace internal
} // namespace CGAL_QD

#endif
