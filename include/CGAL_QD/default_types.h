// Copyright (c) 2026 CGAL_QD contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
#ifndef CGAL_QD_DEFAULT_TYPES_H
#define CGAL_QD_DEFAULT_TYPES_H

/// \file default_types.h
/// The kernel and mesh type the command-line program and the readers use. The
/// algorithms themselves are templates over any triangle `FaceGraph`.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

namespace CGAL_QD {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_2 = Kernel::Point_2;
using Point_3 = Kernel::Point_3;
using Vector_3 = Kernel::Vector_3;
using Surface_mesh = CGAL::Surface_mesh<Point_3>;

} // namespace CGAL_QD

#endif // CGAL_QD_DEFAULT_TYPES_H
