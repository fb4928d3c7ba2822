cmake_minimum_required(VERSION 3.19)  # string(JSON)
# `cgal_qd plan` on a real field with three small obstacles (test/data/
# ee_field_103_obstacles.wkt, lon/lat, tool radius 1.5 m): by default the three holes
# (14, 2.8 and 5 m across, the field ~190 m) are islands; the report lists them, the
# mesh is made for the tool (no mesh warning), no move is joined straight, and the
# path stays inside the domain. `--island-size 0` keeps them as holes (no islands,
# 2h - 2 = 4 zeros); `--island-size -1` and `--island-size x` exit 5.
#
# sample_2.dat (11 holes, all islands by default, corridors about twice the clearance
# wide): the point check finds no missed point, thanks to the spurs into the tongues
# of the free space that the mesh's clearance curve stops short of.
#
# Without --island-size, a domain with big holes is planned twice, with the holes as
# holes and as islands, and the better path kept: on the three-hole donut every hole
# becomes an island (1.59 -> 1.23 x the lower bound; the fans round the holes are
# gone); on an annulus the hole stays a hole (rings round it, a handful of turns,
# against some 120 as an island). The four-hole domain's convex corners, which the
# mesh's clearance curve cuts, get spurs: no missed point. A mesh's holes are filled
# as islands the same way (terrain_three_lakes.off). A disk whose best rectangle
# corners are close in lane excess is planned with each (pgn_holes.dat). A
# polygon domain is also planned with the flat foliation (straight lanes, two sweep
# directions) and the better path kept: the four-hole domain keeps it.
# A closed surface is planned with each of its Strebel forms that its lane excess ranks
# close to the best, and with the sums and differences of the best three (the torus,
# eight.off, the genus-4 pillow), and the shorter path kept.
#
# Usage: cmake -DCGAL_QD=<cgal_qd> -DFIELD=<wkt> -DSAMPLE2=<dat> -DDONUT=<wkt> -DANNULUS=<wkt>
#        -DFOUR=<wkt> -DPGN=<dat> -DTERRAIN=<off> -DTORUS=<obj> -DEIGHT=<off> -DPILLOW=<off> -DWORK=<scratch dir> -P cli_islands.cmake
file(MAKE_DIRECTORY ${WORK})
include(${CMAKE_CURRENT_LIST_DIR}/cli_check.cmake)

# Checks that the report `j` planned `splits` island splits and kept `islands` islands.
macro(check_islands tag splits islands)
  string(JSON n LENGTH "${j}" islands candidates)
  check("${tag}: ${splits} island splits planned (${n})" n EQUAL ${splits})
  string(JSON n LENGTH "${j}" islands islands)
  check("${tag}: ${islands} holes kept as islands (${n})" n EQUAL ${islands})
endmacro()

# Checks that the report `j` kept the foliation `kept` and skipped first the run
# labelled `skipped` by its lane excess.
macro(check_kept_and_skipped tag kept skipped)
  string(JSON foliation GET "${j}" foliation)
  check("${tag}: the ${kept} foliation kept (${foliation})" foliation STREQUAL "${kept}")
  string(JSON first_skipped GET "${j}" candidates skipped 0)
  check("${tag}: ${skipped} skipped by its lane excess (${first_skipped})"
        first_skipped MATCHES "^${skipped} \\(lane excess")
endmacro()

