cmake_minimum_required(VERSION 3.19)  # string(JSON)
# Determinism (issue 13): two runs of `cgal_qd plan` with the same input and options
# write byte-identical files: the path (csv), the picture (svg) and the report (json,
# less its "timings", which are wall-clock seconds). Five small domains: the
# three-hole donut, a real field (lon/lat WKT), a mesh (the torus), the terrain with
# three lakes (OFF) and a polygon with two holes (WKT written here).
#
# Usage: cmake -DCGAL_QD=<cgal_qd> -DDATA=<test/data> -DEXAMPLES=<examples/data>
#              -DWORK=<scratch dir> -P cli_determinism.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
include(${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake)

file(WRITE ${WORK}/two_holes.wkt
  "POLYGON((0 0, 20 0, 20 12, 0 12, 0 0), (4 4, 4 8, 8 8, 8 4, 4 4), (12 3, 13 9, 16 6, 12 3))\n")
set(domains
  "donut|${EXAMPLES}/three_hole_donut.wkt|--radius|0.4|--target-faces|3000"
  "field|${DATA}/nl_field_188_obstacles.wkt|--radius|4|--target-faces|3000"
  "torus|${DATA}/torus.obj|--radius|0.15"
  "terrain|${EXAMPLES}/terrain_three_lakes.off|--radius|4"
  "two_holes|${WORK}/two_holes.wkt|--radius|0.5|--target-faces|3000")

foreach(d ${domains})
  string(REPLACE "|" ";" parts "${d}")
  list(GET parts 0 tag)
  list(SUBLIST parts 1 -1 args)
  foreach(run 1 2)
    # Each run in its own directory with the same relative names: the report names
    # its output files.
    file(MAKE_DIRECTORY ${WORK}/run${run})
    set(base ${WORK}/run${run}/${tag})
    execute_process(COMMAND ${CGAL_QD} plan ${args} -o ${tag}.csv --svg ${tag}.svg --report ${tag}.json
                    WORKING_DIRECTORY ${WORK}/run${run}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
    check("${tag}: run ${run} exits 0 (${rc})" rc EQUAL 0)
    if(EXISTS ${base}.json)
      file(READ ${base}.json j)
      string(JSON j ERROR_VARIABLE e REMOVE "${j}" timings)
      file(WRITE ${base}.untimed.json "${j}")
    endif()
  endforeach()
  foreach(ext csv svg untimed.json)
    set(a ${WORK}/run1/${tag}.${ext})
    set(b ${WORK}/run2/${tag}.${ext})
    set(same FALSE)
    if(EXISTS ${a} AND EXISTS ${b})
      execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${a} ${b} RESULT_VARIABLE differ)
      if(differ EQUAL 0)
        set(same TRUE)
      endif()
    endif()
    check("${tag}: the two runs' ${ext} files are identical" same)
  endforeach()
endforeach()

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} checks failed")
endif()
