# Tests of the C ABI (bindings/c/matgraph.h).

# The header compiles as strict C99 and every declaration in it links against the library.
add_executable(matgraph_c_header_test header_test.c)
matgraph_target_defaults(matgraph_c_header_test)
target_link_libraries(matgraph_c_header_test PRIVATE matgraph::c)
set_target_properties(matgraph_c_header_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(matgraph_c_header_test PRIVATE -Wall -Wextra -pedantic -Werror -Wstrict-prototypes)
endif()
add_test(NAME c.header COMMAND matgraph_c_header_test)

# The ABI's behaviour. Argument 1: a graph file (the program falls back to a graph of its own
# when the file does not exist); an optional argument 2 receives the 64 px basecolor as raw
# little-endian float32.
add_executable(matgraph_test_c_api test_c_api.c)
matgraph_target_defaults(matgraph_test_c_api)
target_link_libraries(matgraph_test_c_api PRIVATE matgraph::c)
set_target_properties(matgraph_test_c_api PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(matgraph_test_c_api PRIVATE -Wall -Wextra -pedantic -Werror)
endif()
add_test(NAME c.api COMMAND matgraph_test_c_api ${PROJECT_SOURCE_DIR}/examples/graphs/bricks.json)
set_tests_properties(c.api PROPERTIES ENVIRONMENT "MATGRAPH_NUM_THREADS=1" TIMEOUT 300)

# The C example, end to end (built by examples/c when examples are enabled).
if(TARGET matgraph_example_c)
  set(MATGRAPH_C_EXAMPLE_GRAPH ${PROJECT_SOURCE_DIR}/examples/graphs/bricks.json)
  if(NOT EXISTS ${MATGRAPH_C_EXAMPLE_GRAPH})
    set(MATGRAPH_C_EXAMPLE_GRAPH ${CMAKE_CURRENT_SOURCE_DIR}/minimal_graph.json)
  endif()
  add_test(NAME c.example COMMAND matgraph_example_c ${MATGRAPH_C_EXAMPLE_GRAPH} 64)
  set_tests_properties(c.example PROPERTIES ENVIRONMENT "MATGRAPH_NUM_THREADS=1" TIMEOUT 300)
endif()
