# The quadlayout command-line program: each subcommand is a VTK pipeline of the stage filters.
# Built from the top level, or on its own against an installed QuadLayout:
#   cmake -S Examples/quadlayout -B build-cli -DCMAKE_PREFIX_PATH=<QuadLayout's prefix>
if (CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.16)
  project(quadlayout LANGUAGES C CXX) # C: VTK's rendering modules look for MPI_C
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  include(GNUInstallDirs)
  find_package(QuadLayout REQUIRED)
  find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel IOGeometry
    OPTIONAL_COMPONENTS RenderingCore RenderingOpenGL2 InteractionStyle RenderingFreeType
    IOImage)
endif ()

add_executable(quadlayout
  quadlayout.cxx
  BatchCommand.cxx
  BenchCommand.cxx
  CommandLine.cxx
  ExportCommand.cxx
  GraphCommand.cxx
  JsonWriter.cxx
  MatchCommand.cxx
  PairFigures.cxx
  PipelineFigures.cxx
  RemeshFigures.cxx
  RemeshSnapshot.cxx
  RunCommand.cxx
  RunRemesh.cxx
  StagePipeline.cxx
  StatsCommand.cxx)
target_link_libraries(quadlayout PRIVATE QuadLayout::Filters QuadLayout::Readers
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::IOGeometry) # bench times vtkOBJReader as the reference parse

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
# `batch` deals meshes over MPI ranks when MPI is there (Debian: libopenmpi-dev, which
# libvtk9-dev pulls in); without it, batch runs every mesh in one process.
find_package(MPI COMPONENTS C QUIET)
if (MPI_C_FOUND)
  target_compile_definitions(quadlayout PRIVATE QUADLAYOUT_WITH_MPI)
  target_link_libraries(quadlayout PRIVATE MPI::MPI_C)
endif ()
install(TARGETS quadlayout RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
