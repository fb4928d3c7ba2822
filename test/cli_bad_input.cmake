cmake_minimum_required(VERSION 3.19)  # file(CHMOD)
# Runs cgal_qd on bad inputs: each must exit with a non-zero code below 128 (no
# crash, no signal), print "error" and a reason on stderr, within a time bound.
#
# A case is "SUBCOMMAND|FILE|REASON[|EXIT[|ARG|ARG...]]": REASON is a regular
# expression stderr must match (empty: any), EXIT the exact exit code expected
# (empty: any non-zero), ARGs further arguments. More cases can be passed as
# -DEXTRA_CASES=<case;case...>.
#
# Outputs (-o, --svg, --report) of the failing runs are directed into ${WORK}/out:
# after every case that directory must be empty, temporaries included (nothing
# half-written is left behind). A run that fails with exit 5 (invalid argument)
# must fail before the computation: no progress line ("cgal_qd: topology") on stderr.
# Last, a good run must write all its outputs and no temporary.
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

# ---- plan / evaluate: bad numbers, a tool larger than the domain, bad output places
set(OUT ${WORK}/out)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
file(WRITE ${WORK}/square.wkt "POLYGON((0 0, 10 0, 10 10, 0 10, 0 0))\n")
file(WRITE ${WORK}/path.csv "x,y\n1,1\n9,1\n9,9\n")
set(sq ${WORK}/square.wkt)
set(small "--target-faces|2000")
set(outs "-o|${OUT}/p.csv|--svg|${OUT}/p.svg|--report|${OUT}/p.json")
set(nodir ${WORK}/no_such_directory)
list(APPEND cases
  "plan|${sq}|radius.*positive|5|--radius|0|${outs}"
  "plan|${sq}|radius.*positive|5|--radius|-1|${outs}"
  "plan|${sq}|radius.*positive|5|--radius|nan|${outs}"
  "plan|${sq}|radius: 'abc' is not a number|5|--radius|abc|${outs}"
  "plan|${sq}|clearance: '1x' is not a number|5|--radius|0.5|--clearance|1x|${outs}"
  "plan|${sq}|step|5|--radius|0.5|--step|-1|${outs}"
  "plan|${sq}|--turn-cost must be a number >= 0|5|--radius|0.5|--turn-cost|-1|${outs}"
  "plan|${sq}|turn-cost: 'x' is not a number|5|--radius|0.5|--turn-cost|x|${outs}"
  "plan|${sq}|too large for this domain|5|--radius|6|${small}|${outs}"
  "plan|${sq}|larger than the domain|5|--radius|20|--clearance|0|${small}|${outs}"
  "plan|${sq}|does not exist|5|--radius|0.5|${small}|-o|${nodir}/p.csv|--svg|${OUT}/p.svg"
  "plan|${sq}|does not exist|5|--radius|0.5|${small}|-o|${OUT}/p.csv|--report|${nodir}/p.json"
  "plan|${sq}|is not a directory|5|--radius|0.5|${small}|-o|${OUT}/p.csv|--svg|${WORK}/empty.off/p.svg"
  "plan|${sq}|cannot write a path in this format|5|--radius|0.5|${small}|-o|${OUT}/p.png|--svg|${OUT}/p.svg"
  "plan|${sq}|this is a directory|5|--radius|0.5|${small}|-o|${OUT}/p.csv|--report|${OUT}"
  "plan|${sq}|same file|5|--radius|0.5|${small}|-o|${OUT}/p.json|--report|${OUT}/p.json"
  "plan|${sq}|input of the command|5|--radius|0.5|${small}|-o|${OUT}/p.csv|--report|${sq}"
  "plan|${DATA}/sphere.off|sphere|3|--radius|0.1|${outs}"
  "plan|${sq}|radius.*positive|5|--method|boustrophedon|--radius|0|${outs}"
  "plan|${sq}|too large for this domain|5|--method|boustrophedon|--radius|6|${small}|${outs}"
  "plan|${sq}|does not exist|5|--method|boustrophedon|--radius|0.5|-o|${OUT}/p.csv|--svg|${nodir}/p.svg"
  "plan|${sq}|cannot write a path in this format|5|--method|boustrophedon|--radius|0.5|-o|${OUT}/p.wkt"
  "evaluate|${sq}|radius: 'abc' is not a number|5|${WORK}/path.csv|--radius|abc|--report|${OUT}/e.json"
  "evaluate|${sq}|does not exist|5|${WORK}/path.csv|--radius|0.5|--json|--report|${nodir}/e.json"
  "evaluate|${sq}|input of the command|5|${WORK}/path.csv|--radius|0.5|--report|${WORK}/path.csv"
  "evaluate|${sq}|cannot open path file|2|${WORK}/no_path.csv|--radius|0.5|--report|${OUT}/e.json")
