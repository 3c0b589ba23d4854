set(classes
  vtkConstrainedMatching
  vtkFeatureCurveExtractor
  vtkFeatureCut
  vtkOptimalBaseComplex
  vtkPortGraphBuilder
  vtkQuadMeshSource
  vtkQuadLayoutRemesher
  vtkQuadMeshValidator
  vtkSingularityExtractor)

vtk_module_add_module(QuadLayout::Filters
  EXPORT_MACRO_PREFIX QUADLAYOUTFILTERS
  CLASSES ${classes}
  HEADERS vtkQuadLayoutArrays.h # the output arrays' names: the filters' documented contract
  PRIVATE_CLASSES vtkFeatureCurveDetection vtkPortGraphPolyData vtkQuadElementQuality vtkQuadLayoutFieldData
    vtkQuadMeshConversion)
vtk_module_link(QuadLayout::Filters PRIVATE QuadLayoutCore)
