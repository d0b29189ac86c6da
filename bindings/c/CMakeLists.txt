# The C ABI (bindings/c/matgraph.h): a thin, exception-free layer over the C++ library.
# Shared or static like libmatgraph (MATGRAPH_BUILD_SHARED).
add_library(matgraph_c ${MATGRAPH_LIBRARY_TYPE} matgraph_c.cpp)
add_library(matgraph::c ALIAS matgraph_c)
matgraph_target_defaults(matgraph_c)
target_include_directories(matgraph_c PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(matgraph_c PRIVATE matgraph fmt::fmt)
# MG_API (matgraph.h): MG_BUILDING_LIBRARY while building the shared library; MG_STATIC for the
# static one and everything that uses it.
if(MATGRAPH_BUILD_SHARED)
  target_compile_definitions(matgraph_c PRIVATE MG_BUILDING_LIBRARY)
else()
  target_compile_definitions(matgraph_c PUBLIC MG_STATIC)
endif()
set_target_properties(matgraph_c PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# No precompiled header: GCC refuses matgraph's (REUSE_FROM) because its -D set differs
# (matgraph_EXPORTS, spdlog's definitions), and this one file compiles in seconds without it.
target_compile_options(matgraph_c PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

# The header's version macros must agree with project(VERSION).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/matgraph.h MG_HEADER)
foreach(part MAJOR MINOR PATCH)
  string(REGEX MATCH "#define MG_VERSION_${part} ([0-9]+)" _m "${MG_HEADER}")
  if(NOT CMAKE_MATCH_1 STREQUAL PROJECT_VERSION_${part})
    message(FATAL_ERROR "bindings/c/matgraph.h MG_VERSION_${part} (${CMAKE_MATCH_1}) != project version ${PROJECT_VERSION}")
  endif()
endforeach()
# Re-run the check when the header changes.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/matgraph.h)
