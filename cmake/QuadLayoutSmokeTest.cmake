# Smoke tests of example programs and scripts: pass when the command exits with 0 AND its
# output matches a regular expression (ctest's PASS_REGULAR_EXPRESSION alone ignores the exit
# code). Output containing "SKIPPED" marks the test skipped (e.g. without the shared folder).
#
#   include(QuadLayoutSmokeTest)
#   quadlayout_add_smoke_test(NAME Examples.RunPipeline EXPECT "Objective"
#     [ENVIRONMENT VAR=value ...] COMMAND program args...)
#
# The same file is the driver ctest runs: cmake -DEXPECT=... -DCOMMAND=... -P this file.

if (CMAKE_SCRIPT_MODE_FILE)
  string(REPLACE "|" ";" COMMAND "${COMMAND}")
  execute_process(COMMAND ${COMMAND} RESULT_VARIABLE result OUTPUT_VARIABLE output
    ERROR_VARIABLE errors)
  message("${output}${errors}")
  if (output MATCHES "SKIPPED")
    return ()
  endif ()
  if (NOT result STREQUAL "0")
    message(FATAL_ERROR "exit code ${result}, expected 0")
  endif ()
  if (NOT output MATCHES "${EXPECT}")
    message(FATAL_ERROR "the output does not match \"${EXPECT}\"")
  endif ()
  return ()
endif ()

set(_quadlayout_smoke_test_driver "${CMAKE_CURRENT_LIST_FILE}")

function (quadlayout_add_smoke_test)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME;EXPECT" "ENVIRONMENT;COMMAND")
  # A list does not survive -D; the driver splits the command at "|" again.
  string(REPLACE ";" "|" command "${arg_COMMAND}")
  add_test(NAME "${arg_NAME}" COMMAND "${CMAKE_COMMAND}" "-DEXPECT=${arg_EXPECT}"
    "-DCOMMAND=${command}" -P "${_quadlayout_smoke_test_driver}")
  set_tests_properties("${arg_NAME}" PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED")
  if (arg_ENVIRONMENT)
    set_tests_properties("${arg_NAME}" PROPERTIES ENVIRONMENT "${arg_ENVIRONMENT}")
  endif ()
endfunction ()
