# The ParaView plugin: the modules are built at the top level, so MODULES only adds their
# client-server wrapping (as in ParaView's ComplexPluginArchitecture example); the proxies are
# in the two XML files. XML_DOCUMENTATION ON (the default, written out) turns the XML's
# <Documentation> into the GUI's help pages (a .qch embedded in the plugin); it needs Qt5's
# help and xmlpatterns tools (.ci/paraview installs them).
paraview_add_plugin(QuadLayout
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  XML_DOCUMENTATION ON
  MODULES QuadLayout::Filters QuadLayout::Readers
  SERVER_MANAGER_XML QuadLayoutFilters.xml QuadLayoutReaders.xml)
target_link_libraries(QuadLayout PRIVATE QuadLayout::Filters QuadLayout::Readers)
if (PARAVIEW_USE_QT) # the help pages exist (paraview_add_plugin makes them only with Qt)
  # ParaView 5.11's paraview_client_documentation leaves the XML files out of the help pages'
  # dependencies (it names an unset variable) and the .qch depends on the pages' target only,
  # so an edited <Documentation> would not reach the help of an incremental build.
  add_custom_command(APPEND OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/paraview_help/QuadLayout_doc.xslt"
    DEPENDS QuadLayoutFilters.xml QuadLayoutReaders.xml)
  add_custom_command(APPEND OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/paraview_help/QuadLayout.qch"
    DEPENDS "${CMAKE_CURRENT_BINARY_DIR}/paraview_help/QuadLayout_doc.xslt")
endif ()
