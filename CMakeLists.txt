cmake_minimum_required(VERSION 3.16)
project(QuadLayout VERSION 0.1.0 LANGUAGES C CXX) # C: VTK's rendering modules look for MPI_C

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(QUADLAYOUT_WRAP_PYTHON "Wrap the VTK modules for Python (import quadlayout)" OFF)
option(QUADLAYOUT_BUILD_PARAVIEW_PLUGIN "Build the ParaView plugin" OFF)
option(QUADLAYOUT_ENABLE_ASAN "Build with AddressSanitizer and UBSan" OFF)
set(QUADLAYOUT_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH
  "The team's shared folder (real meshes, reference implementation); tests skip without it")
option(QUADLAYOUT_REQUIRE_SHARED_DATA
  "Fail (configure and tests) instead of skipping when the shared folder or a mesh is missing" OFF)
if (QUADLAYOUT_REQUIRE_SHARED_DATA)
  include(cmake/QuadLayoutSharedData.cmake)
  quadlayout_require_shared_data("${QUADLAYOUT_SHARED_DIR}")
endif ()

if (QUADLAYOUT_ENABLE_ASAN)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif ()

include(CTest)
include(cmake/QuadLayoutSmokeTest.cmake) # quadlayout_add_smoke_test, for examples and scripts

add_subdirectory(Filters/Core) # plain CMake, no VTK

if (QUADLAYOUT_BUILD_PARAVIEW_PLUGIN)
  find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager
    RemotingClientServerStream)
  # ParaView's VTK (9.2) imports every VTK target but finds the dependencies of the requested
  # modules only: ask it for what the filters, readers, tests and the CLI's picture link.
  find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel IOCore
    IOGeometry IOLegacy IOPLY IOXML FiltersVerdict
    IOExodus exodusII # the Exodus II export and its round-trip test (vtkExodusIIReader)
    OPTIONAL_COMPONENTS RenderingCore RenderingOpenGL2 InteractionStyle RenderingFreeType IOImage
    RenderingAnnotation)
else ()
  set(quadlayout_vtk_python_components)
  if (QUADLAYOUT_WRAP_PYTHON)
    set(quadlayout_vtk_python_components Python)
  endif ()
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel
    IOCore IOGeometry IOLegacy IOPLY IOXML FiltersVerdict ${quadlayout_vtk_python_components}
    IOExodus exodusII # the Exodus II export and its round-trip test (vtkExodusIIReader)
    OPTIONAL_COMPONENTS RenderingCore RenderingOpenGL2 InteractionStyle RenderingFreeType
    IOImage RenderingAnnotation) # for the CLI's layout.png (RenderingAnnotation: colour bar)
endif ()

vtk_module_scan(
  MODULE_FILES     "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
                   "${CMAKE_CURRENT_SOURCE_DIR}/Readers/vtk.module"
  REQUEST_MODULES  QuadLayout::Filters QuadLayout::Readers
  PROVIDES_MODULES quadlayout_modules
  ENABLE_TESTS     OFF)
vtk_module_build(MODULES ${quadlayout_modules} INSTALL_EXPORT QuadLayout
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/QuadLayout"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/QuadLayout")

# The installed package, found by find_package(QuadLayout) (Testing/Install builds the CLI
# against it). The build tree holds the same files, so QuadLayout_DIR may point there too.
include(CMakePackageConfigHelpers)
set(quadlayout_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/QuadLayout")
configure_package_config_file(cmake/QuadLayoutConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${quadlayout_cmake_dir}/QuadLayoutConfig.cmake"
  INSTALL_DESTINATION "${quadlayout_cmake_dir}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${quadlayout_cmake_dir}/QuadLayoutConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/${quadlayout_cmake_dir}/QuadLayoutConfig.cmake"
  "${CMAKE_BINARY_DIR}/${quadlayout_cmake_dir}/QuadLayoutConfigVersion.cmake"
  DESTINATION "${quadlayout_cmake_dir}")

if (QUADLAYOUT_WRAP_PYTHON) # the package layout of VTK's Examples/Modules/Wrapping
  vtk_module_python_default_destination(QUADLAYOUT_PYTHON_DESTINATION)
  vtk_module_wrap_python(MODULES ${quadlayout_modules} TARGET QuadLayout::Python
    PYTHON_PACKAGE "quadlayout" MODULE_DESTINATION "${QUADLAYOUT_PYTHON_DESTINATION}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}" BUILD_STATIC OFF INSTALL_HEADERS OFF)
  # The package imports its VTK dependencies first, then both wrapped modules.
  set(QUADLAYOUT_PYTHONPATH "${CMAKE_BINARY_DIR}/${QUADLAYOUT_PYTHON_DESTINATION}")
  file(GENERATE OUTPUT "${QUADLAYOUT_PYTHONPATH}/quadlayout/__init__.py" CONTENT
"\"\"\"QuadLayout's VTK filters, source, readers and writers (vtkQuadMeshSource, vtkQuadMeshValidator,
vtkSingularityExtractor, vtkPortGraphBuilder, vtkConstrainedMatching, vtkQuadMeshReader, ...).\"\"\"
import vtkmodules.vtkCommonCore
import vtkmodules.vtkCommonDataModel
import vtkmodules.vtkCommonExecutionModel
import vtkmodules.vtkIOCore

from .vtkQuadLayoutFilters import *
from .vtkQuadLayoutReaders import *
")
  install(FILES "${QUADLAYOUT_PYTHONPATH}/quadlayout/__init__.py"
    DESTINATION "${QUADLAYOUT_PYTHON_DESTINATION}/quadlayout")
  # The interpreter the tests and examples run: the one VTK's wrapping was built for.
  set(QUADLAYOUT_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" CACHE FILEPATH
    "Python that runs the Python tests and examples (it must import vtkmodules)")
endif ()

if (QUADLAYOUT_BUILD_PARAVIEW_PLUGIN) # the plugin (ParaView/) on the modules built above
  paraview_plugin_scan(PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/ParaView/paraview.plugin"
    PROVIDES_PLUGINS quadlayout_plugins ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}" LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
    PLUGINS ${quadlayout_plugins})
endif ()

add_subdirectory(Examples)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
