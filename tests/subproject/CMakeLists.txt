# A project that uses matgraph through add_subdirectory(), with global settings of its own that
# matgraph must neither need nor change (tests/subproject/run.cmake builds and runs it).
cmake_minimum_required(VERSION 3.18)
project(matgraph_subproject LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app-bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app-lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app-lib)
include(CTest)  # BUILD_TESTING ON: matgraph's own tests must still stay out

set(MATGRAPH_BUILD_TESTS OFF)
set(MATGRAPH_BUILD_PYTHON OFF)
set(MATGRAPH_BUILD_EXAMPLES OFF)
set(MATGRAPH_BUILD_BENCH OFF)
add_subdirectory(${MATGRAPH_SOURCE_DIR} matgraph)

# The programs of the find_package consumer (tests/consumer), built here from matgraph's sources.
add_executable(subproject_app ../consumer/main.cpp cxx20.cpp)
target_link_libraries(subproject_app PRIVATE matgraph::matgraph)
add_executable(subproject_app_c ../consumer/main.c)
target_link_libraries(subproject_app_c PRIVATE matgraph::c)

# matgraph left this project's settings alone.
set(expected CMAKE_CXX_STANDARD=20 CMAKE_BUILD_TYPE=${SUBPROJECT_BUILD_TYPE}
    CMAKE_RUNTIME_OUTPUT_DIRECTORY=${PROJECT_BINARY_DIR}/app-bin CMAKE_MODULE_PATH= CMAKE_POSITION_INDEPENDENT_CODE=
    CMAKE_CXX_VISIBILITY_PRESET= CMAKE_INSTALL_RPATH= MATGRAPH_TOP_LEVEL=)
foreach(pair IN LISTS expected)
  string(REGEX MATCH "^([^=]*)=(.*)$" _ "${pair}")
  if(NOT "${${CMAKE_MATCH_1}}" STREQUAL "${CMAKE_MATCH_2}")
    message(FATAL_ERROR "after add_subdirectory(matgraph): ${CMAKE_MATCH_1} is '${${CMAKE_MATCH_1}}', not '${CMAKE_MATCH_2}'")
  endif()
endforeach()
foreach(t matgraph_tests matgraph_example_cpp matgraph_bench _core)
  if(TARGET ${t})
    message(FATAL_ERROR "matgraph defined ${t} although its MATGRAPH_BUILD_* option is OFF")
  endif()
endforeach()
