# RunPipeline: the stages chained by hand, printing each stage's field data.
add_executable(RunPipeline RunPipeline.cxx)
target_link_libraries(RunPipeline PRIVATE QuadLayout::Filters QuadLayout::Readers
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)

if (BUILD_TESTING)
  quadlayout_add_smoke_test(NAME Examples.RunPipelineDefaultInput
    EXPECT "vtkConstrainedMatching: .*Objective = .*vtkQuadLayoutRemesher: .*RunPipeline: done"
    COMMAND $<TARGET_FILE:RunPipeline>)
  set(example_mesh "${QUADLAYOUT_SHARED_DIR}/data/real/qex_fandisk.obj")
  if (EXISTS "${example_mesh}")
    quadlayout_add_smoke_test(NAME Examples.RunPipelineSharedMesh
      EXPECT "Status = Optimal.*NumberOfLayoutPatches = .*RunPipeline: done"
      COMMAND $<TARGET_FILE:RunPipeline> "${example_mesh}" --resolution 4)
  endif ()
endif ()
