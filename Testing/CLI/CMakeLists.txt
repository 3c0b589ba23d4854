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
      COMMAND ${cli} run "${shared_real}/${mesh}.obj" -o "${dir}" --no-picture
      FILES "${dir}/remeshed.obj")
    set_tests_properties(CLI.Remesh.${mesh} PROPERTIES FIXTURES_SETUP remesh-${mesh})
    quadlayout_cli_test(Quadcheck.${mesh} EXIT 0
      COMMAND "${QUADLAYOUT_CHECKER_PYTHON}" "${quadcheck}" compare "${shared_real}/${mesh}.obj"
        "${dir}/remeshed.obj" --grid 9 --grid-exact --expect-patches ${patches}
      REGEX "RESULT: PASS")
    set_tests_properties(CLI.Quadcheck.${mesh} PROPERTIES FIXTURES_REQUIRED remesh-${mesh})
  endforeach ()
endif ()

# batch: three good meshes and a bad one from a list; the bad one gets its row (the validator's
# text naming the face) and never stops the others; a rerun skips the complete ones; under
# mpirun the meshes are dealt over two ranks and rank 0 writes the same summary.
if (EXISTS "${shared_real}/bad/crane_spot_control.obj")
  set(batch_list "${CMAKE_CURRENT_BINARY_DIR}/batch-meshes.txt")
  file(WRITE "${batch_list}" "# meshes of the batch tests\n${shared_real}/qex_fandisk.obj\n"
    "${shared_real}/bad/crane_spot_control.obj\n\n${shared_real}/qex_duck_miq8.obj\n"
    "${shared_real}/qm_aquadom_quad.obj\n")
  set(summary_rows "qex_fandisk.obj,Optimal,94," "qex_duck_miq8.obj,[A-Za-z]+,131,"
    "qm_aquadom_quad.obj,[A-Za-z]+,15," "crane_spot_control.obj,Error,.*face [0-9]+ has [35] corners")
  set(batch_out "${out}-batch")
  quadlayout_cli_test(Batch.Serial EXIT 1 CLEAN "${batch_out}"
    COMMAND ${cli} batch "${batch_list}" -o "${batch_out}" --grid 3 --no-picture
    REGEX "3 of 4 meshes done" "crane_spot_control: failed: .*not a valid quad mesh"
    FILES "${batch_out}/summary.csv" "${batch_out}/summary.json"
      "${batch_out}/qex_fandisk/remeshed.obj" "${batch_out}/crane_spot_control/error.txt")
  quadlayout_cli_test(Batch.SerialSummary EXIT 0 COMMAND "${CMAKE_COMMAND}" -E cat
    "${batch_out}/summary.csv" REGEX ${summary_rows})
  quadlayout_cli_test(Batch.RerunSkipsComplete EXIT 1
    COMMAND ${cli} batch "${batch_list}" -o "${batch_out}" --grid 3 --no-picture
    REGEX "qex_fandisk: complete, skipped" "3 of 4 meshes done")
  set_tests_properties(CLI.Batch.Serial PROPERTIES FIXTURES_SETUP batch-serial)
  set_tests_properties(CLI.Batch.SerialSummary CLI.Batch.RerunSkipsComplete
    PROPERTIES FIXTURES_REQUIRED batch-serial)
  set_tests_properties(CLI.Batch.RerunSkipsComplete PROPERTIES DEPENDS CLI.Batch.SerialSummary)
  find_package(MPI COMPONENTS C QUIET)
  if (MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
    quadlayout_cli_test(Batch.Mpi EXIT 1 CLEAN "${batch_out}-mpi"
      COMMAND "${MPIEXEC_EXECUTABLE}" -np 2 --allow-run-as-root --oversubscribe ${cli} batch
        "${batch_list}" -o "${batch_out}-mpi" --grid 3 --no-picture
      REGEX "rank 0 \\[1/4\\] qex_fandisk: done" "rank 1 \\[2/4\\] crane_spot_control: failed"
        "rank 1 \\[4/4\\] qm_aquadom_quad: done" "3 of 4 meshes done"
      FILES "${batch_out}-mpi/summary.csv" "${batch_out}-mpi/summary.json")
    quadlayout_cli_test(Batch.MpiSummary EXIT 0 COMMAND "${CMAKE_COMMAND}" -E cat
      "${batch_out}-mpi/summary.csv" REGEX ${summary_rows})
    set_tests_properties(CLI.Batch.Mpi PROPERTIES FIXTURES_SETUP batch-mpi)
    set_tests_properties(CLI.Batch.MpiSummary PROPERTIES FIXTURES_REQUIRED batch-mpi)
  endif ()
endif ()
