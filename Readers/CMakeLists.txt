set(classes
  vtkQuadMeshOBJReader
  vtkQuadMeshOFFReader
  vtkQuadMeshOFFWriter
  vtkQuadMeshReader
  vtkQuadMeshWriter)

# EXPORT_MACRO_PREFIX: the headers use QUADLAYOUTREADERS_EXPORT (the default would be
# VTKQUADLAYOUTREADERS_EXPORT, from the library name).
vtk_module_add_module(QuadLayout::Readers
  EXPORT_MACRO_PREFIX QUADLAYOUTREADERS
  CLASSES ${classes}
  PRIVATE_HEADERS vtkQuadMeshErrorCapture.h vtkQuadMeshFileNames.h vtkQuadMeshTextParsing.h)
