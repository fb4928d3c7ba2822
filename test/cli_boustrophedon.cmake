cmake_minimum_required(VERSION 3.19)  # string(JSON)
# `cgal_qd plan --method boustrophedon` (issue 12): the report always has `warnings`
# (an array), the sweep angle and the candidates tried, the parts of the free space
# and the narrow passages; `--sweep-angle` fixes the direction; a corridor narrower
# than twice the clearance is crossed by a passage and warned about on stderr;
# `--sweep-angle` with the qd method is refused (exit 5); `--method auto` keeps the
# better of both plans.
#
# Usage: cmake -DCGAL_QD=<cgal_qd> -DWORK=<scratch dir> -P cli_boustrophedon.cmake
file(MAKE_DIRECTORY ${WORK})
file(WRITE ${WORK}/square_hole.wkt "POLYGON((0 0, 10 0, 10 10, 0 10, 0 0), (4 4, 4 6, 6 6, 6 4, 4 4))\n")
# two rooms joined by a corridor 0.4 wide: too narrow for a clearance of 0.25 on each side
file(WRITE ${WORK}/rooms.wkt
  "POLYGON((0 0, 4 0, 4 1.8, 6 1.8, 6 0, 10 0, 10 4, 6 4, 6 2.2, 4 2.2, 4 4, 0 4, 0 0))\n")