# Runs `cgal_qd plan ARGN --report WORK/TAG.json`, checks it exits 0, reads the report into `j`.
macro(plan_report tag)
  execute_process(COMMAND ${CGAL_QD} plan ${ARGN} --report ${WORK}/${tag}.json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  check("${tag}: plan exits 0 (${rc})" rc EQUAL 0)
  file(READ ${WORK}/${tag}.json j)
endmacro()


execute_process(COMMAND ${CGAL_QD} plan ${FIELD} --radius 1.5 --report ${WORK}/islands.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
check("plan exits 0 (${rc})" rc EQUAL 0)
file(READ ${WORK}/islands.json j)
string(JSON n LENGTH "${j}" islands islands)
check("three islands (${n})" n EQUAL 3)
string(JSON zeros LENGTH "${j}" zeros)
check("a disk: no zeros (${zeros})" zeros EQUAL 0)
string(JSON narrow GET "${j}" path narrow_passages)
check("no narrow passage (${narrow})" narrow EQUAL 0)
string(JSON outside GET "${j}" measures length_outside_domain)
check("nothing outside the domain (${outside})" outside EQUAL 0)
check("no mesh warning" NOT err MATCHES "remesh")
check("nothing joined straight" NOT j MATCHES "joined straight")
# a field of 6 800 m2 at R = 1.5 m: every candidate within the default budget; the
# three flat directions planned, the harmonic split (its leaves fan out from the
# obstacles: lane excess 1.11 on its own mesh) only decomposed, on a coarse mesh, and
# skipped (its path was 10 % longer than the flat one's)
string(JSON n LENGTH "${j}" candidates planned)
check("ee field: three candidates planned (${n})" n EQUAL 3)
string(JSON n LENGTH "${j}" candidates skipped)
check("ee field: one candidate skipped (${n})" n EQUAL 1)
string(JSON skipped GET "${j}" candidates skipped 0)
check("ee field: the harmonic split skipped by its lane excess (${skipped})"
      skipped MATCHES "^3 of 3 holes as islands \\(lane excess 1\\.[0-9]+ > 1\\.05")
string(JSON foliation GET "${j}" foliation)
check("ee field: the flat foliation kept (${foliation})" foliation STREQUAL "flat")
# The lanes' margin: the flat foliation's straight lanes have exact gaps, so they
# are 2R(1 - 0.01) apart (0.05 before session 23, 5 % more lanes); the kept flat
# path is then no longer than the boustrophedon's at the same R and clearance
# (session 23: 0.983 of it; 1.017 at the margin of 0.05).
string(JSON margin GET "${j}" lane_margin)
check("ee field: the kept flat run's lane margin is 0.01 (${margin})" margin EQUAL 0.01)
string(JSON qd_length GET "${j}" measures length)
plan_report(ee_bcd ${FIELD} --radius 1.5 --method boustrophedon --quiet)
string(JSON bcd_length GET "${j}" measures length)
check("ee field: the QD path no longer than the boustrophedon's (${qd_length} against ${bcd_length})"
      qd_length LESS_EQUAL ${bcd_length})
plan_report(ee_wide ${FIELD} --radius 1.5 --lane-margin 0.05 --foliation flat --flat-directions 1 --quiet)
string(JSON margin GET "${j}" lane_margin)
check("ee field: --lane-margin 0.05 is used (${margin})" margin EQUAL 0.05)
string(JSON wide_length GET "${j}" measures length)
plan_report(ee_narrow ${FIELD} --radius 1.5 --foliation flat --flat-directions 1 --quiet)
string(JSON narrow_length GET "${j}" measures length)
check("ee field, flat: 0.05 is longer than the automatic margin (${wide_length} against ${narrow_length})"
      wide_length GREATER narrow_length)
foreach(bad 0.5 -0.1 x)
  execute_process(COMMAND ${CGAL_QD} plan ${FIELD} --radius 1.5 --lane-margin ${bad}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  check("--lane-margin ${bad} exits non-zero (${rc})" NOT rc EQUAL 0)
  check("--lane-margin ${bad}: the error names the option" err MATCHES "--lane-margin")
endforeach()

execute_process(COMMAND ${CGAL_QD} plan ${FIELD} --radius 1.5 --island-size 0 --report ${WORK}/holes.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
check("--island-size 0 exits 0 (${rc})" rc EQUAL 0)
file(READ ${WORK}/holes.json j)
string(JSON n LENGTH "${j}" islands islands)
check("--island-size 0: no island (${n})" n EQUAL 0)
string(JSON zeros LENGTH "${j}" zeros)
check("--island-size 0: 4 zeros (${zeros})" zeros EQUAL 4)

execute_process(COMMAND ${CGAL_QD} plan ${SAMPLE2} --radius 1.5 --check --quiet --report ${WORK}/sample_2.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
check("sample_2: plan --check exits 0 (${rc})" rc EQUAL 0)
file(READ ${WORK}/sample_2.json j)
string(JSON missed GET "${j}" point_check missed)
check("sample_2: no missed point (${missed})" missed EQUAL 0)
string(JSON spurs GET "${j}" path spurs)
check("sample_2: spurs into the tongues (${spurs})" spurs GREATER 0)
string(JSON outside GET "${j}" measures length_outside_domain)
check("sample_2: nothing outside the domain (${outside})" outside EQUAL 0)
# Its tongues and rounded corners, where the witnesses of a missed point are a
# sliver that rings of candidates miss: the safety net climbs the distance to one.
# So every flat direction misses no point either, and the flat foliation (2.32 x
# the lower bound) is kept over the harmonic one (2.97, session 18).
string(JSON foliation GET "${j}" foliation)
check("sample_2: the flat foliation kept (${foliation})" foliation STREQUAL "flat")
string(JSON ratio GET "${j}" measures length_ratio)
check("sample_2: length ratio <= 2.5 (${ratio})" ratio LESS_EQUAL 2.5)
string(JSON planned LENGTH "${j}" flat planned)
math(EXPR last "${planned} - 1")
foreach(k RANGE ${last})
  string(JSON m GET "${j}" flat planned ${k} missed_points)
  check("sample_2: flat direction ${k} misses no point (${m})" m EQUAL 0)
endforeach()

# The donut's disk (every hole an island) has evenly spaced leaves (lane excess 1.00)
# and is planned beside the flat runs, and kept (1.194 against 1.196 x the lower
# bound); its holes-as-holes split (excess 1.9: 1.56 x) is skipped after screening.
plan_report(donut ${DONUT} --radius 0.15 --quiet)
check_islands(donut 1 3)
check_kept_and_skipped(donut harmonic "0 of 3 holes as islands")
string(JSON ratio GET "${j}" measures length_ratio)
check("donut: length ratio <= 1.30 (${ratio})" ratio LESS_EQUAL 1.30)
# with room for two of its candidates: the split with every hole an island and the
# best flat direction; the holes-as-holes split and the other directions skipped
string(JSON work GET "${j}" candidates work_each)
string(JSON best_flat GET "${j}" flat planned 0 sweep_angle_deg)
string(JSON planned LENGTH "${j}" candidates planned)
string(JSON skipped LENGTH "${j}" candidates skipped)
math(EXPR others "${planned} + ${skipped} - 2")
string(REGEX REPLACE "\\..*" "" whole "${work}")
math(EXPR two_runs "(${whole} + 1) * 2") # (a little over two runs' work)
plan_report(donut_budget ${DONUT} --radius 0.15 --candidate-budget ${two_runs} --quiet)
string(JSON n LENGTH "${j}" candidates planned)
string(JSON s LENGTH "${j}" candidates skipped)
check("donut, budget of two runs: two planned, the other ${others} skipped (${n}, ${s})" n EQUAL 2 AND s EQUAL others)
string(JSON first GET "${j}" candidates planned 0)
string(JSON second GET "${j}" candidates planned 1)
check("donut, budget of two runs: every hole an island first (${first})" first MATCHES "^3 of 3 holes as islands")
string(JSON flat_angle GET "${j}" flat planned 0 sweep_angle_deg)
check("donut, budget of two runs: then the best flat direction (${second}: ${flat_angle}, ${best_flat})"
      second MATCHES "^flat" AND flat_angle STREQUAL "${best_flat}")

# The annulus's rings (lane excess 1.01) beat straight lanes (319 against 356); the
# split with its hole an island, a disk whose leaves fan out (1.20: 409), is skipped.
plan_report(annulus ${ANNULUS} --radius 0.3 --quiet)
check_islands(annulus 1 0)
check_kept_and_skipped(annulus harmonic "1 of 1 holes as islands")
string(JSON turns GET "${j}" measures turns)
check("annulus: rings, at most 20 turns (${turns})" turns LESS_EQUAL 20)

# The four-hole domain by default: the flat foliation's straight lanes (the two
# best-estimated sweep directions and the best one's perpendicular planned) beat the harmonic one's (1.29 against 1.42 x the lower bound);
# the kept path is no longer than either direction's, and misses no point.
plan_report(four ${FOUR} --radius 0.15 --check --quiet)
string(JSON missed GET "${j}" point_check missed)
check("four-hole: no missed point (${missed})" missed EQUAL 0)
string(JSON ratio GET "${j}" measures length_ratio)
check("four-hole: length ratio <= 1.35 (${ratio})" ratio LESS_EQUAL 1.35)
string(JSON foliation GET "${j}" foliation)
check("four-hole: the flat foliation kept (${foliation})" foliation STREQUAL "flat")
string(JSON planned LENGTH "${j}" flat planned)
check("four-hole: three flat directions planned (${planned})" planned EQUAL 3)
string(JSON from GET "${j}" flat planned 2 from)
check("four-hole: the third direction is the best one's perpendicular (${from})" from STREQUAL "perpendicular")
string(JSON kept GET "${j}" measures length)
foreach(k 0 1 2)
  string(JSON len GET "${j}" flat planned ${k} length)
  check("four-hole: the kept path (${kept}) is no longer than flat direction ${k} (${len})" kept LESS_EQUAL ${len})
endforeach()
string(JSON used GET "${j}" flat used)
plan_report(four_fixed ${FOUR} --radius 0.15 --foliation flat --sweep-angle ${used} --quiet)
string(JSON n LENGTH "${j}" flat planned)
check("four-hole, --sweep-angle: one direction planned (${n})" n EQUAL 1)
string(JSON ratio GET "${j}" measures length_ratio)
check("four-hole, --sweep-angle ${used}: length ratio <= 1.35 (${ratio})" ratio LESS_EQUAL 1.35)

# With its holes as islands pgn_holes.dat is a disk whose two best rectangle corner
# sets are within 10 % in lane excess (1.30 and 1.40): both are planned, the shorter
# path kept; no set planned has more lane excess than one left out.
plan_report(pgn_harmonic ${PGN} --radius 0.15 --foliation harmonic --quiet)
string(JSON foliation GET "${j}" foliation)
check("pgn_holes, --foliation harmonic (${foliation})" foliation STREQUAL "harmonic")
string(JSON planned LENGTH "${j}" disk_corners planned)
check("pgn_holes: two disk corner sets planned (${planned})" planned EQUAL 2)
string(JSON kept GET "${j}" measures length)
string(JSON sets LENGTH "${j}" disk_corners lane_excess)
math(EXPR last_set "${sets} - 1")
set(planned_sets "")
math(EXPR last "${planned} - 1")
foreach(k RANGE ${last})
  string(JSON len GET "${j}" disk_corners planned ${k} length)
  string(JSON set GET "${j}" disk_corners planned ${k} set)
  list(APPEND planned_sets ${set})
  check("pgn_holes: the kept path (${kept}) is no longer than planned set ${k} (${len})" kept LESS_EQUAL ${len})
endforeach()
foreach(a ${planned_sets})
  string(JSON ea GET "${j}" disk_corners lane_excess ${a})
  foreach(b RANGE ${last_set})
    list(FIND planned_sets ${b} found)
    if(found EQUAL -1)
      string(JSON eb GET "${j}" disk_corners lane_excess ${b})
      check("pgn_holes: planned set ${a} (excess ${ea}) is not worse than set ${b} left out (${eb})" ea LESS_EQUAL ${eb})
    endif()
  endforeach()
endforeach()

# The candidate budget (--candidate-budget): room for one run's work only, and the
# disk's other corner set is left out, listed as skipped; the decomposition's own
# corners are kept.
string(JSON work GET "${j}" candidates work_each)
string(JSON first_set GET "${j}" disk_corners planned 0 set)
plan_report(pgn_budget ${PGN} --radius 0.15 --foliation harmonic --island-size all --candidate-budget ${work} --quiet)
string(JSON n LENGTH "${j}" candidates planned)
check("pgn_holes, budget of one run: one run planned (${n})" n EQUAL 1)
string(JSON skipped GET "${j}" candidates skipped 0)
check("pgn_holes, budget of one run: the other corner set skipped (${skipped})" skipped MATCHES "other disk corners")
string(JSON used GET "${j}" disk_corners used)
check("pgn_holes, budget of one run: the decomposition's corners (${used}, ${first_set})" used EQUAL ${first_set})
foreach(bad 0 -5 x)
  execute_process(COMMAND ${CGAL_QD} plan ${PGN} --radius 0.15 --candidate-budget ${bad}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  check("--candidate-budget ${bad} exits non-zero (${rc}) naming the option" NOT rc EQUAL 0 AND err MATCHES "candidate-budget")
endforeach()

# the terrain's lakes filled as islands: rows across the terrain instead of fans
# into every lake (1.67 -> 1.34 x the lower bound, 454 -> 115 turns)
plan_report(terrain ${TERRAIN} --radius 1.5 --check --quiet)
check_islands(terrain 2 3)
string(JSON missed GET "${j}" point_check missed)
check("terrain: no missed point (${missed})" missed EQUAL 0)
string(JSON ratio GET "${j}" measures length_ratio)
check("terrain: length ratio <= 1.45 (${ratio})" ratio LESS_EQUAL 1.45)
string(JSON turns GET "${j}" measures turns)
check("terrain: at most 200 turns (${turns})" turns LESS_EQUAL 200)
string(JSON outside GET "${j}" measures length_outside_domain)
check("terrain: nothing outside the domain (${outside})" outside EQUAL 0)

# A closed surface's Strebel forms are candidates. On the torus of revolution
# (torus.obj) harmonic form 0's leaves are the meridians, crowded on the inside by
# (R + r)/(R - r) along each leaf (1.50 x the lower bound, 86 turns); form 1's are the
# parallels, evenly spaced along each (1.33, 18 turns). The lane excess ranks them so
# (1.20 against 1.02): form 1 is planned, form 0 skipped; --strebel-form K plans K.
plan_report(torus ${TORUS} --radius 0.1 --quiet)
string(JSON used GET "${j}" strebel_forms used)
check("torus: the parallels' form kept (${used})" used EQUAL 1)
string(JSON n LENGTH "${j}" strebel_forms planned)
check("torus: one form planned (${n})" n EQUAL 1)
string(JSON skipped GET "${j}" candidates skipped)
check("torus: form 0 skipped by its lane excess (${skipped})" skipped MATCHES "harmonic form 0 \\(lane excess")
check("torus: the sum and difference of its forms ranked and skipped (${skipped})"
      skipped MATCHES "omega_0 \\+ omega_1 \\(lane excess" AND skipped MATCHES "omega_0 - omega_1 \\(lane excess")
string(JSON kept_length GET "${j}" measures length)
string(JSON kept_ratio GET "${j}" measures length_ratio)
check("torus: length ratio <= 1.4 (${kept_ratio})" kept_ratio LESS_EQUAL 1.4)
string(JSON margin GET "${j}" lane_margin)
check("torus: lane margin 0.05 (gaps measured as chords) (${margin})" margin EQUAL 0.05)
plan_report(torus_form0 ${TORUS} --radius 0.1 --strebel-form 0 --quiet)
string(JSON length0 GET "${j}" measures length)
string(JSON ratio0 GET "${j}" measures length_ratio)
check("torus, --strebel-form 0: the meridians, >= 1.45 x the lower bound (${ratio0})" ratio0 GREATER_EQUAL 1.45)
check("torus: the kept path shorter than form 0's (${kept_length}, ${length0})" kept_length LESS length0)
plan_report(torus_form1 ${TORUS} --radius 0.1 --strebel-form 1 --quiet)
string(JSON length1 GET "${j}" measures length)
check("torus, --strebel-form 1: the default's path (${length1}, ${kept_length})" length1 STREQUAL kept_length)
string(JSON n LENGTH "${j}" candidates skipped)
check("torus, --strebel-form 1: nothing skipped (${n})" n EQUAL 0)
# A closed surface of genus 4 (examples/data/pillow_four_holes.off): eight forms, each
# decomposed and ranked by its lane excess; the forms far above the least (up to 11 x
# longer paths: lanes crowding into 120 sliver cells) are skipped, the few within
# 10 % planned, the shortest kept.
plan_report(pillow ${PILLOW} --radius 0.3 --check --quiet)
string(JSON planned LENGTH "${j}" strebel_forms planned)
string(JSON skipped LENGTH "${j}" candidates skipped)
math(EXPR forms "${planned} + ${skipped}")
check("pillow: 8 forms and the 6 sums and differences of the best three ranked (${forms})" forms EQUAL 14)
check("pillow: 2 to 4 forms planned (${planned})" planned GREATER_EQUAL 2 AND planned LESS_EQUAL 4)
string(JSON why GET "${j}" candidates skipped 0)
check("pillow: the skipped ones by their lane excess (${why})" why MATCHES "lane excess")
string(JSON kept_length GET "${j}" measures length)
math(EXPR last "${planned} - 1")
foreach(k RANGE ${last})
  string(JSON length GET "${j}" strebel_forms planned ${k} length)
  string(JSON excess GET "${j}" strebel_forms planned ${k} lane_excess)
  check("pillow: the kept path is no longer than planned run ${k}'s (excess ${excess}) (${kept_length}, ${length})"
        kept_length LESS_EQUAL length)
endforeach()
string(JSON missed GET "${j}" point_check missed)
check("pillow: no missed point (${missed})" missed EQUAL 0)
string(JSON ratio GET "${j}" measures length_ratio)
check("pillow: length ratio <= 2.1 (${ratio})" ratio LESS_EQUAL 2.1)
string(JSON warnings LENGTH "${j}" warnings)
check("pillow: no warning (${warnings})" warnings EQUAL 0)
# with a budget of one run: the form of least lane excess only (the first planned above)
string(JSON work GET "${j}" candidates work_each)
string(JSON best_excess GET "${j}" strebel_forms planned 0 lane_excess)
plan_report(pillow_budget ${PILLOW} --radius 0.3 --candidate-budget ${work} --quiet)
string(JSON n LENGTH "${j}" strebel_forms planned)
check("pillow, budget of one run: one form planned (${n})" n EQUAL 1)
string(JSON excess GET "${j}" strebel_forms planned 0 lane_excess)
check("pillow, budget of one run: the least excess's run (${excess}, ${best_excess})" excess STREQUAL best_excess)
check("pillow, budget of one run: the others skipped, some over the budget" j MATCHES "over the candidate budget")
# Genus 2 (eight.off): the difference omega_0 - omega_3 of its two best forms has
# leaves more even than either's (lane excess 1.53 against 2.12 and 2.20): it is kept,
# 1.71 x the lower bound against 1.81 for form 3 alone.
plan_report(eight ${EIGHT} --radius 0.03 --check --quiet)
string(JSON used GET "${j}" strebel_forms used)
check("eight: a combination of two forms kept (${used})" used MATCHES "^omega_[0-3] [-+] omega_[0-3]$")
string(JSON ratio GET "${j}" measures length_ratio)
check("eight: length ratio <= 1.75 (${ratio})" ratio LESS_EQUAL 1.75)
string(JSON missed GET "${j}" point_check missed)
check("eight: no missed point (${missed})" missed EQUAL 0)
string(JSON kept_length GET "${j}" measures length)
plan_report(eight_form3 ${EIGHT} --radius 0.03 --strebel-form 3 --quiet)
string(JSON length3 GET "${j}" measures length)
check("eight: shorter than form 3 alone (${kept_length}, ${length3})" kept_length LESS length3)

foreach(bad "${TORUS};--strebel-form;2" "${TORUS};--strebel-form;x" "${TORUS};--strebel-form;-1"
            "${TERRAIN};--strebel-form;0" "${FIELD};--strebel-form;0")
  execute_process(COMMAND ${CGAL_QD} plan ${bad} --radius 0.1 --quiet
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  check("${bad} exits non-zero (${rc}) naming the option" NOT rc EQUAL 0 AND err MATCHES "strebel-form")
endforeach()

foreach(bad "--foliation;straight" "--foliation;harmonic;--sweep-angle;10" "--sweep-angle;x")
  execute_process(COMMAND ${CGAL_QD} plan ${FIELD} --radius 1.5 ${bad}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  check("${bad} exits non-zero (${rc}) naming the option" NOT rc EQUAL 0 AND err MATCHES "foliation|sweep-angle")
endforeach()

foreach(bad -1 x nan)
  execute_process(COMMAND ${CGAL_QD} plan ${FIELD} --radius 1.5 --island-size ${bad}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  check("--island-size ${bad} exits 5 (${rc}) naming the option" rc EQUAL 5 AND err MATCHES "island-size")
endforeach()

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} checks failed")
endif()
