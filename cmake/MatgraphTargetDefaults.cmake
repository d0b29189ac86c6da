# Settings of matgraph's own targets, set on each target (never as global CMAKE_* variables), so
# that a parent project that add_subdirectory()s matgraph keeps its own settings for its targets.
#
#   matgraph_target_defaults(<target>)
#
# C++17 without extensions, hidden visibility (the API is exported explicitly: MATGRAPH_API,
# MG_API), position-independent code (the static library is linked into the shared C ABI library
# and the Python module). Only when matgraph is the top-level project, the build-tree layout the
# tests and scripts rely on: executables in <build>/bin, libraries in <build>/lib. As a subproject
# the parent's CMAKE_*_OUTPUT_DIRECTORY (or CMake's default) applies.
function(matgraph_target_defaults target)
  set_target_properties(${target} PROPERTIES
    CXX_STANDARD 17
    CXX_STANDARD_REQUIRED ON
    CXX_EXTENSIONS OFF
    C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    POSITION_INDEPENDENT_CODE ON)
  if(MATGRAPH_TOP_LEVEL)
    set_target_properties(${target} PROPERTIES
      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin
      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib
      ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
  endif()
endfunction()
