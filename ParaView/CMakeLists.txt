# The ParaView plugin: the modules are built at the top level, so MODULES only adds their
# client-server wrapping (as in ParaView's ComplexPluginArchitecture example); the proxies are
# in the two XML files. XML_DOCUMENTATION OFF avoids a Qt5 lookup (TOOLCHAIN.md).
paraview_add_plugin(QuadLayout
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  XML_DOCUMENTATION OFF
  MODULES QuadLayout::Filters QuadLayout::Readers
  SERVER_MANAGER_XML QuadLayoutFilters.xml QuadLayoutReaders.xml)
target_link_libraries(QuadLayout PRIVATE QuadLayout::Filters QuadLayout::Readers)
