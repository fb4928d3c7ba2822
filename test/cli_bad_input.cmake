cmake_minimum_required(VERSION 3.16)
# Runs cgal_qd on bad inputs: each must exit with a non-zero code below 128 (no
# crash, no signal), print "error" and a reason on stderr, within a time bound.
file(MAKE_DIRECTORY ${WORK})
file(WRITE ${WORK}/empty.off "")
file(WRITE ${WORK}/garbage.off "not a mesh at all\n")
file(WRITE ${WORK}/truncated.off "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 2\n")
file(WRITE ${WORK}/nan.off "OFF\n3 1 0\n0 0 0\nnan 0 0\n1 1 0\n3 0 1 2\n")
file(WRITE ${WORK}/nonmanifold.off "OFF\n5 3 0\n0 0 0\n1 0 0\n0.5 1 0\n0.5 -1 0\n0.5 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n")
file(WRITE ${WORK}/two.off "OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n5 0 0\n6 0 0\n5 1 0\n3 0 1 2\n3 3 4 5\n")

set(cases
  "info|${WORK}/empty.off|empty"
  "info|${WORK}/garbage.off|parsed"
  "info|${WORK}/truncated.off|parsed"
  "info|${WORK}/nan.off|"
  "info|${WORK}/nonmanifold.off|manifold"
  "info|${WORK}/two.off|components"
  "info|${DATA}/sphere.off|sphere"
  "info|${WORK}/does_not_exist.off|cannot open"
  "info|${WORK}/unknown.xyz|cannot open")
file(GLOB bad_polygons ${DATA}/bad/*)
foreach(p ${bad_polygons})
  list(APPEND cases "info|${p}|")
endforeach()
foreach(extra_case ${EXTRA_CASES})
  list(APPEND cases "${extra_case}")
endforeach()

set(failures 0)
foreach(c ${cases})
  string(REPLACE "|" ";" parts "${c}")
  list(GET parts 0 sub)
  list(GET parts 1 file)
  list(GET parts 2 expect)
  execute_process(COMMAND ${CGAL_QD} ${sub} ${file}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  set(ok TRUE)
  if(NOT rc MATCHES "^[0-9]+$" OR rc EQUAL 0 OR rc GREATER 127)
    set(ok FALSE)
  endif()
  if(NOT err MATCHES "error")
    set(ok FALSE)
  endif()
  if(expect AND NOT err MATCHES "${expect}")
    set(ok FALSE)
  endif()
  if(ok)
    message(STATUS "ok   ${sub} ${file}: exit ${rc}")
  else()
    message(STATUS "FAIL ${sub} ${file}: exit '${rc}', stderr: ${err}")
    math(EXPR failures "${failures}+1")
  endif()
endforeach()
if(failures GREATER 0)
  message(FATAL_ERROR "${failures} bad-input cases misbehaved")
endif()
