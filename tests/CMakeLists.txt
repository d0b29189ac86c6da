find_package(Catch2 2 REQUIRED)
include(Catch)

file(GLOB MATGRAPH_TEST_SOURCES CONFIGURE_DEPENDS cpp/*.cpp)
add_executable(matgraph_tests ${MATGRAPH_TEST_SOURCES})
target_link_libraries(matgraph_tests PRIVATE matgraph Catch2::Catch2 fmt::fmt)
target_include_directories(matgraph_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cpp)
target_compile_definitions(matgraph_tests PRIVATE
  MATGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MATGRAPH_CLI="$<TARGET_FILE:matgraph_cli>")
target_precompile_headers(matgraph_tests PRIVATE <ATen/ATen.h> <catch2/catch.hpp>)
set_source_files_properties(cpp/test_main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
catch_discover_tests(matgraph_tests TEST_PREFIX "cpp." PROPERTIES ENVIRONMENT "MATGRAPH_NUM_THREADS=1")

add_subdirectory(c)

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
