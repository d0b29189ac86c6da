find_package(Catch2 2 REQUIRED)
include(Catch)

# Listed explicitly; the test `sources.listed` below fails when a .cpp of cpp/ is missing here.
add_executable(matgraph_tests
  cpp/support.cpp cpp/test_main.cpp cpp/test_core.cpp
  cpp/test_dataset.cpp cpp/test_encode.cpp cpp/test_eval.cpp cpp/test_graph.cpp cpp/test_io.cpp cpp/test_losses.cpp
  cpp/test_models.cpp cpp/test_nodes.cpp cpp/test_nodes_atomic.cpp cpp/test_nodes_bricks.cpp cpp/test_nodes_extras.cpp
  cpp/test_nodes_filters.cpp cpp/test_nodes_materials.cpp cpp/test_nodes_normals_noises.cpp
  cpp/test_nodes_patterns_spots.cpp cpp/test_optim.cpp cpp/test_render.cpp cpp/test_sbs.cpp cpp/test_sequence.cpp)
matgraph_target_defaults(matgraph_tests)
target_link_libraries(matgraph_tests PRIVATE matgraph Catch2::Catch2 fmt::fmt)
# The core test reaches internal utilities (libmatgraph/src/core/*.hpp) that have no public header.
target_include_directories(matgraph_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cpp ${PROJECT_SOURCE_DIR}/libmatgraph/src)
target_compile_definitions(matgraph_tests PRIVATE
  MATGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MATGRAPH_CLI="$<TARGET_FILE:matgraph_cli>")
target_precompile_headers(matgraph_tests PRIVATE <ATen/ATen.h> <catch2/catch.hpp>)
set_source_files_properties(cpp/test_main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
catch_discover_tests(matgraph_tests TEST_PREFIX "cpp." PROPERTIES ENVIRONMENT "MATGRAPH_NUM_THREADS=1")

add_subdirectory(c)

# Every .cpp of libmatgraph/src, libmatgraph/cli and tests/cpp (and every file of python/matgraph)
# is in a source list, and every node file is in MATGRAPH_NODE_SOURCES: a forgotten file fails
# here instead of being silently left out of the build.
set(_mg_listed "")
foreach(t matgraph matgraph_cli matgraph_tests matgraph_python_files)
  if(NOT TARGET ${t})
    continue()
  endif()
  get_target_property(dir ${t} SOURCE_DIR)
  get_target_property(srcs ${t} SOURCES)
  if(t STREQUAL matgraph_python_files)
    get_target_property(srcs ${t} MATGRAPH_LISTED_SOURCES)
  endif()
  foreach(s IN LISTS srcs)
    get_filename_component(abs ${s} ABSOLUTE BASE_DIR ${dir})
    list(APPEND _mg_listed ${abs})
  endforeach()
endforeach()
get_target_property(_mg_node_sources matgraph MATGRAPH_NODE_SOURCES)
list(TRANSFORM _mg_node_sources PREPEND ${PROJECT_SOURCE_DIR}/libmatgraph/)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/listed_sources.cmake CONTENT [[
set(LISTED_SOURCES "@_mg_listed@")
set(NODE_SOURCES "@_mg_node_sources@")
set(CHECK_PYTHON @MATGRAPH_BUILD_PYTHON@)
]] @ONLY)
add_test(NAME sources.listed COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
  -DLISTS=${CMAKE_CURRENT_BINARY_DIR}/listed_sources.cmake -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sources.cmake)

# matgraph as a subproject (add_subdirectory) of a project with other global settings.
add_test(NAME consumer.add_subdirectory
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/subproject
    -DMATGRAPH_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/subproject-work
    -DGRAPH=${PROJECT_SOURCE_DIR}/examples/graphs/bricks.json
    -DCXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/subproject/run.cmake)
# It compiles libmatgraph a second time (once, then only what changed: the work directory is
# kept, and ccache is used when available) with -j2.
set_tests_properties(consumer.add_subdirectory PROPERTIES TIMEOUT 3600 PROCESSORS 2)

# A CMake project outside this tree finds the installed package and links it.
add_test(NAME consumer.find_package
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DPROJECT_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
    -DGRAPH=${PROJECT_SOURCE_DIR}/examples/graphs/bricks.json
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(consumer.find_package PROPERTIES TIMEOUT 600)

# The command-line tool, end to end.
add_test(NAME cli.render COMMAND ${CMAKE_COMMAND}
  -DCLI=$<TARGET_FILE:matgraph_cli> -DGRAPH=${PROJECT_SOURCE_DIR}/examples/graphs/bricks.json
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-render -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/render.cmake)

# Fitting a graph to an image from the command line.
add_test(NAME cli.optimize COMMAND ${CMAKE_COMMAND}
  -DCLI=$<TARGET_FILE:matgraph_cli> -DGRAPH=${PROJECT_SOURCE_DIR}/examples/graphs/wood.json
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-optimize -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/optimize.cmake)

# Building, merging and inspecting a dataset from the command line.
add_test(NAME cli.dataset COMMAND ${CMAKE_COMMAND}
  -DCLI=$<TARGET_FILE:matgraph_cli> -DSOURCES=${PROJECT_SOURCE_DIR}/examples/graphs
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-dataset -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/dataset.cmake)

# Training (the CI smoke test) and generation from the command line.
add_test(NAME cli.train_generate COMMAND ${CMAKE_COMMAND}
  -DCLI=$<TARGET_FILE:matgraph_cli> -DSOURCES=${PROJECT_SOURCE_DIR}/examples/graphs
  -DPROMPT=${PROJECT_SOURCE_DIR}/examples/prompts/bricks_photo.png
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-train-generate -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/train_generate.cmake)

# The C++ example fits a parameter back to its own render.
add_test(NAME example.cpp COMMAND matgraph_example_cpp ${PROJECT_SOURCE_DIR}/examples/graphs/tiles.json)


# Substance import from the command line: strict, lenient, malformed, and render straight from .sbs.
add_test(NAME cli.import COMMAND ${CMAKE_COMMAND}
  -DCLI=$<TARGET_FILE:matgraph_cli> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data/sbs
  -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli-import -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/import.cmake)
