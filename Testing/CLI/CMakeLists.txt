# The quadlayout CLI as users run it: exit codes, the JSON keys scripts depend on, the files of
# `run`, and the error messages for bad input.
set(cli "$<TARGET_FILE:quadlayout>")
set(shared_real "${QUADLAYOUT_SHARED_DIR}/data/real")
set(out "${CMAKE_CURRENT_BINARY_DIR}/run-output")

# NEEDS: input files from the shared folder (absent: the test skips, or fails when
# QUADLAYOUT_REQUIRE_SHARED_DATA is on); REJECT: patterns the output must not match; COMPARE: a
# second command line whose output must give the same group 1 of COMPARE_REGEX; STDERR: a file
# the command's stderr is saved to; PREFIX: the test name's first part (CLI; Testing/Reliability
# registers its tests with it too).
function(quadlayout_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "EXIT;COMPARE_REGEX;STDERR;PREFIX"
    "COMMAND;REGEX;FILES;CLEAN;NEEDS;REJECT;COMPARE")
  if (NOT arg_PREFIX)
    set(arg_PREFIX CLI)
  endif ()
  # Lists travel to the script joined by "|" (a ";" would split the -D argument).
  foreach (list COMMAND REGEX FILES NEEDS REJECT COMPARE)
    string(REPLACE ";" "|" ${list} "${arg_${list}}")
  endforeach ()
  add_test(NAME "${arg_PREFIX}.${name}" COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=${COMMAND}"
    "-DEXPECT_EXIT=${arg_EXIT}" "-DEXPECT_REGEX=${REGEX}" "-DEXPECT_FILES=${FILES}"
    "-DCLEAN_DIR=${arg_CLEAN}" "-DNEEDS_FILES=${NEEDS}"
    "-DREQUIRE_NEEDED=${QUADLAYOUT_REQUIRE_SHARED_DATA}" "-DREJECT_REGEX=${REJECT}"
    "-DCOMPARE_COMMAND=${COMPARE}" "-DCOMPARE_REGEX=${arg_COMPARE_REGEX}"
    "-DSAVE_STDERR=${arg_STDERR}" -P "${PROJECT_SOURCE_DIR}/Testing/CLI/RunCommand.cmake")
  set_tests_properties("${arg_PREFIX}.${name}" PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: ")
endfunction()

quadlayout_cli_test(Help EXIT 0 COMMAND ${cli} --help REGEX "stats" "graph" "match" "run")
quadlayout_cli_test(StatsJson EXIT 0 COMMAND ${cli} stats --json
  REGEX "\"vertices\": [0-9]+" "\"faces\": [0-9]+" "\"boundary_loops\": [0-9]+"
    "\"euler_characteristic\": -?[0-9]+" "\"singularities\": [0-9]+" "\"separatrices\": [0-9]+"
    "\"base_complex_patches\": [0-9]+")
quadlayout_cli_test(GraphJson EXIT 0 COMMAND ${cli} graph --json --epsilon 0.05
  REGEX "\"graph_edges\": [0-9]+" "\"conflicts_disjunctive\": [0-9]+"
    "\"conflicts_diagonal\": [0-9]+" "\"graph_seconds\": [0-9.e-]+" "\"base_complex_patches\"")
quadlayout_cli_test(MatchJson EXIT 0 COMMAND ${cli} match --json --alpha 10
  REGEX "\"status\": \"Optimal\"" "\"objective\": [0-9.]+" "\"base_complex_objective\": [0-9.]+"
    "\"lower_bound\": [0-9.]+" "\"solve_seconds\": [0-9.e-]+" "\"graph_edges\"")
quadlayout_cli_test(RunWritesEverything EXIT 0 CLEAN "${out}"
  COMMAND ${cli} run -o "${out}" --grid 3 --no-picture
  REGEX "layout and remesh done"
  FILES "${out}/layout.vtp" "${out}/remeshed.vtp" "${out}/remeshed.obj" "${out}/stats.json")
quadlayout_cli_test(UnknownCommand EXIT 2 COMMAND ${cli} frobnicate REGEX "unknown command")
quadlayout_cli_test(BadOption EXIT 2 COMMAND ${cli} match --alpha -3 REGEX "--alpha expects")
quadlayout_cli_test(MissingFile EXIT 1 COMMAND ${cli} stats /nonexistent/mesh.obj
  REGEX "mesh.obj")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/part.stl" "solid part\nendsolid part\n")
quadlayout_cli_test(StlIsRefused EXIT 1 COMMAND ${cli} stats "${CMAKE_CURRENT_BINARY_DIR}/part.stl"
  REGEX "STL stores triangles only")
# Registered whether or not the shared folder is there: without it they skip (or fail, with
# QUADLAYOUT_REQUIRE_SHARED_DATA), they never vanish.
quadlayout_cli_test(InvalidMeshNamesTheFace EXIT 1 NEEDS "${shared_real}/bad/crane_spot_control.obj"
  COMMAND ${cli} stats "${shared_real}/bad/crane_spot_control.obj"
  REGEX "not a valid quad mesh" "face [0-9]+ has [35] corners, expected 4")
quadlayout_cli_test(RealMeshRun EXIT 0 CLEAN "${out}-fandisk" NEEDS "${shared_real}/qex_fandisk.obj"
  COMMAND ${cli} run "${shared_real}/qex_fandisk.obj" -o "${out}-fandisk" --no-picture
    --feature-angle 0
  REGEX "\"?layout patches\"? +94"
  FILES "${out}-fandisk/stats.json" "${out}-fandisk/remeshed.obj")

# The independent checker of the team (../shared/reference/quadcheck.py, stdlib Python) as an
# oracle on the remeshed output: pure quad, manifold, oriented, the input's χ, boundary loops and
# singular valences, every patch a 9×9 grid, and the reference prototype's patch count (DESIGN
# "Reference results", α = 10, ε = 0).
# Its own variable, not find_package(Python3): that would fix the interpreter VTK's Python
# wrapping must use (the one with vtkmodules) before QUADLAYOUT_WRAP_PYTHON is switched on.
find_program(QUADLAYOUT_CHECKER_PYTHON NAMES python3 HINTS /usr/bin
  DOC "Python 3 for the team's quadcheck.py (standard library only)")
set(quadcheck "${QUADLAYOUT_SHARED_DIR}/reference/quadcheck.py")
if (NOT QUADLAYOUT_CHECKER_PYTHON)
  message(WARNING "No python3 for quadcheck.py: the CLI.Quadcheck tests will fail")
endif ()
foreach (case IN ITEMS "qex_fandisk:94" "qex_botijo_quadcover:258" "qex_duck_miq8:131"
    "qm_aquadom_quad:15")
  string(REPLACE ":" ";" parts "${case}")
  list(GET parts 0 mesh)
  list(GET parts 1 patches)
  set(dir "${out}-${mesh}-k9")
  quadlayout_cli_test(Remesh.${mesh} EXIT 0 CLEAN "${dir}" NEEDS "${shared_real}/${mesh}.obj"
    COMMAND ${cli} run "${shared_real}/${mesh}.obj" -o "${dir}" --grid 9 --no-picture
      --feature-angle 0
    FILES "${dir}/remeshed.obj")
  set_tests_properties(CLI.Remesh.${mesh} PROPERTIES FIXTURES_SETUP remesh-${mesh})
  quadlayout_cli_test(Quadcheck.${mesh} EXIT 0 NEEDS "${quadcheck}" "${shared_real}/${mesh}.obj"
    COMMAND "${QUADLAYOUT_CHECKER_PYTHON}" "${quadcheck}" compare "${shared_real}/${mesh}.obj"
      "${dir}/remeshed.obj" --grid 9 --grid-exact --expect-patches ${patches}
    REGEX "RESULT: PASS")
  set_tests_properties(CLI.Quadcheck.${mesh} PROPERTIES FIXTURES_REQUIRED remesh-${mesh})
  # The default output (chord sizing, smoothing): the same checks but the grid, and the
  # element-quality table of the CLI.
  set(sized "${out}-${mesh}-sized")
  quadlayout_cli_test(RemeshSized.${mesh} EXIT 0 CLEAN "${sized}" NEEDS "${shared_real}/${mesh}.obj"
    COMMAND ${cli} run "${shared_real}/${mesh}.obj" -o "${sized}" --no-picture
      --feature-angle 0
    REGEX "element quality \\(Verdict\\)" "scaled_jacobian" "\"?sizing\"? +\"TargetEdgeLength\""
    FILES "${sized}/remeshed.obj" "${sized}/stats.json")
  set_tests_properties(CLI.RemeshSized.${mesh} PROPERTIES FIXTURES_SETUP remesh-sized-${mesh})
  quadlayout_cli_test(QuadcheckSized.${mesh} EXIT 0 NEEDS "${quadcheck}" "${shared_real}/${mesh}.obj"
    COMMAND "${QUADLAYOUT_CHECKER_PYTHON}" "${quadcheck}" compare "${shared_real}/${mesh}.obj"
      "${sized}/remeshed.obj" --expect-patches ${patches}
    REGEX "RESULT: PASS")
  set_tests_properties(CLI.QuadcheckSized.${mesh} PROPERTIES
    FIXTURES_REQUIRED remesh-sized-${mesh})
endforeach ()
# Sharp features (issue 15, DESIGN §8): counted by stats, off at 0, and `match --cut-features`
# computes the layout on the mesh cut open along them (the paper's method stays the default).
quadlayout_cli_test(StatsFeatures EXIT 0 NEEDS "${shared_real}/qex_fandisk.obj"
  COMMAND ${cli} stats "${shared_real}/qex_fandisk.obj" --json
  REGEX "\"feature_angle\": 35" "\"feature_edges\": [1-9]" "\"feature_curves\": [1-9]"
    "\"feature_corners\": [1-9]" "\"features_cut\": false")
quadlayout_cli_test(StatsFeaturesOff EXIT 0 NEEDS "${shared_real}/qex_fandisk.obj"
  COMMAND ${cli} stats "${shared_real}/qex_fandisk.obj" --json --feature-angle 0
  REGEX "\"feature_edges\": 0," "\"feature_curves\": 0,")
quadlayout_cli_test(MatchCutFeatures EXIT 0 NEEDS "${shared_real}/qex_fandisk.obj"
  COMMAND ${cli} match "${shared_real}/qex_fandisk.obj" --json --cut-features
  REGEX "\"features_cut\": true" "\"status\": \"Optimal\"" "\"feature_edges\": [1-9]")
# `run` with features on (the default 35°) remeshes the layout of the mesh cut along them, glued
# back (DESIGN §8, issue 15): on every shared CAD mesh, issue 15's independent criterion keeps
# at least 99 % of the input's sharp-edge samples and quadcheck.py accepts the output (the
# input's χ, boundary loops and singular valences). A mesh without sharp edges gives exactly the
# output of features off.
set(sharp_kept "${CMAKE_CURRENT_SOURCE_DIR}/../RealMeshes/sharp_edges_kept.py")
foreach (mesh IN ITEMS qex_fandisk qm_rockerarm quadwild_joint quadwild_joint_fine qm_aquadom_quad)
  set(dir "${out}-${mesh}-features")
  quadlayout_cli_test(RemeshFeatures.${mesh} EXIT 0 CLEAN "${dir}"
    NEEDS "${shared_real}/${mesh}.obj"
    COMMAND ${cli} run "${shared_real}/${mesh}.obj" -o "${dir}" --no-picture
    REJECT "warning: layout and remesh failed"
    FILES "${dir}/remeshed.obj" "${dir}/stats.json")
  set_tests_properties(CLI.RemeshFeatures.${mesh} PROPERTIES FIXTURES_SETUP features-${mesh})
  quadlayout_cli_test(SharpEdgesKept.${mesh} EXIT 0 NEEDS "${shared_real}/${mesh}.obj"
    COMMAND "${QUADLAYOUT_CHECKER_PYTHON}" "${sharp_kept}" "${shared_real}/${mesh}.obj"
      "${dir}/remeshed.obj" --min 0.99
    REGEX "kept: [0-9]+")
  quadlayout_cli_test(QuadcheckFeatures.${mesh} EXIT 0 NEEDS "${quadcheck}" "${shared_real}/${mesh}.obj"
    COMMAND "${QUADLAYOUT_CHECKER_PYTHON}" "${quadcheck}" compare "${shared_real}/${mesh}.obj"
      "${dir}/remeshed.obj"
    REGEX "RESULT: PASS")
  # stats.json's figures are the input's (quadcheck's), not the cut mesh's.
  quadlayout_cli_test(StatsDescribeTheInput.${mesh} EXIT 0 NEEDS "${quadcheck}"
    "${shared_real}/${mesh}.obj"
    COMMAND "${QUADLAYOUT_CHECKER_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/check_input_figures.py"
      "${QUADLAYOUT_CHECKER_PYTHON}" "${quadcheck}" "${shared_real}/${mesh}.obj" "${dir}"
    REGEX "RESULT: PASS")
  set_tests_properties(CLI.SharpEdgesKept.${mesh} CLI.QuadcheckFeatures.${mesh}
    CLI.StatsDescribeTheInput.${mesh} PROPERTIES FIXTURES_REQUIRED features-${mesh})
endforeach ()
# A glue without counts names the curve pieces that cannot agree; run cuts again without them
# instead of giving up the whole cut. qex_botijo_quadcover: a chord reaches both sides of one
# curve, split on one side only (a piece would need 0 segments); then the glued remesh, with
# every vertex of its curved creases kept and the quads along them smoothed under the sharp-edge
# guard, meets issue 10's bounds at once (area p99/p1 6.59 against 6.88; 99.1 % kept, uncut 19 %).
set(recut_dir "${out}-recut")
# `run` on the default path with features (KIND names the case), then the independent checks of
# its remeshed.obj: at least MINIMUM of the input's sharp-edge samples kept (sharp_edges_kept.py)
# and quadcheck's compare. REGEX / REJECT: what run's messages must and must not say.
# DEFAULT_PATH: run at its true defaults (ε = 0, 60 s limit) instead of ε = 0.05 and 3 s.
function(quadlayout_feature_run_test kind mesh input minimum)
  cmake_parse_arguments(PARSE_ARGV 4 arg "DEFAULT_PATH" "" "REGEX;REJECT")
  set(dir "${recut_dir}-${kind}-${mesh}")
  set(options --epsilon 0.05 --time-limit 3)
  if (arg_DEFAULT_PATH)
    set(options)
  endif ()
  quadlayout_cli_test(RemeshFeatures${kind}.${mesh} EXIT 0 CLEAN "${dir}" NEEDS "${input}"
    COMMAND ${cli} run "${input}" -o "${dir}" --no-picture ${options}
    REGEX ${arg_REGEX} REJECT ${arg_REJECT} FILES "${dir}/remeshed.obj")
  set_tests_properties(CLI.RemeshFeatures${kind}.${mesh} PROPERTIES
    FIXTURES_SETUP features-${kind}-${mesh})
  quadlayout_cli_test(SharpEdgesKept${kind}.${mesh} EXIT 0 NEEDS "${input}"
    COMMAND "${QUADLAYOUT_CHECKER_PYTHON}" "${sharp_kept}" "${input}" "${dir}/remeshed.obj"
      --min ${minimum}
    REGEX "kept: [0-9]+")
  quadlayout_cli_test(Quadcheck${kind}.${mesh} EXIT 0 NEEDS "${quadcheck}" "${input}"
    COMMAND "${QUADLAYOUT_CHECKER_PYTHON}" "${quadcheck}" compare "${input}" "${dir}/remeshed.obj"
    REGEX "RESULT: PASS")
  set_tests_properties(CLI.SharpEdgesKept${kind}.${mesh} CLI.Quadcheck${kind}.${mesh} PROPERTIES
    FIXTURES_REQUIRED features-${kind}-${mesh})
endfunction ()
quadlayout_feature_run_test(Recut qex_botijo_quadcover
  "${QUADLAYOUT_SHARED_DIR}/data/real/qex_botijo_quadcover.obj" 0.99
  REGEX "no segment counts glue.*their sums cannot all hold on arc [0-9]+ of chord [0-9]+"
    "cutting again without the [0-9]+ feature edges of those pieces"
  REJECT "uncut layout instead" "trying the uncut layout" "misses the quality bounds")
# crane_blub_quad: its first cut layout cannot glue (chord 44 = p + q beside chord 51 = p on one
# side of a curve, 44 = 51 = r on the other); run cuts again without the pieces of that conflict
# alone (FeatureGlue.cxx's leastConflictingArcs), twice, and the glued remesh keeps every
# sharp-edge sample (100 %; 95.7 % when the elastic program named an 8-edge piece outside the
# conflict, whose crease the re-cut then dropped).
quadlayout_feature_run_test(Recut crane_blub_quad "${shared_real}/crane_blub_quad.obj" 0.99
  REGEX "their sums cannot all hold on arc [0-9]+ of chord [0-9]+"
  REJECT "uncut layout instead" "trying the uncut layout" "misses the quality bounds")
# The large shared meshes with sharp edges (data/large), on the default path: at least 99 % of
# their sharp-edge samples kept and a valid output (hedgehog's 33 858 samples on its spikes,
# scorpion's 6 678, neptune's 18 528, whose first cut cannot glue and is cut again; 1-7 s each).
foreach (mesh IN ITEMS qm_hedgehog_spikes qm_scorpion qm_neptune)
  quadlayout_feature_run_test(Large ${mesh} "${QUADLAYOUT_SHARED_DIR}/data/large/${mesh}.obj" 0.99
    DEFAULT_PATH REJECT "uncut layout instead")
endforeach ()
# cylinder_f1500_s0: its tube between the rims has no singular vertex. Passed through, it fixed
# the caps' rim arcs at its edge counts, which a cap's chord could not match (10 against 9
# edges): cut again, then remeshed uncut by the inverted-element guard (19 % kept). Gridded as a
# band (BandGrid.h), the cut glues at once. Where a cap's chord runs rim to rim over 10 and 9
# edges, the circular rims' pieces take the 10 (one edge split in two, on the crease) rather than
# the 9 (a skipped rim vertex, off the crease by its sagitta: 94.3 % kept so), FeatureGlue.h's
# setPieceCosts; the glued remesh meets issue 10's bounds, so run keeps it.
quadlayout_feature_run_test(Band cylinder_f1500_s0
  "${QUADLAYOUT_SHARED_DIR}/data/quadriflow/cylinder_f1500_s0.obj" 0.99
  REJECT "cutting again" "uncut layout" "misses the quality bounds")
# suzanne_subdiv_f2000_s0, a smooth head whose > 35° edges are many short sets: with its curved
# creases kept at their vertices the glued remesh meets issue 10's bounds (area p99/p1 16.3
# against 26.6, aspect 5.37 against 6.06), so run keeps its cut: 98.9 % of the sharp-edge samples
# kept (97.9 % before CreaseSharpening.h), where the quality guard took the uncut layout before
# (7.3 %). 6 of its 11 lost samples came from one skipped vertex (OBJ vertex 1114, as all numbers
# here; a curved 5-edge piece at 4 segments, 6.5 tolerances off; the count program's integer
# optimum 152 against 154 with it kept) while a skip cost at most 8; at most 12 (FeatureGlue.h's
# setPieceCosts) it is kept: 1007 of 1017 (99.0 %; the default path gives the same remesh). The
# 10 others lay on crease edges of 35.1-43.3° still blunt after CreaseSharpening.h; with the
# chords across the quads that keep a crease held at 1 (FeatureGlue.h's arcsAcrossCreaseQuads)
# 1010 (99.3 %): 7 lost on 380-529 (every point of its quads pinned on curves), 564-565 and
# 1279-1291.
quadlayout_feature_run_test(Glued suzanne_subdiv_f2000_s0
  "${QUADLAYOUT_SHARED_DIR}/data/quadriflow/suzanne_subdiv_f2000_s0.obj" 0.99
  REJECT "uncut layout" "misses the quality bounds")
# quadriflow_gargoyle, an organic mesh with 1458 edges above 35°: 13 of them are folds around
# the input's 5 inverted faces (107-120°), which the glue keeps as the input has them and, where
# a curve edge of one is split, doubles (6 inverted against the input's 5; the uncut layout kept
# 5.8 % of the sharp-edge samples). Cut again without the folds' edges, the glued remesh has the
# input's 5 and meets issue 10's bounds (CLI.BoundsDefault.quadriflow_gargoyle, no excuse), so run
# keeps it: 99.5 % kept.
quadlayout_feature_run_test(Folds quadriflow_gargoyle "${shared_real}/quadriflow_gargoyle.obj" 0.99
  REGEX "cutting again without the [0-9]+ feature edges of the input's 5 inverted faces"
  REJECT "uncut layout" "back to the first" "misses the quality bounds")
set(flat "quadwild_pattern_patch5")
foreach (angle IN ITEMS 35 0)
  quadlayout_cli_test(NoSharpEdges.angle${angle} EXIT 0 CLEAN "${out}-${flat}-angle${angle}"
    NEEDS "${shared_real}/${flat}.obj"
    COMMAND ${cli} run "${shared_real}/${flat}.obj" -o "${out}-${flat}-angle${angle}" --no-picture
      --feature-angle ${angle}
    FILES "${out}-${flat}-angle${angle}/remeshed.obj")
  set_tests_properties(CLI.NoSharpEdges.angle${angle} PROPERTIES FIXTURES_SETUP no-sharp-edges)
endforeach ()
quadlayout_cli_test(NoSharpEdgesSameOutput EXIT 0 NEEDS "${shared_real}/${flat}.obj"
  COMMAND "${CMAKE_COMMAND}" -E compare_files "${out}-${flat}-angle35/remeshed.obj"
    "${out}-${flat}-angle0/remeshed.obj")
set_tests_properties(CLI.NoSharpEdgesSameOutput PROPERTIES FIXTURES_REQUIRED no-sharp-edges)
# Feature edges given as OBJ `l` lines count at any --feature-angle, 0 included: a 4 × 2 plate
# folded by 20° (below the default 35°) along the line of OBJ vertices 3, 8, 13.
set(folded_plate "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 2.93969262 0 0.342020143\nv 3.87938524 0 0.684040287\nv 0 1 0\nv 1 1 0\nv 2 1 0\nv 2.93969262 1 0.342020143\nv 3.87938524 1 0.684040287\nv 0 2 0\nv 1 2 0\nv 2 2 0\nv 2.93969262 2 0.342020143\nv 3.87938524 2 0.684040287\nf 1 2 7 6\nf 2 3 8 7\nf 3 4 9 8\nf 4 5 10 9\nf 6 7 12 11\nf 7 8 13 12\nf 8 9 14 13\nf 9 10 15 14\n")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/plate_crease.obj" "${folded_plate}l 3 8 13\n")
quadlayout_cli_test(OBJLinesAreFeatureEdges EXIT 0 CLEAN "${out}-plate-crease"
  COMMAND ${cli} run "${CMAKE_CURRENT_BINARY_DIR}/plate_crease.obj" -o "${out}-plate-crease"
    --no-picture --feature-angle 0
  REGEX "feature edges +2[^0-9]" "feature curves +1[^0-9]" "features cut +true"
  FILES "${out}-plate-crease/remeshed.obj")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/plate_diagonal.obj" "${folded_plate}l 1 7\n")
quadlayout_cli_test(OBJLineThatIsNoEdge EXIT 1
  COMMAND ${cli} stats "${CMAKE_CURRENT_BINARY_DIR}/plate_diagonal.obj"
  REGEX "Line cell 0 of the input is marked as FeatureEdge but its segment from point 0 to point 6 is not an edge")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/plate_short_line.obj" "${folded_plate}l 3\n")
quadlayout_cli_test(OBJLineWithOneVertex EXIT 1
  COMMAND ${cli} stats "${CMAKE_CURRENT_BINARY_DIR}/plate_short_line.obj"
  REGEX "plate_short_line.obj, line 24: line element has 1 vertices")
# --cut-features at --feature-angle 0 cuts the user's `l` edges alone: the plate's one crease
# splits its single patch in two (without the cut: one patch, NothingToOptimise either way).
quadlayout_cli_test(CutFeaturesAtAngleZeroCutsUserEdges EXIT 0
  COMMAND ${cli} match "${CMAKE_CURRENT_BINARY_DIR}/plate_crease.obj" --cut-features
    --feature-angle 0
  REGEX "feature cut \\(s\\)" "layout patches +2[^0-9]")
# A quad with an edge of zero length (points 1 and 2 of the OBJ coincide, a triangle written as
# a quad) is valid input: run keeps it (the input's topology is what quadcheck compares) and names
# the points in a warning, since the faces there stay degenerate in the remesh.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/plate_zero_edge.obj" "v 0 0 0\nv 0 0 0\nv 2 0 0\nv 3 0 0\n"
  "v 0 1 0\nv 1 1 0\nv 2 1 0\nv 3 1 0\nv 0 2 0\nv 1 2 0\nv 2 2 0\nv 3 2 0\nf 1 2 6 5\nf 2 3 7 6\n"
  "f 3 4 8 7\nf 5 6 10 9\nf 6 7 11 10\nf 7 8 12 11\n")
