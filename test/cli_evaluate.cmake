cmake_minimum_required(VERSION 3.19)  # string(JSON)
# `cgal_qd evaluate` on a hand-written path whose measures are known exactly.
#
# Domain: the square [0,10]^2 (area 100). Tool radius d = 0.5. Path: five vertical
# lanes x = 0.5, 2.5, 4.5, 6.5, 8.5 from y = 0.5 to y = 9.5, joined alternately at the
# top and the bottom by segments of length 2 (a boustrophedon of spacing 4d, so that
# about half the square stays uncovered). Length L = 5*9 + 4*2 = 53, 8 right-angle
# turns. The swept region (the path dilated by the disk of radius d) lies inside the
# square and only consecutive segments' stadiums meet, so its area is
#   2 d L + pi d^2 - 8 d^2 (1 - pi/4) = 53.3561944901923
# (at each right-angle turn the two stadiums share a d x d square and three quarter
# disks). Overlap: at each turn the points of the inner d x d square farther than d
# from the corner are within d of both segments while the path between them leaves
# their disk, i.e. two distinct passes: 8 d^2 (1 - pi/4) = 0.429203673505.
#
# Also: --report writes the same JSON; --radius -1 / 0 / nan exit 5 naming the
# radius; a missing path file exits 2 naming the file.
#
# Usage: cmake -DCGAL_QD=<cgal_qd> -DWORK=<scratch dir> -P cli_evaluate.cmake
file(MAKE_DIRECTORY ${WORK})
file(WRITE ${WORK}/square.wkt "POLYGON((0 0, 10 0, 10 10, 0 10, 0 0))\n")
file(WRITE ${WORK}/path.csv
  "x,y\n0.5,0.5\n0.5,9.5\n2.5,9.5\n2.5,0.5\n4.5,0.5\n4.5,9.5\n6.5,9.5\n6.5,0.5\n8.5,0.5\n8.5,9.5\n")

