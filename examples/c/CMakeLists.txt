# A C program using the C ABI: load a graph, validate, evaluate, render, print map statistics.
add_executable(matgraph_example_c render_material.c)
matgraph_target_defaults(matgraph_example_c)
target_link_libraries(matgraph_example_c PRIVATE matgraph::c)
set_target_properties(matgraph_example_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(matgraph_example_c PRIVATE -Wall -Wextra -pedantic)
endif()