quadlayout_cli_test(ZeroLengthEdgeIsNamed EXIT 0 CLEAN "${out}-zero-edge"
  COMMAND ${cli} run "${CMAKE_CURRENT_BINARY_DIR}/plate_zero_edge.obj" -o "${out}-zero-edge"
    --no-picture
  REGEX "warning: the input has 1 edge of zero length \\(coincident points 0 = 1\\)"
  FILES "${out}-zero-edge/remeshed.obj")
quadlayout_cli_test(FeatureAngleOutOfRange EXIT 2 COMMAND ${cli} stats --feature-angle 200
  REGEX "--feature-angle expects")
quadlayout_cli_test(TargetFacesAndGridExclude EXIT 2
  COMMAND ${cli} run -o "${out}-never" --grid 3 --target-faces 100 REGEX "exclude each other")

# The matching options and the benchmark command (issue 18): each run must show the option's
# effect, so that an option that were ignored or mis-wired fails.
quadlayout_cli_test(BenchStagesUntilMatch EXIT 0 COMMAND ${cli} bench --json --repeat 3 --until match
  REGEX "\"repeat\": 3" "\"graph_edges\": [1-9]" "\"read\": {" "\"validate\": {"
    "\"base complex\": {" "\"port graph\": {" "\"matching\": {" "\"total\": {"
    "\"min_seconds\": [0-9.e-]+,[^}]*\"median_seconds\": [0-9.e-]+,[^}]*\"max_seconds\""
  REJECT "layout and remesh")