# a directory the program may not write into (meaningless for root, who may)
set(ro ${WORK}/read_only)
file(MAKE_DIRECTORY ${ro})
file(CHMOD ${ro} DIRECTORY_PERMISSIONS OWNER_READ OWNER_EXECUTE)
execute_process(COMMAND ${CMAKE_COMMAND} -E touch ${ro}/probe RESULT_VARIABLE probe)
if(probe EQUAL 0)
  file(REMOVE ${ro}/probe)
  message(STATUS "skip plan into a read-only directory: this user may write there anyway")
else()
  list(APPEND cases "plan|${sq}|cannot create a file in the directory|5|--radius|0.5|${small}|-o|${OUT}/p.csv|--svg|${ro}/p.svg")
endif()

# ---- issue 13: inputs that used to hang or pass silently are refused at once, by name
list(APPEND cases
  "info|${DATA}/bad/huge_count.off|claims 1000000000 vertices|2"
  "plan|${DATA}/bad/huge_count.off|claims 1000000000 vertices|2|--radius|0.1"
  "info|${DATA}/bad/huge_face_count.off|claims 1000000000 faces|2"
  "info|${DATA}/bad/huge_count.ply|claims 1000000000 vertex elements|2"
  "plan|${DATA}/bad/huge_count.dat|claims 1000000000 vertices|2|--radius|0.1"
  "info|${DATA}/bad/huge_hole_count.dat|claims 1000000000 holes|2"
  "info|${DATA}/bad/duplicate_face.off|duplicated face|2"
  "plan|${DATA}/bad/duplicate_face_flipped.off|duplicated face|2|--radius|0.1"
  "info|${DATA}/bad/degenerate_face.off|degenerate face|2"
  "info|${DATA}/bad/two_polygons.dat|holds 2 polygons|2"
  "info|${DATA}/bad/number_overflow.geojson|number overflow|2"
  "info|${DATA}/bad/property_before_element.ply|before any element|2"
  "info|${DATA}/bad/integer_coordinate.ply|CGAL reads it only as float or double|2"
  "plan|${DATA}/bad/spike.off|times longer than its median edge|2|--radius|0.05")

