# Runs one quadlayout command line and checks its exit code, its output and the files it wrote.
#   cmake -DCOMMAND="a|b|c" -DEXPECT_EXIT=0 -DEXPECT_REGEX="r1|r2" [-DEXPECT_FILES="f1|f2"]
#         [-DCLEAN_DIR=dir] [-DREJECT_REGEX="r1|r2"] [-DNEEDS_FILES="f1|f2" -DREQUIRE_NEEDED=ON]
#         [-DCOMPARE_COMMAND="a|b" -DCOMPARE_REGEX="key: ([0-9.]+)"] [-DSAVE_STDERR=file]
#         -P RunCommand.cmake
# (lists are joined by "|"; no argument or pattern may contain one). REJECT_REGEX must not
# match the output. NEEDS_FILES are inputs from the shared folder: when one is absent the test
# prints "SKIPPED: ..." (the test's SKIP_REGULAR_EXPRESSION), or fails when REQUIRE_NEEDED is on
# (QUADLAYOUT_REQUIRE_SHARED_DATA). COMPARE_COMMAND is run too, and group 1 of COMPARE_REGEX
# must match in both outputs and be equal. SAVE_STDERR: the command's stderr is written there
# (for checks that read what a run printed without running it again).
foreach (list COMMAND EXPECT_REGEX EXPECT_FILES REJECT_REGEX NEEDS_FILES COMPARE_COMMAND)
  string(REPLACE "|" ";" ${list} "${${list}}")
endforeach ()
foreach (f IN LISTS NEEDS_FILES)
  if (NOT EXISTS "${f}")
    if (REQUIRE_NEEDED)
      message(FATAL_ERROR "${f} is absent (QUADLAYOUT_REQUIRE_SHARED_DATA is on)")
    endif ()
    message(STATUS "SKIPPED: ${f} is absent (no shared folder)")
    return()
  endif ()
endforeach ()
if (CLEAN_DIR)
  file(REMOVE_RECURSE "${CLEAN_DIR}")
endif ()
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (SAVE_STDERR)
  file(WRITE "${SAVE_STDERR}" "${err}")
endif ()
if (NOT code STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "exit code ${code}, expected ${EXPECT_EXIT}\nstdout:\n${out}\nstderr:\n${err}")
endif ()
foreach (regex IN LISTS EXPECT_REGEX)
  if (NOT "${out}${err}" MATCHES "${regex}")
    message(FATAL_ERROR "output does not match '${regex}'\nstdout:\n${out}\nstderr:\n${err}")
  endif ()
endforeach ()
foreach (f IN LISTS EXPECT_FILES)
  if (NOT EXISTS "${f}")
    message(FATAL_ERROR "${f} was not written\nstderr:\n${err}")
  endif ()
  file(SIZE "${f}" size)
  if (size EQUAL 0)
    message(FATAL_ERROR "${f} is empty")
  endif ()
endforeach ()
foreach (regex IN LISTS REJECT_REGEX)
  if ("${out}${err}" MATCHES "${regex}")
    message(FATAL_ERROR "output matches '${regex}', it must not\nstdout:\n${out}\nstderr:\n${err}")
  endif ()
endforeach ()
if (COMPARE_COMMAND)
  execute_process(COMMAND ${COMPARE_COMMAND} RESULT_VARIABLE code2 OUTPUT_VARIABLE out2
    ERROR_VARIABLE err2)
  if (NOT "${out}" MATCHES "${COMPARE_REGEX}")
    message(FATAL_ERROR "'${COMPARE_REGEX}' not in the output\nstdout:\n${out}")
  endif ()
  set(first "${CMAKE_MATCH_1}")
  if (NOT code2 STREQUAL "0" OR NOT "${out2}" MATCHES "${COMPARE_REGEX}")
    message(FATAL_ERROR "the comparison run (exit ${code2}) has no '${COMPARE_REGEX}'\n"
      "stdout:\n${out2}\nstderr:\n${err2}")
  endif ()
  if (NOT first STREQUAL CMAKE_MATCH_1)
    message(FATAL_ERROR "'${COMPARE_REGEX}' gives ${first} here and ${CMAKE_MATCH_1} in the "
      "comparison run (${COMPARE_COMMAND})")
  endif ()
endif ()
message(STATUS "PASSED")
