# The quadlayout command-line program: each subcommand is a VTK pipeline of the stage filters.
add_executable(quadlayout
  quadlayout.cxx
  CommandLine.cxx
  GraphCommand.cxx
  JsonWriter.cxx
  MatchCommand.cxx
  PipelineFigures.cxx
  RemeshFigures.cxx
  RunCommand.cxx
  StagePipeline.cxx
  StatsCommand.cxx)
target_link_libraries(quadlayout PRIVATE QuadLayout::Filters QuadLayout::Readers
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)

# layout.png needs VTK's OpenGL rendering (offscreen through an X display such as xvfb); the
# top level asks for those modules as optional components.
if (TARGET VTK::RenderingOpenGL2 AND TARGET VTK::IOImage AND TARGET VTK::RenderingAnnotation)
  target_sources(quadlayout PRIVATE LayoutPicture.cxx)
  target_link_libraries(quadlayout PRIVATE VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::InteractionStyle VTK::RenderingFreeType VTK::RenderingAnnotation VTK::IOImage)
  vtk_module_autoinit(TARGETS quadlayout MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
    VTK::RenderingFreeType)
else ()
  target_sources(quadlayout PRIVATE LayoutPictureUnavailable.cxx)
endif ()
install(TARGETS quadlayout RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