# domains too small to represent, or too small for their distance from the origin
file(WRITE ${WORK}/sq_1e-200.wkt "POLYGON((0 0, 1e-200 0, 1e-200 1e-200, 0 1e-200, 0 0))\n")
file(WRITE ${WORK}/sq_far.wkt "POLYGON((1e10 1e10, 1.0000000000001e10 1e10, 1.0000000000001e10 1.0000000000001e10, 1e10 1.0000000000001e10))\n")
list(APPEND cases
  "plan|${WORK}/sq_1e-200.wkt|between 1e-150 and 1e150 units across|2|--radius|1e-201"
  "plan|${WORK}/sq_far.wkt|translate the coordinates|2|--radius|1e-4")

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
  set(want_rc "")
  set(args "")
  list(LENGTH parts n)
  if(n GREATER 3)
    list(GET parts 3 want_rc)
  endif()
  if(n GREATER 4)
    list(SUBLIST parts 4 -1 args)
  endif()
  # (the timeout guards against a hang: sample_2.dat at radius 4, mostly tongues
  # that the safety net searches, takes about 25 s alone and more beside other tests)
  execute_process(COMMAND ${CGAL_QD} ${sub} ${file} ${args}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 180)
  set(ok TRUE)
  set(why "")
  if(NOT rc MATCHES "^[0-9]+$" OR rc EQUAL 0 OR rc GREATER 127)
    set(ok FALSE)
  endif()
  if(want_rc AND NOT rc EQUAL want_rc)
    set(ok FALSE)
    set(why "${why} (exit ${want_rc} expected)")
  endif()
  if(NOT err MATCHES "error")
    set(ok FALSE)
  endif()
  if(expect AND NOT err MATCHES "${expect}")
    set(ok FALSE)
    set(why "${why} (stderr should match '${expect}')")
  endif()
  if(rc EQUAL 5 AND err MATCHES "cgal_qd: topology")
    set(ok FALSE)
    set(why "${why} (an invalid argument must be refused before the computation)")
  endif()
  file(GLOB left RELATIVE ${OUT} ${OUT}/*)  # also matches .hidden files
  if(left)
    set(ok FALSE)
    set(why "${why} (left behind in ${OUT}: ${left})")
    file(REMOVE_RECURSE ${OUT})
    file(MAKE_DIRECTORY ${OUT})
  endif()
  string(REPLACE ";" " " shown "${sub} ${file} ${args}")
  if(ok)
    message(STATUS "ok   ${shown}: exit ${rc}")
  else()
    message(STATUS "FAIL ${shown}: exit '${rc}'${why}, stderr: ${err}")
    math(EXPR failures "${failures}+1")
  endif()
endforeach()
file(CHMOD ${ro} DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

# ---- inputs that used to hang (issue 13) are planned, within the time bound
# (10 x 2^-100 across: the square 10 across scaled by a power of two, see below)
file(WRITE ${WORK}/sq_1e-30.wkt "POLYGON((0 0, 7.888609052210118e-30 0, 7.888609052210118e-30 7.888609052210118e-30, 0 7.888609052210118e-30, 0 0))\n")
# The quad mesh of the ASan finding: a 10 x 10 square of unit quads (OBJ) less the
# 2 x 2 quads in its middle, planned with radius 0.2.
set(obj "")
foreach(j RANGE 10)
  foreach(i RANGE 10)
    string(APPEND obj "v ${i} ${j} 0\n")
  endforeach()
endforeach()
foreach(j RANGE 9)
  foreach(i RANGE 9)
    if(NOT (i GREATER_EQUAL 4 AND i LESS_EQUAL 5 AND j GREATER_EQUAL 4 AND j LESS_EQUAL 5))
      math(EXPR a "${j} * 11 + ${i} + 1")  # OBJ indices start at 1
      math(EXPR b "${a} + 1")
      math(EXPR c "${a} + 12")
      math(EXPR d "${a} + 11")
      string(APPEND obj "f ${a} ${b} ${c} ${d}\n")
    endif()
  endforeach()
endforeach()
file(WRITE ${WORK}/quad_hole.obj "${obj}")
# 40 tiny holes (0.4 x 0.4) in a 100 x 100 square: took 50 s (issue 13); they are
# islands by default, gone round by the path.
set(wkt "POLYGON((0 0, 100 0, 100 100, 0 100, 0 0)")
foreach(k RANGE 39)
  math(EXPR row "${k} / 8")
  math(EXPR col "${k} % 8")
  math(EXPR x "10 + ${col} * 11")
  math(EXPR y "12 + ${row} * 17")
  string(APPEND wkt ", (${x} ${y}, ${x} ${y}.4, ${x}.4 ${y}.4, ${x}.4 ${y}, ${x} ${y})")
endforeach()
file(WRITE ${WORK}/forty_holes.wkt "${wkt})\n")
set(good_runs
  "sq|plan|${sq}|--radius|1|--target-faces|2000|--foliation|harmonic"
  "tiny|plan|${WORK}/sq_1e-30.wkt|--radius|7.888609052210118e-31|--target-faces|2000|--foliation|harmonic"
  "gc|plan|${DATA}/geometry_collection.geojson|--radius|5|--target-faces|2000"
  "bom|plan|${DATA}/bom_field.geojson|--radius|5|--target-faces|2000"
  "antimeridian|plan|${DATA}/antimeridian.geojson|--radius|5|--target-faces|2000"
  "rational|plan|${DATA}/rational_pwh.dat|--radius|0.05|--target-faces|2000"
  "tiny_mesh|mesh|${WORK}/sq_1e-30.wkt|--target-faces|2000|-o|${WORK}/sq_1e-30.off"
  "tiny_off|plan|${WORK}/sq_1e-30.off|--radius|7.888609052210118e-31"
  "sample_2|plan|${DATA}/sample_2.dat|--radius|4"
  "quad_hole|plan|${WORK}/quad_hole.obj|--radius|0.2"
  "forty_holes|plan|${WORK}/forty_holes.wkt|--radius|1|--target-faces|5000")
foreach(g ${good_runs})
  string(REPLACE "|" ";" parts "${g}")
  list(GET parts 0 tag)
  list(SUBLIST parts 1 -1 args)
  set(extra "")
  list(GET parts 1 sub)
  if(sub STREQUAL "plan")
    set(extra --report ${WORK}/good_${tag}.json -o ${WORK}/good_${tag}.csv)
  endif()
  execute_process(COMMAND ${CGAL_QD} ${args} ${extra} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 180)
  string(REPLACE ";" " " shown "${args}")
  if(rc EQUAL 0)
    message(STATUS "ok   ${shown}")
  else()
    message(STATUS "FAIL ${shown}: exit '${rc}' (expected 0), stderr: ${err}")
    math(EXPR failures "${failures}+1")
  endif()
endforeach()
# The square 10 x 2^-100 across gives the path of the square 10 across, scaled: same
# lanes, coverage and length within 1 % (the computation runs on the domain divided
# by a power of two: from the polygon the plans agree to 1e-11; the mesh written by
# `cgal_qd mesh` is another mesh, within 6 %), length 2^-100 = 7.8886e-31 times (from the report,
# in input units). The harmonic foliation on both: a mesh input has no flat one, and
# on the square the two are within 0.2 %, so which one the 10 x 10 plan keeps is
# not what this checks.
function(report_number file key out)
  if(NOT EXISTS ${file})
    set(${out} "" PARENT_SCOPE)
    return()
  endif()
  file(READ ${file} j)
  string(JSON v ERROR_VARIABLE e GET "${j}" ${key})
  set(${out} "${v}" PARENT_SCOPE)
endfunction()
foreach(tiny tiny tiny_off)
  report_number(${WORK}/good_sq.json "path;lanes" lanes_big)
  report_number(${WORK}/good_${tiny}.json "path;lanes" lanes_tiny)
  report_number(${WORK}/good_sq.json "measures;coverage_rate" cov_big)
  report_number(${WORK}/good_${tiny}.json "measures;coverage_rate" cov_tiny)
  report_number(${WORK}/good_sq.json "path;length" len_big)
  report_number(${WORK}/good_${tiny}.json "path;length" len_tiny)
  set(ok FALSE)
  set(len_tol 7) # (1 % of the mantissa; the plan on the mesh `cgal_qd mesh` wrote: 6 %)
  if(tiny STREQUAL "tiny_off")
    set(len_tol 32)
  endif()
  if(lanes_big AND lanes_tiny AND cov_big AND cov_tiny AND len_big AND len_tiny)
    # CMake has no floating point: compare through the digits of the mantissas
    string(REGEX REPLACE "^([0-9]+)\\.([0-9][0-9][0-9]).*" "\\1\\2" cb "${cov_big}")
    string(REGEX REPLACE "^([0-9]+)\\.([0-9][0-9][0-9]).*" "\\1\\2" ct "${cov_tiny}")
    string(REGEX MATCH "e-([0-9]+)$" exp_tiny "${len_tiny}")
    string(REGEX REPLACE "^([0-9])\\.?([0-9][0-9]).*" "\\1\\2" mt "${len_tiny}")
    string(REGEX REPLACE "^([0-9])([0-9])\\.?([0-9]).*" "\\1\\2\\3" mb "${len_big}")
    math(EXPR dcov "${cb} - ${ct}")
    math(EXPR dlen "${mb} * 78886 / 100000 - ${mt}") # (the big one's mantissa times 2^-100 / 1e-31)
    if(lanes_big EQUAL lanes_tiny AND dcov GREATER_EQUAL -10 AND dcov LESS_EQUAL 10 AND exp_tiny STREQUAL "e-29"
       AND dlen GREATER_EQUAL -${len_tol} AND dlen LESS_EQUAL ${len_tol})
      set(ok TRUE)
    endif()
  endif()
  if(ok)
    message(STATUS "ok   the ${tiny} square's plan is the 10 x 10 one scaled: ${lanes_tiny} lanes, coverage ${cov_tiny}, length ${len_tiny}")
  else()
    message(STATUS "FAIL ${tiny} vs 10 x 10 square: lanes ${lanes_tiny} / ${lanes_big}, coverage ${cov_tiny} / ${cov_big}, length ${len_tiny} / ${len_big}")
    math(EXPR failures "${failures}+1")
  endif()
endforeach()

# ---- a good run writes every output, and nothing else
set(GOOD ${WORK}/good)
file(REMOVE_RECURSE ${GOOD})
file(MAKE_DIRECTORY ${GOOD})
execute_process(COMMAND ${CGAL_QD} plan ${sq} --radius 1 --target-faces 2000 -o ${GOOD}/p.csv --svg ${GOOD}/p.svg
                        --report ${GOOD}/p.json
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
file(GLOB written RELATIVE ${GOOD} ${GOOD}/*)
list(SORT written)
if(rc EQUAL 0 AND "${written}" STREQUAL "p.csv;p.json;p.svg")
  message(STATUS "ok   a good plan writes p.csv, p.json, p.svg and no temporary")
else()
  message(STATUS "FAIL a good plan: exit '${rc}', files '${written}', stderr: ${err}")
  math(EXPR failures "${failures}+1")
endif()
if(failures GREATER 0)
  message(FATAL_ERROR "${failures} bad-input cases misbehaved")
endif()
