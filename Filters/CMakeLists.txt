set(classes
  vtkConstrainedMatching
  vtkOptimalBaseComplex
  vtkPortGraphBuilder
  vtkQuadMeshSource
  vtkQuadLayoutRemesher
  vtkQuadMeshValidator
  vtkSingularityExtractor)

vtk_module_add_module(QuadLayout::Filters
  EXPORT_MACRO_PREFIX QUADLAYOUTFILTERS
  CLASSES ${classes}
  PRIVATE_CLASSES vtkPortGraphPolyData vtkQuadLayoutFieldData vtkQuadMeshConversion
  PRIVATE_HEADERS vtkQuadLayoutArrays.h)
vtk_module_link(QuadLayout::Filters PRIVATE QuadLayoutCore)