quadlayout_cli_test(BenchBaseComplexOnly EXIT 0 COMMAND ${cli} bench --repeat 2 --until base-complex
  REGEX "2 runs \\(min / median wall seconds" "base complex +[0-9.]+ / [0-9.]+"
  REJECT "port graph" "matching")
# Issue 10's speed figure: remesh + smoothing per 100 000 output quads, wall and CPU.
quadlayout_cli_test(BenchRemeshPer100kQuads EXIT 0 COMMAND ${cli} bench --json --repeat 1 --until run
  REGEX "\"remeshed_faces\": [1-9]" "\"remesh_and_smoothing_seconds_per_100k_quads\": {"
    "\"min\": [0-9.e-]+,[^}]*\"min_cpu\": [0-9.e-]+,[^}]*\"smoothing_share\"")
# bench takes run's --smoothing-sweeps: without sweeps the smoothing's share is what runs whatever
# the count (the spare capacity's release, the crease sharpening and snapping), 0.02 on the
# default mesh, against ~0.8 at the default 30: below 0.3 it was read. (The share is printed in
# decimals from 1e-4 on; the test's arguments cannot hold a regex alternation.)
quadlayout_cli_test(BenchSmoothingSweeps EXIT 0 COMMAND ${cli} bench --json --repeat 1 --until run
  --smoothing-sweeps 0
  REGEX "\"smoothing_share\": 0\\.[0-2]")
