# Benchmarks (Google Benchmark), built on demand and never run by ctest.
find_package(benchmark QUIET)
if (benchmark_FOUND)
  add_executable(QuadLayoutBenchmarks BenchmarkMatching.cxx
    ../Common/MatchingProblemGenerators.cxx)
  target_include_directories(QuadLayoutBenchmarks PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Common")
  target_link_libraries(QuadLayoutBenchmarks PRIVATE QuadLayoutCore benchmark::benchmark)
endif ()

# The engines on real meshes, interleaved (no Google Benchmark needed): see the file's header.
add_executable(QuadLayoutCompareEngines CompareEnginesOnMeshes.cxx
  ../Common/MatchingProblemGenerators.cxx)
target_link_libraries(QuadLayoutCompareEngines PRIVATE QuadLayoutVtkTestUtilities)
