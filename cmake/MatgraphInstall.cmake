include(CMakePackageConfigHelpers)

install(TARGETS matgraph matgraph_c EXPORT matgraphTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS matgraph_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Installed binaries find libmatgraph next to them; build-tree binaries keep their build RPATH.
set_target_properties(matgraph matgraph_c matgraph_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/libmatgraph/include/matgraph
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The project's own base graphs for datasets (matgraph dataset build --sources <datadir>/matgraph/base_graphs).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/libmatgraph/data/base_graphs DESTINATION ${CMAKE_INSTALL_DATADIR}/matgraph)
install(FILES ${PROJECT_BINARY_DIR}/include/matgraph/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/matgraph)
install(FILES ${PROJECT_SOURCE_DIR}/bindings/c/matgraph.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(MATGRAPH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/matgraph)
install(EXPORT matgraphTargets NAMESPACE matgraph:: DESTINATION ${MATGRAPH_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/matgraphConfig.cmake.in
  ${PROJECT_BINARY_DIR}/matgraphConfig.cmake INSTALL_DESTINATION ${MATGRAPH_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/matgraphConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/matgraphConfig.cmake ${PROJECT_BINARY_DIR}/matgraphConfigVersion.cmake
        DESTINATION ${MATGRAPH_CMAKE_DIR})