# bench --until run --cut-features times what run does: where the glue cannot count the first
# cut (crane_blub_quad: 2 re-cuts, qex_botijo_quadcover: 1), it cuts again in every repeat, as
# run does, and ends with run's mesh (it used to stop at "no segment counts glue").
foreach (mesh IN ITEMS crane_blub_quad qex_botijo_quadcover)
  set(input "${shared_real}/${mesh}.obj")
  quadlayout_cli_test(BenchRunRecutsAsRun.${mesh} EXIT 0 NEEDS "${input}" CLEAN "${out}-bench-${mesh}"
    COMMAND ${cli} bench "${input}" --json --repeat 2 --until run --cut-features --epsilon 0.05
      --time-limit 3
    REGEX "cutting again without.*cutting again without" "\"remeshed_faces\": [1-9]"
    COMPARE ${cli} run "${input}" -o "${out}-bench-${mesh}" --no-picture --epsilon 0.05
      --time-limit 3
    COMPARE_REGEX "remeshed.faces\"?:? +([0-9]+)")
endforeach ()
quadlayout_cli_test(BenchBadUntil EXIT 2 COMMAND ${cli} bench --until remesh REGEX "--until expects")
quadlayout_cli_test(BenchBadRepeat EXIT 2 COMMAND ${cli} bench --repeat 0 REGEX "--repeat expects")
foreach (case IN ITEMS "cbc:CbcLazyCliques" "cbc-all-pairs:CbcAllPairs" "lemon:LemonBranchAndBound")
  string(REPLACE ":" ";" parts "${case}")
  list(GET parts 0 option)
  list(GET parts 1 name)
  # Every engine proves the same optimum as the default one.
  quadlayout_cli_test(Strategy.${option} EXIT 0 COMMAND ${cli} match --json --strategy ${option}
    REGEX "\"strategy\": \"${name}\"" "\"status\": \"Optimal\"" "\"gap\": 0,"
    COMPARE ${cli} match --json COMPARE_REGEX "\"objective\": ([0-9.]+)")
