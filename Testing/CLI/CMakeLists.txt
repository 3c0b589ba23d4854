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

# Export to finite-element solvers (`run --export`): every file read back by an independent
# reader Debian ships: .exo by VTK's vtkExodusIIReader (QuadLayoutExodusRoundTrip), .msh and
# .bdf by Gmsh's Python API, .inp by meshio (fem_roundtrip.py; python3-gmsh, python3-meshio).
# On qex_fandisk (closed, 94 patches) with a shell thickness and on the default input (a plate
# with 7 boundary loops) without one.
add_executable(QuadLayoutExodusRoundTrip ExodusRoundTrip.cxx)
target_link_libraries(QuadLayoutExodusRoundTrip PRIVATE VTK::IOExodus VTK::exodusII VTK::IOXML
  VTK::CommonDataModel VTK::CommonExecutionModel)
set(export_cases "default::0")
if (EXISTS "${shared_real}/qex_fandisk.obj")
  list(APPEND export_cases "qex_fandisk:${shared_real}/qex_fandisk.obj:0.5")
endif ()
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
  quadlayout_cli_test(Export.${name} EXIT 0 CLEAN "${dir}"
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
