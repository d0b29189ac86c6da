find_package(benchmark REQUIRED)
add_executable(matgraph_bench bench_eval.cpp)
matgraph_target_defaults(matgraph_bench)
target_link_libraries(matgraph_bench PRIVATE matgraph benchmark::benchmark)
target_compile_definitions(matgraph_bench PRIVATE MATGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Sampling speed of the generative models (plain program: prints a table).
add_executable(matgraph_bench_generate bench_generate.cpp)
matgraph_target_defaults(matgraph_bench_generate)
target_link_libraries(matgraph_bench_generate PRIVATE matgraph fmt::fmt)
target_compile_definitions(matgraph_bench_generate PRIVATE MATGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Encoding speed of the condition encoders, images and text (plain program: prints a table).
add_executable(matgraph_bench_encode bench_encode.cpp)
matgraph_target_defaults(matgraph_bench_encode)
target_link_libraries(matgraph_bench_encode PRIVATE matgraph fmt::fmt)
target_compile_definitions(matgraph_bench_encode PRIVATE MATGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