endforeach ()
quadlayout_cli_test(StrategyUnknown EXIT 2 COMMAND ${cli} match --strategy glpk
  REGEX "--strategy expects lemon, cbc or cbc-all-pairs, got 'glpk'")
quadlayout_cli_test(ThreadsReachTheSolver EXIT 0 COMMAND ${cli} match --json --strategy cbc --threads 2
  REGEX "\"threads\": 2" "\"status\": \"Optimal\""
  COMPARE ${cli} match --json --strategy cbc --threads 1 COMPARE_REGEX "\"objective\": ([0-9.]+)")
quadlayout_cli_test(ThreadsOutOfRange EXIT 2 COMMAND ${cli} match --threads 0 REGEX "--threads expects")
quadlayout_cli_test(TimeLimitReachesTheSolver EXIT 0 COMMAND ${cli} match --json --time-limit 7.5
  REGEX "\"time_limit_seconds\": 7.5" "\"status\": \"Optimal\"")
quadlayout_cli_test(TimeLimitOutOfRange EXIT 2 COMMAND ${cli} match --time-limit 0
  REGEX "--time-limit expects")
# 1 ms on the gargoyle (whose optimum takes the branch-and-bound seconds, DESIGN "Reference
# results"): the best layout found, status TimeLimit with a positive gap. Never worse than B is
# not readable by a pattern: vtkConstrainedMatching.TimeLimitGivesAWarningAndItsGap checks it on
# the same mesh and limit.
quadlayout_cli_test(TimeLimitStrikes EXIT 0 NEEDS "${shared_real}/quadriflow_gargoyle.obj"
  COMMAND ${cli} match "${shared_real}/quadriflow_gargoyle.obj" --json --time-limit 0.001
  REGEX "\"time_limit_seconds\": 0.001" "\"status\": \"TimeLimit\"" "\"gap\": 0\\.[0-9]*[1-9]"
    "\"layout_patches\": [1-9]")

