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

# The tests that read a shared mesh are registered whether or not it is there, as the CLI's are
# (Testing/CLI's quadlayout_cli_test, PREFIX Reliability): RunCommand.cmake prints "SKIPPED:
# <file> is absent" (a skip), or fails with QUADLAYOUT_REQUIRE_SHARED_DATA on, instead of the test
# vanishing from the suite unsaid. COMMAND must exit with EXIT and print every REGEX.

if (QUADLAYOUT_RELIABILITY_PYTHON)
  # quadriflow_gargoyle at ε = 0.05 is hard for both engines: TimeLimit at --time-limit 2. The
  # bound is on wall time, so the test runs alone (RUN_SERIAL), not beside other tests.
  foreach (strategy IN ITEMS lemon cbc)
    quadlayout_cli_test(TimeLimit.${strategy} PREFIX Reliability EXIT 0
      NEEDS "${real}/quadriflow_gargoyle.obj" "${quadcheck}"
      COMMAND "${QUADLAYOUT_RELIABILITY_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/check_time_limit.py"
        ${cli} "${real}/quadriflow_gargoyle.obj" "${out}/time-limit-${strategy}" ${strategy}
        --quadcheck "${quadcheck}"
      REGEX "PASSED")
    set_tests_properties(Reliability.TimeLimit.${strategy} PROPERTIES RUN_SERIAL ON)
  endforeach ()
  quadlayout_cli_test(Determinism.qex_fandisk PREFIX Reliability EXIT 0
    NEEDS "${real}/qex_fandisk.obj"
    COMMAND "${QUADLAYOUT_RELIABILITY_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/check_determinism.py"
      ${cli} "${real}/qex_fandisk.obj" "${out}/determinism"
    REGEX "PASSED")
  set_tests_properties(Reliability.Determinism.qex_fandisk PROPERTIES
    FIXTURES_SETUP determinism-run)
  quadlayout_cli_test(PipelineMatchesCli.qex_fandisk PREFIX Reliability EXIT 0
    NEEDS "${real}/qex_fandisk.obj"
    COMMAND $<TARGET_FILE:ComparePipelineWithCli> "${real}/qex_fandisk.obj"
      "${out}/determinism/first"
    REGEX "PASSED")
  set_tests_properties(Reliability.PipelineMatchesCli.qex_fandisk PROPERTIES
    FIXTURES_REQUIRED determinism-run)
endif ()

# The memory budget: a port graph over it is an error with a message, exit code 1.
quadlayout_cli_test(MemoryBudget PREFIX Reliability EXIT 1 NEEDS "${real}/quadriflow_gargoyle.obj"
  COMMAND ${cli} graph "${real}/quadriflow_gargoyle.obj" --max-memory 1
  REGEX "the port graph .* needs more than [0-9]+ MiB, over the memory budget of 1 MiB")
quadlayout_cli_test(MemoryBudgetDefaultIsEnough PREFIX Reliability EXIT 0
  NEEDS "${real}/quadriflow_gargoyle.obj"
  COMMAND ${cli} graph "${real}/quadriflow_gargoyle.obj" --json
  REGEX "\"graph_edges\": [0-9]+")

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
