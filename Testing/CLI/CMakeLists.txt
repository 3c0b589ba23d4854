# The quadlayout CLI as users run it: exit codes, the JSON keys scripts depend on, the files of
# `run`, and the error messages for bad input.
set(cli "$<TARGET_FILE:quadlayout>")
set(shared_real "${QUADLAYOUT_SHARED_DIR}/data/real")
set(out "${CMAKE_CURRENT_BINARY_DIR}/run-output")

function(quadlayout_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "EXIT" "COMMAND;REGEX;FILES;CLEAN")
  # Lists travel to the script joined by "|" (a ";" would split the -D argument).
  string(REPLACE ";" "|" command "${arg_COMMAND}")
  string(REPLACE ";" "|" regex "${arg_REGEX}")
  string(REPLACE ";" "|" files "${arg_FILES}")
  add_test(NAME "CLI.${name}" COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=${command}"
    "-DEXPECT_EXIT=${arg_EXIT}" "-DEXPECT_REGEX=${regex}" "-DEXPECT_FILES=${files}"
    "-DCLEAN_DIR=${arg_CLEAN}" -P "${CMAKE_CURRENT_SOURCE_DIR}/RunCommand.cmake")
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
if (EXISTS "${shared_real}/bad/crane_spot_control.obj")
  quadlayout_cli_test(InvalidMeshNamesTheFace EXIT 1
    COMMAND ${cli} stats "${shared_real}/bad/crane_spot_control.obj"
    REGEX "not a valid quad mesh" "face [0-9]+ has [35] corners, expected 4")
  quadlayout_cli_test(RealMeshRun EXIT 0 CLEAN "${out}-fandisk"
    COMMAND ${cli} run "${shared_real}/qex_fandisk.obj" -o "${out}-fandisk" --no-picture
    REGEX "\"?layout patches\"? +94"
    FILES "${out}-fandisk/stats.json" "${out}-fandisk/remeshed.obj")
endif ()

# The independent checker of the team (../shared/reference/quadcheck.py, stdlib Python) as an
# oracle on the remeshed output: pure quad, manifold, oriented, the input's χ, boundary loops and
# singular valences, every patch a 9×9 grid, and the reference prototype's patch count (DESIGN
# "Reference results", α = 10, ε = 0).
# Its own variable, not find_package(Python3): that would fix the interpreter VTK's Python
# wrapping must use (the one with vtkmodules) before QUADLAYOUT_WRAP_PYTHON is switched on.
find_program(QUADLAYOUT_CHECKER_PYTHON NAMES python3 HINTS /usr/bin
  DOC "Python 3 for the team's quadcheck.py (standard library only)")
set(quadcheck "${QUADLAYOUT_SHARED_DIR}/reference/quadcheck.py")
if (QUADLAYOUT_CHECKER_PYTHON AND EXISTS "${quadcheck}")
  foreach (case IN ITEMS "qex_fandisk:94" "qex_botijo_quadcover:258" "qex_duck_miq8:131"
      "qm_aquadom_quad:15")
    string(REPLACE ":" ";" parts "${case}")
    list(GET parts 0 mesh)
    list(GET parts 1 patches)
    set(dir "${out}-${mesh}-k9")
    quadlayout_cli_test(Remesh.${mesh} EXIT 0 CLEAN "${dir}"
      COMMAND ${cli} run "${shared_real}/${mesh}.obj" -o "${dir}" --grid 9 --no-picture
      FILES "${dir}/remeshed.obj")
    set_tests_properties(CLI.Remesh.${mesh} PROPERTIES FIXTURES_SETUP remesh-${mesh})
    quadlayout_cli_test(Quadcheck.${mesh} EXIT 0
      COMMAND "${QUADLAYOUT_CHECKER_PYTHON}" "${quadcheck}" compare "${shared_real}/${mesh}.obj"
        "${dir}/remeshed.obj" --grid 9 --grid-exact --expect-patches ${patches}
      REGEX "RESULT: PASS")
    set_tests_properties(CLI.Quadcheck.${mesh} PROPERTIES FIXTURES_REQUIRED remesh-${mesh})
    # The default output (chord sizing, smoothing): the same checks but the grid, and the
    # element-quality table of the CLI.
    set(sized "${out}-${mesh}-sized")
    quadlayout_cli_test(RemeshSized.${mesh} EXIT 0 CLEAN "${sized}"
      COMMAND ${cli} run "${shared_real}/${mesh}.obj" -o "${sized}" --no-picture
      REGEX "element quality \\(Verdict\\)" "scaled_jacobian" "\"?sizing\"? +\"TargetEdgeLength\""
      FILES "${sized}/remeshed.obj" "${sized}/stats.json")
    set_tests_properties(CLI.RemeshSized.${mesh} PROPERTIES FIXTURES_SETUP remesh-sized-${mesh})
    quadlayout_cli_test(QuadcheckSized.${mesh} EXIT 0
      COMMAND "${QUADLAYOUT_CHECKER_PYTHON}" "${quadcheck}" compare "${shared_real}/${mesh}.obj"
        "${sized}/remeshed.obj" --expect-patches ${patches}
      REGEX "RESULT: PASS")
    set_tests_properties(CLI.QuadcheckSized.${mesh} PROPERTIES
      FIXTURES_REQUIRED remesh-sized-${mesh})
  endforeach ()
  quadlayout_cli_test(TargetFacesAndGridExclude EXIT 2
    COMMAND ${cli} run -o "${out}-never" --grid 3 --target-faces 100 REGEX "exclude each other")
endif ()