# StagePipeline's renewal of the stages after the cut (and of the cut) copies every parameter:
# PrintSelf of the old and new stages, each parameter set away from its default.
add_executable(QuadLayoutTestRenewLayoutStages TestRenewLayoutStages.cxx
  "${PROJECT_SOURCE_DIR}/Examples/quadlayout/StagePipeline.cxx")
target_include_directories(QuadLayoutTestRenewLayoutStages PRIVATE
  "${PROJECT_SOURCE_DIR}/Examples/quadlayout")
target_link_libraries(QuadLayoutTestRenewLayoutStages PRIVATE QuadLayout::Filters
  QuadLayout::Readers VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
add_test(NAME CLI.RenewLayoutStagesCopiesParameters
  COMMAND QuadLayoutTestRenewLayoutStages)
set_tests_properties(CLI.RenewLayoutStagesCopiesParameters PROPERTIES
  PASS_REGULAR_EXPRESSION "PASSED" FAIL_REGULAR_EXPRESSION "FAIL")

# Export to finite-element solvers (`run --export`): every file read back by an independent
# reader Debian ships: .exo by VTK's vtkExodusIIReader (QuadLayoutExodusRoundTrip), .msh and
# .bdf by Gmsh's Python API, .inp by meshio (fem_roundtrip.py; python3-gmsh, python3-meshio).
# On qex_fandisk (closed, 94 patches) with a shell thickness and on the default input (a plate
# with 7 boundary loops) without one.
add_executable(QuadLayoutExodusRoundTrip ExodusRoundTrip.cxx)
target_link_libraries(QuadLayoutExodusRoundTrip PRIVATE VTK::IOExodus VTK::exodusII VTK::IOXML
  VTK::CommonDataModel VTK::CommonExecutionModel)
set(export_cases "default::0" "qex_fandisk:${shared_real}/qex_fandisk.obj:0.5")
foreach (case IN LISTS export_cases)
  string(REPLACE ":" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 mesh)
  list(GET parts 2 thickness)
  set(dir "${out}-export-${name}")
  set(thickness_option)
  if (NOT thickness STREQUAL "0")
    set(thickness_option --shell-thickness ${thickness})
  endif ()
  set(needs)
  if (mesh)
    set(needs NEEDS "${mesh}")
  endif ()
  quadlayout_cli_test(Export.${name} EXIT 0 CLEAN "${dir}" ${needs}
    COMMAND ${cli} run ${mesh} -o "${dir}" --no-picture --export exo,inp,bdf,msh
      ${thickness_option}
    REGEX "exported .*remeshed.msh"
    FILES "${dir}/remeshed.exo" "${dir}/remeshed.inp" "${dir}/remeshed.bdf"
      "${dir}/remeshed.msh")
  set_tests_properties(CLI.Export.${name} PROPERTIES FIXTURES_SETUP export-${name})
  quadlayout_cli_test(ExportExodusRoundTrip.${name} EXIT 0
    COMMAND $<TARGET_FILE:QuadLayoutExodusRoundTrip> "${dir}" ${thickness} REGEX "PASSED")
  set_tests_properties(CLI.ExportExodusRoundTrip.${name} PROPERTIES
    FIXTURES_REQUIRED export-${name})
  if (QUADLAYOUT_CHECKER_PYTHON)
    quadlayout_cli_test(ExportGmshMeshioRoundTrip.${name} EXIT 0
      COMMAND "${QUADLAYOUT_CHECKER_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/fem_roundtrip.py"
        "${dir}" --thickness ${thickness}
      REGEX "PASSED")
    set_tests_properties(CLI.ExportGmshMeshioRoundTrip.${name} PROPERTIES
      FIXTURES_REQUIRED export-${name})
  endif ()
endforeach ()

# Bad input: an unknown format stops `run` before it computes or writes anything (exit 1); a mesh
# that cannot be processed writes no export file.
quadlayout_cli_test(ExportUnknownFormat EXIT 1 CLEAN "${out}-export-unknown"
  COMMAND ${cli} run -o "${out}-export-unknown" --export exo,stl
  REGEX "unknown format 'stl'")
file(MAKE_DIRECTORY "${out}-export-blocked/remeshed.exo") # a directory in the file's way
quadlayout_cli_test(ExportCannotWriteTheFile EXIT 1
  COMMAND ${cli} run -o "${out}-export-blocked" --no-picture --export exo
  REGEX "remeshed.exo: writing Exodus II failed: cannot rename the temporary file")
quadlayout_cli_test(ExportThicknessNeedsExport EXIT 2
  COMMAND ${cli} run -o "${out}-export-unknown" --shell-thickness 1
  REGEX "--shell-thickness needs --export")

# batch: three good meshes and a bad one from a list; the bad one gets its row (the validator's
# text naming the face) and never stops the others; a rerun skips the complete ones; under
# mpirun the meshes are dealt over two ranks and rank 0 writes the same summary. Registered
# whether or not the shared meshes are there (NEEDS: they skip, or fail with
# QUADLAYOUT_REQUIRE_SHARED_DATA).
set(batch_list "${CMAKE_CURRENT_BINARY_DIR}/batch-meshes.txt")
set(batch_needs "${shared_real}/qex_fandisk.obj" "${shared_real}/bad/crane_spot_control.obj"
  "${shared_real}/qex_duck_miq8.obj" "${shared_real}/qm_aquadom_quad.obj")
file(WRITE "${batch_list}" "# meshes of the batch tests\n${shared_real}/qex_fandisk.obj\n"
  "${shared_real}/bad/crane_spot_control.obj\n\n${shared_real}/qex_duck_miq8.obj\n"
  "${shared_real}/qm_aquadom_quad.obj\n")
set(summary_rows "qex_fandisk.obj,Optimal,94," "qex_duck_miq8.obj,[A-Za-z]+,131,"
  "qm_aquadom_quad.obj,[A-Za-z]+,15," "crane_spot_control.obj,Error,.*face [0-9]+ has [35] corners")
set(batch_out "${out}-batch")
quadlayout_cli_test(Batch.Serial EXIT 1 NEEDS ${batch_needs} CLEAN "${batch_out}"
  COMMAND ${cli} batch "${batch_list}" -o "${batch_out}" --grid 3 --no-picture
  REGEX "3 of 4 meshes done" "crane_spot_control: failed: .*not a valid quad mesh"
  FILES "${batch_out}/summary.csv" "${batch_out}/summary.json"
    "${batch_out}/qex_fandisk/remeshed.obj" "${batch_out}/crane_spot_control/error.txt")
quadlayout_cli_test(Batch.SerialSummary EXIT 0 NEEDS ${batch_needs}
  COMMAND "${CMAKE_COMMAND}" -E cat "${batch_out}/summary.csv" REGEX ${summary_rows})
quadlayout_cli_test(Batch.RerunSkipsComplete EXIT 1 NEEDS ${batch_needs}
  COMMAND ${cli} batch "${batch_list}" -o "${batch_out}" --grid 3 --no-picture
  REGEX "qex_fandisk: complete, skipped" "3 of 4 meshes done")
set_tests_properties(CLI.Batch.Serial PROPERTIES FIXTURES_SETUP batch-serial)
set_tests_properties(CLI.Batch.SerialSummary CLI.Batch.RerunSkipsComplete
  PROPERTIES FIXTURES_REQUIRED batch-serial)
set_tests_properties(CLI.Batch.RerunSkipsComplete PROPERTIES DEPENDS CLI.Batch.SerialSummary)
# stats.json writes an infinite or NaN figure as null (a patch with two sides of zero length
# has an infinite aspect ratio): the summary keeps it null, never atof's 0. The complete
# output folder is made here, so batch only summarises it.
set(batch_null "${out}-batch-null")
file(WRITE "${batch_null}/qex_fandisk/stats.json" "{\n  \"status\": \"Optimal\",\n"
  "  \"layout_patches\": 94,\n  \"objective\": 1,\n  \"gap\": 0,\n"
  "  \"patch_aspect_ratio\": {\"min\": 1, \"max\": null, \"mean\": 2.5},\n"
  "  \"total_seconds\": 1\n}\n")
file(WRITE "${batch_null}.txt" "${shared_real}/qex_fandisk.obj\n")
quadlayout_cli_test(Batch.NullFigureStaysNull EXIT 0 NEEDS ${batch_needs}
  COMMAND ${cli} batch "${batch_null}.txt" -o "${batch_null}" --grid 3 --no-picture
  REGEX "qex_fandisk: complete, skipped" FILES "${batch_null}/summary.json")
quadlayout_cli_test(Batch.NullFigureStaysNullSummary EXIT 0 NEEDS ${batch_needs}
  COMMAND "${CMAKE_COMMAND}" -E cat "${batch_null}/summary.json" REGEX "\"aspect_ratio_max\": null" "\"aspect_ratio_mean\": 2.5")
set_tests_properties(CLI.Batch.NullFigureStaysNull PROPERTIES FIXTURES_SETUP batch-null)
set_tests_properties(CLI.Batch.NullFigureStaysNullSummary PROPERTIES
  FIXTURES_REQUIRED batch-null)
find_package(MPI COMPONENTS C QUIET)
if (MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  quadlayout_cli_test(Batch.Mpi EXIT 1 NEEDS ${batch_needs} CLEAN "${batch_out}-mpi"
    COMMAND "${MPIEXEC_EXECUTABLE}" -np 2 --allow-run-as-root --oversubscribe ${cli} batch
      "${batch_list}" -o "${batch_out}-mpi" --grid 3 --no-picture
    REGEX "rank 0 \\[1/4\\] qex_fandisk: done" "rank 1 \\[2/4\\] crane_spot_control: failed"
      "rank 1 \\[4/4\\] qm_aquadom_quad: done" "3 of 4 meshes done"
    FILES "${batch_out}-mpi/summary.csv" "${batch_out}-mpi/summary.json")
  quadlayout_cli_test(Batch.MpiSummary EXIT 0 NEEDS ${batch_needs}
    COMMAND "${CMAKE_COMMAND}" -E cat "${batch_out}-mpi/summary.csv" REGEX ${summary_rows})
  set_tests_properties(CLI.Batch.Mpi PROPERTIES FIXTURES_SETUP batch-mpi)
  set_tests_properties(CLI.Batch.MpiSummary PROPERTIES FIXTURES_REQUIRED batch-mpi)
endif ()

# Singularity-pair removal (issue 16, DESIGN §9): the run removes close 3–5 pairs of a QuadriFlow
# mesh, and the independent checker confirms the output (pure quad, manifold, oriented, the
# input's χ and boundary loops, exactly 2 × removed fewer singular vertices).
set(shared_quadriflow "${QUADLAYOUT_SHARED_DIR}/data/quadriflow")
set(pairs_dir "${out}-pairs-torus")
quadlayout_cli_test(RemovePairs EXIT 0 CLEAN "${pairs_dir}"
  NEEDS "${shared_quadriflow}/torus_f2000_s0.obj"
  COMMAND ${cli} run "${shared_quadriflow}/torus_f2000_s0.obj" -o "${pairs_dir}" --no-picture
    --remove-singularity-pairs --max-pair-size 4 --pair-weight 100
  REGEX "removed singularity pairs +[1-9]" FILES "${pairs_dir}/stats.json")
set_tests_properties(CLI.RemovePairs PROPERTIES FIXTURES_SETUP remove-pairs)
quadlayout_cli_test(QuadcheckRemovedPairs EXIT 0 NEEDS "${quadcheck}"
  "${shared_quadriflow}/torus_f2000_s0.obj"
  COMMAND "${QUADLAYOUT_CHECKER_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/check_pair_removal.py"
    "${QUADLAYOUT_CHECKER_PYTHON}" "${quadcheck}" "${shared_quadriflow}/torus_f2000_s0.obj"
    "${pairs_dir}"
  REGEX "RESULT: PASS")
set_tests_properties(CLI.QuadcheckRemovedPairs PROPERTIES FIXTURES_REQUIRED remove-pairs)
# No new inverted elements (issue 16's acceptance) on the meshes where removal used to add some
# (cylinder 0 -> 1, suzanne_noeyes 1 -> 2, suzanne_subdiv_f8000 50 -> 59 before run refused the
# pairs whose mapped patches fold): the removed run against the same run without removal, by the
# independent checker, which also checks the quadcheck invariants.
foreach (mesh IN ITEMS cylinder_f1500_s0 suzanne_noeyes_f2000_s0 suzanne_subdiv_f8000_s0)
  set(pairs_mesh "${shared_quadriflow}/${mesh}.obj")
  foreach (mode IN ITEMS without with)
    set(removal_flag "")
    if (mode STREQUAL "with")
      set(removal_flag "--remove-singularity-pairs")
    endif ()
    quadlayout_cli_test(RemovePairsInverted.${mesh}.${mode} EXIT 0
      CLEAN "${out}-pairs-${mesh}-${mode}" NEEDS "${pairs_mesh}"
      COMMAND ${cli} run "${pairs_mesh}" -o "${out}-pairs-${mesh}-${mode}" --no-picture
        --feature-angle 0 ${removal_flag}
      FILES "${out}-pairs-${mesh}-${mode}/stats.json")
    set_tests_properties(CLI.RemovePairsInverted.${mesh}.${mode} PROPERTIES
      FIXTURES_SETUP "pairs-inverted-${mesh}")
  endforeach ()
  quadlayout_cli_test(RemovePairsNoNewInverted.${mesh} EXIT 0 NEEDS "${quadcheck}" "${pairs_mesh}"
    COMMAND "${QUADLAYOUT_CHECKER_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/check_pair_removal.py"
      "${QUADLAYOUT_CHECKER_PYTHON}" "${quadcheck}" "${pairs_mesh}" "${out}-pairs-${mesh}-with"
      "${out}-pairs-${mesh}-without"
    REGEX "RESULT: PASS")
  set_tests_properties(CLI.RemovePairsNoNewInverted.${mesh} PROPERTIES
    FIXTURES_REQUIRED "pairs-inverted-${mesh}")
endforeach ()
# Removal after a kept re-cut: quadriflow_gargoyle's run without removal keeps its cut without
# the feature edges of its folded faces, on new stages (renewLayoutStages) that replace the
# matcher, and the run with removal goes on from there. It used to keep the matcher before it,
# freed with its snapshot (a crash, or removal set on a matcher no longer in the pipeline). The
# output stays a valid remesh of the input (quadcheck compare); on that cut mesh none of the
# removable pairs is worth an attempt.
set(pairs_recut "${out}-pairs-recut-gargoyle")
quadlayout_cli_test(RemovePairsAfterKeptRecut EXIT 0 CLEAN "${pairs_recut}"
  NEEDS "${shared_real}/quadriflow_gargoyle.obj"
  COMMAND ${cli} run "${shared_real}/quadriflow_gargoyle.obj" -o "${pairs_recut}" --no-picture
    --remove-singularity-pairs
  REGEX "remesh candidate re-cut: [^\n]*every bound met" "removable pairs +[0-9]+"
  REJECT "back to the first"
  FILES "${pairs_recut}/remeshed.obj" "${pairs_recut}/stats.json")
set_tests_properties(CLI.RemovePairsAfterKeptRecut PROPERTIES FIXTURES_SETUP pairs-recut)
quadlayout_cli_test(QuadcheckRemovePairsAfterKeptRecut EXIT 0 NEEDS "${quadcheck}"
  "${shared_real}/quadriflow_gargoyle.obj"
  COMMAND "${QUADLAYOUT_CHECKER_PYTHON}" "${quadcheck}" compare
    "${shared_real}/quadriflow_gargoyle.obj" "${pairs_recut}/remeshed.obj"
  REGEX "RESULT: PASS")
set_tests_properties(CLI.QuadcheckRemovePairsAfterKeptRecut PROPERTIES
  FIXTURES_REQUIRED pairs-recut)
quadlayout_cli_test(PairOptionsNeedRemoval EXIT 2 COMMAND ${cli} run -o "${out}-never"
  --pair-weight 5 REGEX "need --remove-singularity-pairs")

# Progress with stderr not a terminal (here a pipe): plain lines, each on its own line, none
# rewritten in place ("\r", the clear-line escape "[K"); the matching's lines carry the solver's
# incumbent, bound and gap (a line whenever they move; the gargoyle's solve improves on B).
quadlayout_cli_test(RunProgressPlainLines EXIT 0 CLEAN "${out}-progress"
  NEEDS "${shared_real}/quadriflow_gargoyle.obj"
  COMMAND ${cli} run "${shared_real}/quadriflow_gargoyle.obj" -o "${out}-progress" --grid 3
    --no-picture
  REGEX "\nquadlayout: matching [0-9]+ %, incumbent [0-9.e+]+, bound [0-9.e+]+, gap [0-9.e+-]+ %\n"
    "\nquadlayout: validate done in " "\nquadlayout: matching done in "
  REJECT "\\[K")
include("${CMAKE_CURRENT_SOURCE_DIR}/DefaultPathBounds.cmake")
