cmake_minimum_required(VERSION 3.19)  # string(JSON)
# Stability (issue 10: "plans are stable"): the same field planned with its sweep
# direction turned by a hair gives nearly the same path. nl_field_188 (lon/lat WKT,
# the C-shaped field with a notch), flat foliation at 0, 0.01 and 0.1 degrees (the
# lanes move by at most 0.2 m over the 130 m field): the three lengths are within 2 %
# of each other. Before the run order learnt its moves as driven (session 25) they
# spread by 5 % (3170, 3325, 3303 m): a join across the notch, 48 m straight, was
# driven round it as 155 m.
#
# Usage: cmake -DCGAL_QD=<cgal_qd> -DDATA=<test/data> -DWORK=<scratch dir> -P cli_stability.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
include(${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake)

set(lengths "")
foreach(angle 0 0.01 0.1)
  set(report ${WORK}/nl_${angle}.json)
  execute_process(COMMAND ${CGAL_QD} plan ${DATA}/nl_field_188_obstacles.wkt --radius 1.5 --foliation flat
                          --sweep-angle ${angle} --quiet --report ${report}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
  check("sweep ${angle}: exits 0 (${rc}) ${err}" rc EQUAL 0)
  if(NOT EXISTS ${report})
    continue()
  endif()
  file(READ ${report} j)
  string(JSON length GET "${j}" measures length)
  message(STATUS "sweep ${angle} deg: ${length} m")
  list(APPEND lengths ${length})
endforeach()

list(LENGTH lengths n)
check("three plans (${n})" n EQUAL 3)
if(n EQUAL 3)
  # (if() compares as floating-point numbers; math() is integer: whole metres)
  set(lo 1e300)
  set(hi 0)
  foreach(l ${lengths})
    if(l LESS lo)
      set(lo ${l})
    endif()
    if(l GREATER hi)
      set(hi ${l})
    endif()
  endforeach()
  string(REGEX REPLACE "\\..*" "" lo_m "${lo}")
  string(REGEX REPLACE "\\..*" "" hi_m "${hi}")
  math(EXPR limit "${lo_m} + ${lo_m} / 50 + 1")  # 2 %, rounded up
  check("lengths ${lengths}: the longest (${hi_m} m) within 2 % of the shortest (${lo_m} m)" hi_m LESS_EQUAL ${limit})
endif()

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} checks failed")
endif()
