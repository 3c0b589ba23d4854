# libFuzzer targets (QUADLAYOUT_BUILD_FUZZERS=ON, clang, in a build tree of their own; the top
# level instruments every library with -fsanitize=fuzzer-no-link,address,undefined). Each target
# states what must hold in its first comment. The seed corpus is generated from the shared meshes
# into the build tree (target QuadLayoutFuzzCorpus); run_fuzzers.sh runs every target for a
# bounded time, as CI does (.ci/sanitizers).
set(fuzz_libraries_readers QuadLayout::Readers VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel)
set(fuzz_targets)
function(quadlayout_add_fuzzer name)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(fuzz_targets ${fuzz_targets} ${name} PARENT_SCOPE)
endfunction()

quadlayout_add_fuzzer(FuzzOFFReader ${fuzz_libraries_readers})
quadlayout_add_fuzzer(FuzzOBJReader ${fuzz_libraries_readers})
quadlayout_add_fuzzer(FuzzValidator QuadLayoutCore)
quadlayout_add_fuzzer(FuzzPipeline QuadLayout::Filters ${fuzz_libraries_readers})
target_include_directories(FuzzPipeline PRIVATE "${CMAKE_SOURCE_DIR}/Filters")

find_program(QUADLAYOUT_FUZZ_PYTHON NAMES python3 DOC "Python 3 for make_seed_corpus.py")
add_custom_target(QuadLayoutFuzzCorpus
  COMMAND "${QUADLAYOUT_FUZZ_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/make_seed_corpus.py"
    "${QUADLAYOUT_SHARED_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/seeds"
  COMMENT "Seed corpus of the fuzz targets from ${QUADLAYOUT_SHARED_DIR}/data"
  VERBATIM)
add_custom_target(QuadLayoutFuzzers DEPENDS ${fuzz_targets} QuadLayoutFuzzCorpus)
