# Reliability proven by tests (issue 14): the matching's time limit on a hard instance, the CLI's
# determinism and its agreement with the VTK pipeline, the memory budget, and how the CLI reports
# malformed input (header variants and non-quad polygons are in Testing/Readers).
find_program(QUADLAYOUT_RELIABILITY_PYTHON NAMES python3 HINTS /usr/bin
  DOC "Python 3 for the reliability checks (standard library only)")
set(cli "$<TARGET_FILE:quadlayout>")
set(real "${QUADLAYOUT_SHARED_DIR}/data/real")
set(quadcheck "${QUADLAYOUT_SHARED_DIR}/reference/quadcheck.py")
set(out "${CMAKE_CURRENT_BINARY_DIR}")

add_executable(ComparePipelineWithCli ComparePipelineWithCli.cxx)
target_link_libraries(ComparePipelineWithCli PRIVATE QuadLayout::Filters QuadLayout::Readers
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML)

if (QUADLAYOUT_RELIABILITY_PYTHON AND EXISTS "${real}/quadriflow_gargoyle.obj")
  # quadriflow_gargoyle at ε = 0.05 is hard for both engines: TimeLimit at --time-limit 2. The
  # bound is on wall time, so the test runs alone (RUN_SERIAL), not beside other tests.
  foreach (strategy IN ITEMS lemon cbc)
    add_test(NAME Reliability.TimeLimit.${strategy}
      COMMAND "${QUADLAYOUT_RELIABILITY_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/check_time_limit.py"
        ${cli} "${real}/quadriflow_gargoyle.obj" "${out}/time-limit-${strategy}" ${strategy}
        --quadcheck "${quadcheck}")
    set_tests_properties(Reliability.TimeLimit.${strategy} PROPERTIES RUN_SERIAL ON
      PASS_REGULAR_EXPRESSION "PASSED" FAIL_REGULAR_EXPRESSION "FAILED")
  endforeach ()
endif ()

if (QUADLAYOUT_RELIABILITY_PYTHON AND EXISTS "${real}/qex_fandisk.obj")
  add_test(NAME Reliability.Determinism.qex_fandisk
    COMMAND "${QUADLAYOUT_RELIABILITY_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/check_determinism.py"
      ${cli} "${real}/qex_fandisk.obj" "${out}/determinism")
  set_tests_properties(Reliability.Determinism.qex_fandisk PROPERTIES
    PASS_REGULAR_EXPRESSION "PASSED" FAIL_REGULAR_EXPRESSION "FAILED"
    FIXTURES_SETUP determinism-run)
  add_test(NAME Reliability.PipelineMatchesCli.qex_fandisk
    COMMAND ComparePipelineWithCli "${real}/qex_fandisk.obj" "${out}/determinism/first")
  set_tests_properties(Reliability.PipelineMatchesCli.qex_fandisk PROPERTIES
    PASS_REGULAR_EXPRESSION "PASSED" FIXTURES_REQUIRED determinism-run)
endif ()

# The memory budget: a port graph over it is an error with a message, exit code 1.
if (EXISTS "${real}/quadriflow_gargoyle.obj")
  add_test(NAME Reliability.MemoryBudget COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=${cli}|graph|${real}/quadriflow_gargoyle.obj|--max-memory|1"
    "-DEXPECT_EXIT=1" "-DEXPECT_REGEX=the port graph .* needs more than [0-9]+ MiB, over the memory budget of 1 MiB"
    -P "${CMAKE_SOURCE_DIR}/Testing/CLI/RunCommand.cmake")
  add_test(NAME Reliability.MemoryBudgetDefaultIsEnough COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=${cli}|graph|${real}/quadriflow_gargoyle.obj|--json"
    "-DEXPECT_EXIT=0" "-DEXPECT_REGEX=\"graph_edges\": [0-9]+"
    -P "${CMAKE_SOURCE_DIR}/Testing/CLI/RunCommand.cmake")
endif ()

# Malformed input through the CLI: a polygon with more than four corners is reported as such,
# an OFF header with its letters apart is read.
file(WRITE "${out}/pentagon.obj" "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 0 1 0\n"
  "f 1 2 5 6\nf 2 3 \\\n 4 5 1\n")
add_test(NAME Reliability.PentagonIsReported COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=${cli}|stats|${out}/pentagon.obj"
  "-DEXPECT_EXIT=1" "-DEXPECT_REGEX=not a valid quad mesh|face 1 has 5 corners, expected 4"
  -P "${CMAKE_SOURCE_DIR}/Testing/CLI/RunCommand.cmake")
file(WRITE "${out}/grid-noff.off" "N OFF\n# 2x1 quads\n6 2 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n"
  "2 0 0 0 0 1\n0 1 0 0 0 1\n1 1 0 0 0 1\n2 1 0 0 0 1\n4 0 1 4 3\n4 1 2 5 4\n")
add_test(NAME Reliability.HeaderApartIsRead COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=${cli}|stats|${out}/grid-noff.off|--json"
  "-DEXPECT_EXIT=0" "-DEXPECT_REGEX=\"faces\": 2|\"vertices\": 6"
  -P "${CMAKE_SOURCE_DIR}/Testing/CLI/RunCommand.cmake")