include(${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake)

execute_process(COMMAND ${CGAL_QD} plan ${WORK}/square_hole.wkt --radius 0.25 --method boustrophedon --geographic no
                        --report ${WORK}/auto.json
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
check("automatic sweep: exit 0 (exit '${rc}', stderr: ${err})" rc EQUAL 0)
if(rc EQUAL 0)
  file(READ ${WORK}/auto.json report)
  string(JSON wtype ERROR_VARIABLE jerr TYPE "${report}" warnings)
  check("warnings is an array (${wtype})" NOT jerr AND wtype STREQUAL "ARRAY")
  string(JSON nw ERROR_VARIABLE jerr LENGTH "${report}" warnings)
  check("no warnings on a square with a hole (${nw})" NOT jerr AND nw EQUAL 0)
  string(JSON angle ERROR_VARIABLE jerr GET "${report}" sweep_angle_deg)
  check("sweep_angle_deg is reported (${angle})" NOT jerr)
  string(JSON nc ERROR_VARIABLE jerr LENGTH "${report}" sweep_candidates)
  check("several candidates tried (${nc})" NOT jerr AND nc GREATER 1 AND nc LESS_EQUAL 24)
  string(JSON nparts ERROR_VARIABLE jerr LENGTH "${report}" components)
  check("one part of the free space (${nparts})" NOT jerr AND nparts EQUAL 1)
  check("stdout names the angle" out MATCHES "sweep angle")
  # the cell tour: its moves as routed, as straight lines, and a bound no order beats
  string(JSON routed ERROR_VARIABLE jerr GET "${report}" cell_order transfer_length)
  string(JSON straight ERROR_VARIABLE jerr2 GET "${report}" cell_order straight_length)
  string(JSON bound ERROR_VARIABLE jerr3 GET "${report}" cell_order lower_bound)
  check("cell_order has transfer_length, straight_length, lower_bound (${routed} ${straight} ${bound})"
        NOT jerr AND NOT jerr2 AND NOT jerr3)
  if(NOT jerr AND NOT jerr2 AND NOT jerr3)  # (their order is tested in test_boustrophedon, with a tolerance)
    check("cell_order lengths are not negative" routed GREATER_EQUAL 0 AND straight GREATER_EQUAL 0 AND bound GREATER_EQUAL 0)
  endif()
endif()

execute_process(COMMAND ${CGAL_QD} plan ${WORK}/square_hole.wkt --radius 0.25 --method boustrophedon --geographic no
                        --sweep-angle 30 --report ${WORK}/fixed.json
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
check("--sweep-angle 30: exit 0 (exit '${rc}', stderr: ${err})" rc EQUAL 0)
if(rc EQUAL 0)
  file(READ ${WORK}/fixed.json report)
  string(JSON angle ERROR_VARIABLE jerr GET "${report}" sweep_angle_deg)
  check("sweep_angle_deg = 30 (${angle})" NOT jerr AND angle EQUAL 30)
  string(JSON nc ERROR_VARIABLE jerr LENGTH "${report}" sweep_candidates)
  check("one candidate (${nc})" NOT jerr AND nc EQUAL 1)
endif()

execute_process(COMMAND ${CGAL_QD} plan ${WORK}/rooms.wkt --radius 0.25 --method boustrophedon --geographic no
                        --report ${WORK}/rooms.json
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
check("two rooms: exit 0 (exit '${rc}')" rc EQUAL 0)
if(rc EQUAL 0)
  check("stderr warns of the passage (${err})" err MATCHES "cgal_qd: warning: .*narrow passage")
  file(READ ${WORK}/rooms.json report)
  string(JSON nparts ERROR_VARIABLE jerr LENGTH "${report}" components)
  check("two parts (${nparts})" NOT jerr AND nparts EQUAL 2)
  string(JSON np ERROR_VARIABLE jerr GET "${report}" passages count)
  check("one passage (${np})" NOT jerr AND np EQUAL 1)
  string(JSON nw ERROR_VARIABLE jerr LENGTH "${report}" warnings)
  check("one warning (${nw})" NOT jerr AND nw EQUAL 1)
  string(JSON lp ERROR_VARIABLE jerr GET "${report}" measures length_by_tag passage)
  check("the passage has a length (${lp})" NOT jerr AND NOT lp STREQUAL "0" AND NOT lp STREQUAL "0.0")
  string(JSON un ERROR_VARIABLE jerr GET "${report}" unreachable_lanes)
  check("nothing unreachable (${un})" NOT jerr AND un EQUAL 0)
endif()

execute_process(COMMAND ${CGAL_QD} plan ${WORK}/square_hole.wkt --radius 0.25 --geographic no --sweep-angle 30
                        --foliation harmonic
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
check("--sweep-angle with the qd method's harmonic foliation: exit 5 (exit '${rc}', stderr: ${err})"
      rc EQUAL 5 AND err MATCHES "sweep-angle")
execute_process(COMMAND ${CGAL_QD} plan ${WORK}/square_hole.wkt --radius 0.25 --method boustrophedon --geographic no
                        --sweep-angle abc
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
check("--sweep-angle abc: exit 5 (exit '${rc}')" rc EQUAL 5)

# --method auto plans with both methods and keeps the better one; its files are
# those of the kept method, its report names both candidates.
execute_process(COMMAND ${CGAL_QD} plan ${WORK}/square_hole.wkt --radius 0.25 --method auto --geographic no
                        -o ${WORK}/auto_path.csv --svg ${WORK}/auto.svg --report ${WORK}/auto_both.json
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 600)
check("--method auto: exit 0 (exit '${rc}', stderr: ${err})" rc EQUAL 0)
if(rc EQUAL 0)
  check("--method auto: path and picture written" EXISTS ${WORK}/auto_path.csv AND EXISTS ${WORK}/auto.svg)
  check("stdout says which was kept (${out})" out MATCHES "auto: kept (quadratic_differential|boustrophedon)")
  check("no private file named on stderr (${err})" NOT err MATCHES "cgal_qd-auto-")
  file(READ ${WORK}/auto_both.json report)
  string(JSON kept ERROR_VARIABLE jerr GET "${report}" auto kept)
  string(JSON method ERROR_VARIABLE jerr2 GET "${report}" method)
  check("the report is the kept method's (${kept}, ${method})" NOT jerr AND NOT jerr2 AND kept STREQUAL method)
  string(JSON n ERROR_VARIABLE jerr LENGTH "${report}" auto candidates)
  check("two candidates (${n})" NOT jerr AND n EQUAL 2)
  if(NOT jerr AND n EQUAL 2)
    string(JSON l0 GET "${report}" auto candidates 0 length)
    string(JSON l1 GET "${report}" auto candidates 1 length)
    string(JSON length GET "${report}" measures length)
    # the kept path is the shorter one (both cover the square fully)
    if(l0 LESS l1)
      set(shorter ${l0})
    else()
      set(shorter ${l1})
    endif()
    check("the kept path is the shorter (${length}; ${l0} ${l1})" length EQUAL shorter)
  endif()
endif()
# on a mesh there is only the qd method
execute_process(COMMAND ${CGAL_QD} mesh ${WORK}/square_hole.wkt --geographic no -o ${WORK}/square_hole.off
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET TIMEOUT 300)
execute_process(COMMAND ${CGAL_QD} plan ${WORK}/square_hole.off --radius 0.25 --method auto
                        --report ${WORK}/auto_mesh.json
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 600)
check("--method auto on a mesh: exit 0 (exit '${rc}', stderr: ${err})" rc EQUAL 0)
if(rc EQUAL 0)
  file(READ ${WORK}/auto_mesh.json report)
  string(JSON method ERROR_VARIABLE jerr GET "${report}" method)
  check("--method auto on a mesh is the qd method (${method})" NOT jerr AND method STREQUAL "quadratic_differential")
endif()

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} boustrophedon CLI checks failed")
endif()
