# Install.ConsumerBuildsTheCLI: installs the build tree into a prefix inside it, builds
# Examples/quadlayout as a separate CMake project that finds that installed QuadLayout, and
# runs the result: `quadlayout --help`, and `quadlayout stats --json`, whose figures must be
# those of the CLI built in the tree. Incremental: a second run rebuilds only what changed.
#
# cmake -DBUILD_DIR= -DSOURCE_DIR= -DWORK_DIR= -DGENERATOR= -DCONFIGURE_ARGS=a|b|c
#       -DPREFIX_PATH=a|b -DIN_TREE_CLI= -P ConsumerBuildsTheCLI.cmake
# CONFIGURE_ARGS: the parent build's compiler, build type and VTK_DIR; PREFIX_PATH: its
# CMAKE_PREFIX_PATH (the consumer searches the installation first, then those).

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output
    ERROR_VARIABLE output)
  if (NOT result STREQUAL "0")
    message(FATAL_ERROR "${what} failed (exit ${result}):\n${output}")
  endif ()
  set(output "${output}" PARENT_SCOPE)
endfunction()

# The figures of `stats --json` without the timings, one "key": value per line.
function(figures json out)
  string(REGEX REPLACE "\"seconds\": {[^}]*}" "" json "${json}")
  string(REGEX MATCHALL "\"[a-z_0-9]+\": [^,\n{]+" lines "${json}")
  set(${out} "${lines}" PARENT_SCOPE)
endfunction()

set(prefix "${WORK_DIR}/prefix")
set(consumer "${WORK_DIR}/consumer")
file(REMOVE_RECURSE "${prefix}")
run("cmake --install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
foreach (private IN ITEMS vtkQuadMeshConversion.h vtkPortGraphPolyData.h Mesh/QuadMesh.h)
  file(GLOB_RECURSE leaked "${prefix}/include/*/${private}")
  if (leaked)
    message(FATAL_ERROR "private header installed: ${leaked}")
  endif ()
endforeach ()

string(REPLACE "|" ";" configure_args "${CONFIGURE_ARGS}")
string(REPLACE "|" ":" prefix_path "${prefix}|${PREFIX_PATH}")
set(ENV{CMAKE_PREFIX_PATH} "${prefix_path}") # the environment form: no list inside a -D
file(REMOVE "${consumer}/quadlayout") # the link must happen against this installation
run("configuring Examples/quadlayout" "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/Examples/quadlayout"
  -B "${consumer}" -G "${GENERATOR}" ${configure_args})
file(STRINGS "${consumer}/CMakeCache.txt" found REGEX "^QuadLayout_DIR:")
string(FIND "${found}" "=${prefix}/" at)
if (at EQUAL -1)
  message(FATAL_ERROR "the consumer did not find the installed QuadLayout: ${found}")
endif ()
run("building Examples/quadlayout" "${CMAKE_COMMAND}" --build "${consumer}" -j 2)

set(cli "${consumer}/quadlayout")
run("quadlayout --help" "${cli}" --help)
if (NOT output MATCHES "stats" OR NOT output MATCHES "match")
  message(FATAL_ERROR "quadlayout --help does not list the subcommands:\n${output}")
endif ()
run("quadlayout stats --json" "${cli}" stats --json)
figures("${output}" installed)
run("the in-tree quadlayout stats --json" "${IN_TREE_CLI}" stats --json)
figures("${output}" in_tree)
if (NOT installed STREQUAL in_tree OR NOT installed MATCHES "base_complex_patches")
  message(FATAL_ERROR "stats differ:\ninstalled: ${installed}\nin tree:   ${in_tree}")
endif ()
message("the CLI built against ${prefix} reports the in-tree figures: ${installed}")
