configure_file(include/matgraph/version.hpp.in ${PROJECT_BINARY_DIR}/include/matgraph/version.hpp @ONLY)

# One folder per area; each area's public surface is one header in include/matgraph/.
file(GLOB MATGRAPH_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
file(GLOB MATGRAPH_GRAPH_SOURCES CONFIGURE_DEPENDS src/graph/*.cpp)
file(GLOB MATGRAPH_EVAL_SOURCES CONFIGURE_DEPENDS src/eval/*.cpp)
file(GLOB MATGRAPH_NODES_SOURCES CONFIGURE_DEPENDS src/nodes/*.cpp)
file(GLOB MATGRAPH_RENDER_SOURCES CONFIGURE_DEPENDS src/render/*.cpp)
file(GLOB MATGRAPH_IO_SOURCES CONFIGURE_DEPENDS src/io/*.cpp)
file(GLOB MATGRAPH_SBS_SOURCES CONFIGURE_DEPENDS src/sbs/*.cpp)
file(GLOB MATGRAPH_LOSSES_SOURCES CONFIGURE_DEPENDS src/losses/*.cpp)
file(GLOB MATGRAPH_OPTIM_SOURCES CONFIGURE_DEPENDS src/optim/*.cpp)
file(GLOB MATGRAPH_ENCODE_SOURCES CONFIGURE_DEPENDS src/encode/*.cpp)
file(GLOB MATGRAPH_DATASET_SOURCES CONFIGURE_DEPENDS src/dataset/*.cpp)
file(GLOB MATGRAPH_SEQUENCE_SOURCES CONFIGURE_DEPENDS src/sequence/*.cpp)
file(GLOB MATGRAPH_MODELS_SOURCES CONFIGURE_DEPENDS src/models/*.cpp)
file(GLOB MATGRAPH_SAMPLING_SOURCES CONFIGURE_DEPENDS src/sampling/*.cpp)

add_library(matgraph SHARED
  ${MATGRAPH_CORE_SOURCES} ${MATGRAPH_GRAPH_SOURCES} ${MATGRAPH_EVAL_SOURCES}
  ${MATGRAPH_NODES_SOURCES} ${MATGRAPH_RENDER_SOURCES} ${MATGRAPH_IO_SOURCES} ${MATGRAPH_SBS_SOURCES}
  ${MATGRAPH_LOSSES_SOURCES} ${MATGRAPH_OPTIM_SOURCES} ${MATGRAPH_ENCODE_SOURCES} ${MATGRAPH_DATASET_SOURCES}
  ${MATGRAPH_SEQUENCE_SOURCES} ${MATGRAPH_MODELS_SOURCES} ${MATGRAPH_SAMPLING_SOURCES})
add_library(matgraph::matgraph ALIAS matgraph)

# The default model is embedded into the library (.incbin), so generation needs no data files.
set(MATGRAPH_DEFAULT_MODEL_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data/models/default)
if(EXISTS ${MATGRAPH_DEFAULT_MODEL_DIR}/config.json AND EXISTS ${MATGRAPH_DEFAULT_MODEL_DIR}/weights.safetensors)
  set_source_files_properties(src/models/model_files.cpp PROPERTIES
    COMPILE_DEFINITIONS "MATGRAPH_DEFAULT_MODEL_DIR=\"${MATGRAPH_DEFAULT_MODEL_DIR}\""
    OBJECT_DEPENDS "${MATGRAPH_DEFAULT_MODEL_DIR}/config.json;${MATGRAPH_DEFAULT_MODEL_DIR}/weights.safetensors"
    SKIP_PRECOMPILE_HEADERS ON)
else()
  message(STATUS "matgraph: no default model in ${MATGRAPH_DEFAULT_MODEL_DIR}; Model::default_model() will throw")
endif()
target_include_directories(matgraph PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(matgraph
  PUBLIC ${TORCH_LIBRARIES}
  PRIVATE fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json PkgConfig::OIIO Threads::Threads pugixml::pugixml)
target_compile_options(matgraph PRIVATE -Wall -Wextra)
set_target_properties(matgraph PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# ATen headers dominate compile time: precompile them once for the whole library.
target_precompile_headers(matgraph PRIVATE <ATen/ATen.h> <vector> <string> <map>)

# The command-line tool.
file(GLOB MATGRAPH_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(matgraph_cli ${MATGRAPH_CLI_SOURCES})
set_target_properties(matgraph_cli PROPERTIES OUTPUT_NAME matgraph)
target_link_libraries(matgraph_cli PRIVATE matgraph CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
target_include_directories(matgraph_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