include(${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake)

# CMake has no floating point: a decimal number (as nlohmann::json writes it, e.g.
# 0.53356, 53.0, 4.29e-03) becomes an integer count of 1e-12 units in `out`
# ("NaN" if it is not a number). Good for |x| < 9e6.
function(to_pico x out)
  if(NOT x MATCHES "^(-?)([0-9]+)(\\.([0-9]*))?([eE]([-+]?[0-9]+))?$")
    set(${out} "NaN" PARENT_SCOPE)
    return()
  endif()
  set(sign "${CMAKE_MATCH_1}")
  set(ip "${CMAKE_MATCH_2}")
  set(fp "${CMAKE_MATCH_4}")
  set(ex 0)
  if(NOT "${CMAKE_MATCH_6}" STREQUAL "")
    math(EXPR ex "${CMAKE_MATCH_6}")
  endif()
  set(digits "${ip}${fp}000000000000000000000000")
  string(LENGTH "${ip}" point)  # position of the decimal point in `digits`
  math(EXPR point "${point} + ${ex} + 12")
  if(point LESS_EQUAL 0)
    set(${out} 0 PARENT_SCOPE)
    return()
  endif()
  string(SUBSTRING "${digits}" 0 ${point} v)
  string(REGEX REPLACE "^0+" "" v "${v}")
  if(v STREQUAL "")
    set(v 0)
  endif()
  set(${out} "${sign}${v}" PARENT_SCOPE)
endfunction()

# ok = |got - want| * inv_tol <= |want|, i.e. relative error at most 1/inv_tol.
function(check_relative name got want inv_tol)
  to_pico("${got}" g)
  to_pico("${want}" w)
  if(g STREQUAL "NaN" OR w STREQUAL "NaN")
    set(ok FALSE)
  else()
    math(EXPR diff "${g} - ${w}")
    if(diff LESS 0)
      math(EXPR diff "0 - ${diff}")
    endif()
    if(w LESS 0)
      math(EXPR w "0 - ${w}")
    endif()
    math(EXPR diff "${diff} * ${inv_tol}")  # < 9e18 for the values of this test
    set(ok FALSE)
    if(diff LESS_EQUAL w)
      set(ok TRUE)
    endif()
  endif()
  check("${name} = ${got} (expected ${want}, relative error at most 1/${inv_tol})" ok)
  set(failures ${failures} PARENT_SCOPE)
endfunction()

execute_process(COMMAND ${CGAL_QD} evaluate ${WORK}/square.wkt ${WORK}/path.csv --radius 0.5 --json
                        --geographic no --report ${WORK}/evaluate_report.json
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
check("evaluate exits 0 (exit '${rc}', stderr: ${err})" rc EQUAL 0)
if(rc EQUAL 0)
  string(JSON coverage ERROR_VARIABLE jerr GET "${out}" coverage_rate)
  check("stdout is JSON with coverage_rate" NOT jerr)
  if(jerr)
    message(STATUS "stdout: ${out}")
  endif()
  string(JSON overlap ERROR_VARIABLE jerr GET "${out}" overlap_rate)
  string(JSON length ERROR_VARIABLE jerr GET "${out}" length)
  string(JSON turns ERROR_VARIABLE jerr GET "${out}" turns)
  string(JSON area ERROR_VARIABLE jerr GET "${out}" domain_area)
  file(READ ${WORK}/evaluate_report.json report)
  string(JSON report_coverage ERROR_VARIABLE jerr GET "${report}" coverage_rate)

  check_relative(coverage_rate "${coverage}" 0.533561944901923 100)  # 1 %
  check_relative(overlap_rate "${overlap}" 0.00429203673505 100)     # 1 %
  check_relative(length "${length}" 53 1000000)
  check_relative(domain_area "${area}" 100 1000000)
  check_relative("--report coverage_rate" "${report_coverage}" "${coverage}" 1000000)
  check("turns = ${turns} (expected 8)" turns EQUAL 8)
endif()

# The exact point check only runs with --check (it can cost more than the measures);
# the measures always state the error bound of their coverage. The path leaves about
# half the square uncovered, so --check must report missed points.
if(rc EQUAL 0)
  string(JSON pc ERROR_VARIABLE jerr GET "${out}" point_check)
  check("without --check there is no point_check" jerr)
  string(JSON bound ERROR_VARIABLE jerr GET "${out}" coverage_error area_bound)
  check("coverage_error.area_bound is reported (${bound})" NOT jerr)
endif()
execute_process(COMMAND ${CGAL_QD} evaluate ${WORK}/square.wkt ${WORK}/path.csv --radius 0.5 --json --check
                        --geographic no
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
check("evaluate --check exits 0 (exit '${rc}', stderr: ${err})" rc EQUAL 0)
if(rc EQUAL 0)
  string(JSON missed ERROR_VARIABLE jerr GET "${out}" point_check missed)
  check("--check reports missed points (${missed})" NOT jerr AND missed GREATER 0)
  # and where they are: between the lanes, 1 < x < 2, 3 < x < 4, ... (odd integer part)
  string(JSON listed ERROR_VARIABLE jerr LENGTH "${out}" point_check missed_points)
  check("--check lists the missed points (${listed} of ${missed})" NOT jerr AND listed GREATER 0)
  if(NOT jerr AND listed GREATER 0)
    string(JSON x ERROR_VARIABLE jerr GET "${out}" point_check missed_points 0 0)
    string(REGEX REPLACE "\\..*" "" xi "${x}")
    math(EXPR odd "${xi} % 2")
    check("the first listed missed point lies between two lanes (x = ${x})" NOT jerr AND odd EQUAL 1)
  endif()
endif()

# A bad radius is an invalid argument: exit 5, and the message names the radius.
foreach(r -1 0 nan)
  execute_process(COMMAND ${CGAL_QD} evaluate ${WORK}/square.wkt ${WORK}/path.csv --radius ${r} --geographic no
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  check("evaluate --radius ${r}: exit ${rc} (want 5), stderr: ${err}" rc EQUAL 5 AND err MATCHES "radius")
endforeach()

# A missing path file is invalid input: exit 2, and the message names the file.
execute_process(COMMAND ${CGAL_QD} evaluate ${WORK}/square.wkt ${WORK}/no_such_path.csv --radius 0.5 --geographic no
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
check("evaluate on a missing path file: exit ${rc} (want 2), stderr: ${err}" rc EQUAL 2 AND err MATCHES "no_such_path")

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} evaluate checks failed")
endif()
