set(classes
  vtkQuadMeshFEMWriter
  vtkQuadMeshOBJReader
  vtkQuadMeshOFFReader
  vtkQuadMeshOFFWriter
  vtkQuadMeshPolyDataWriter
  vtkQuadMeshReader
  vtkQuadMeshWriter)

# EXPORT_MACRO_PREFIX: the headers use QUADLAYOUTREADERS_EXPORT (the default would be
# VTKQUADLAYOUTREADERS_EXPORT, from the library name).
vtk_module_add_module(QuadLayout::Readers
  EXPORT_MACRO_PREFIX QUADLAYOUTREADERS
  CLASSES ${classes}
  SOURCES vtkQuadMeshFEMModel.cxx vtkQuadMeshExodusExport.cxx vtkQuadMeshGmshExport.cxx
    vtkQuadMeshAbaqusExport.cxx vtkQuadMeshNastranExport.cxx
    vtkQuadMeshFEMTextFile.cxx
  PRIVATE_HEADERS vtkQuadMeshErrorCapture.h vtkQuadMeshFileNames.h vtkQuadMeshTextParsing.h
    vtkQuadMeshFEMModel.h vtkQuadMeshFEMExport.h)

# Gmsh's C++ API writes the .msh export (Debian libgmsh-dev: gmsh.h, libgmsh.so, no CMake
# package).
find_path(QUADLAYOUT_GMSH_INCLUDE_DIR gmsh.h DOC "Directory of Gmsh's gmsh.h (libgmsh-dev)")
find_library(QUADLAYOUT_GMSH_LIBRARY gmsh DOC "Gmsh's library (libgmsh-dev)")
if (NOT QUADLAYOUT_GMSH_INCLUDE_DIR OR NOT QUADLAYOUT_GMSH_LIBRARY)
  message(FATAL_ERROR "Gmsh's C++ API not found (Debian: apt-get install libgmsh-dev); "
    "vtkQuadMeshFEMWriter writes .msh through it")
endif ()
vtk_module_include(QuadLayout::Readers PRIVATE "${QUADLAYOUT_GMSH_INCLUDE_DIR}")
vtk_module_link(QuadLayout::Readers PRIVATE "${QUADLAYOUT_GMSH_LIBRARY}")
