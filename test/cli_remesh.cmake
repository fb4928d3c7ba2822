cmake_minimum_required(VERSION 3.19)  # string(JSON)
# Mesh from the tool, for mesh inputs (issue 10): `cgal_qd plan` remeshes a mesh whose
# edges are longer than half the tool radius (eight.off: mean edge 0.071, radius 0.03)
# and then misses no point; `--no-remesh` keeps the input mesh, which then draws the
# mesh warning; a mesh fine enough is left alone.
#
# Usage: cmake -DCGAL_QD=<cgal_qd> -DDATA=<test/data> -DWORK=<scratch dir> -P cli_remesh.cmake
file(MAKE_DIRECTORY ${WORK})
include(${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake)

execute_process(COMMAND ${CGAL_QD} plan ${DATA}/eight.off --radius 0.03 --check -q --report ${WORK}/remeshed.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
check("plan exits 0 (${rc}: ${err})" rc EQUAL 0)
check("stdout says it remeshed" out MATCHES "remeshed for the tool: 634 -> [0-9]+ triangles")
check("no mesh warning (${err})" NOT err MATCHES "more than half the tool radius")
file(READ ${WORK}/remeshed.json j)
string(JSON done GET "${j}" remeshing done)
check("report: remeshed (${done})" done)
string(JSON before GET "${j}" remeshing faces_before)
string(JSON after GET "${j}" remeshing faces_after)
string(JSON faces GET "${j}" topology faces)
check("report: 634 faces before (${before})" before EQUAL 634)
check("report: planned on the remeshed mesh (${after} = ${faces} > 10000)" after EQUAL faces AND faces GREATER 10000)
string(JSON genus GET "${j}" topology genus)
check("the genus is kept (${genus})" genus EQUAL 2)
string(JSON missed GET "${j}" point_check missed)
check("no point missed (${missed})" missed EQUAL 0)
string(JSON nwarn LENGTH "${j}" warnings)
check("no warning (${nwarn})" nwarn EQUAL 0)

execute_process(COMMAND ${CGAL_QD} plan ${DATA}/eight.off --radius 0.03 --no-remesh -q --report ${WORK}/kept.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
check("--no-remesh exits 0 (${rc})" rc EQUAL 0)
check("--no-remesh: nothing said about remeshing on stdout" NOT out MATCHES "remeshed")
check("--no-remesh: the mesh warning" err MATCHES "more than half the tool radius")
file(READ ${WORK}/kept.json j)
string(JSON faces GET "${j}" topology faces)
check("--no-remesh: the input's 634 faces (${faces})" faces EQUAL 634)
string(JSON has ERROR_VARIABLE none GET "${j}" remeshing)
check("--no-remesh: no remeshing block" NOT none STREQUAL "NOTFOUND")

# radius 0.2: the mean edge (0.071) is below half of it
execute_process(COMMAND ${CGAL_QD} plan ${DATA}/eight.off --radius 0.2 -q --report ${WORK}/fine.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
check("radius 0.2 exits 0 (${rc})" rc EQUAL 0)
file(READ ${WORK}/fine.json j)
string(JSON done GET "${j}" remeshing done)
check("radius 0.2: not remeshed (${done})" NOT done)
string(JSON faces GET "${j}" topology faces)
check("radius 0.2: the input's 634 faces (${faces})" faces EQUAL 634)

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} check(s) failed")
endif()
