# The quadlayout command-line program: each subcommand is a VTK pipeline of the stage filters.
add_executable(quadlayout
  quadlayout.cxx
  CommandLine.cxx
  GraphCommand.cxx
  PipelineFigures.cxx
  JsonWriter.cxx
  MatchCommand.cxx
  StagePipeline.cxx
  StatsCommand.cxx)
target_link_libraries(quadlayout PRIVATE QuadLayout::Filters QuadLayout::Readers
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
# vtkQuadLayoutArrays.h: the array names, shared with the filters
target_include_directories(quadlayout PRIVATE "${CMAKE_SOURCE_DIR}/Filters")
install(TARGETS quadlayout RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
