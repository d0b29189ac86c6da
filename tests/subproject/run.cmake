# Configures tests/subproject (which add_subdirectory()s matgraph), builds only its two programs
# (and what they need) with -j2, and runs them. The work directory is kept between runs, so a rerun
# rebuilds only what changed; the compiler launcher (ccache) of the enclosing build is reused.
#   cmake -DSOURCE_DIR=.. -DMATGRAPH_SOURCE_DIR=.. -DWORK_DIR=.. -DGRAPH=.. [-DCXX_COMPILER_LAUNCHER=ccache]
#         [-DBUILD_TYPE=Debug] [-DBUILD_SHARED_LIBS=OFF] -P run.cmake
# A build type of the parent's own, without flags (quicker to compile than an optimised one):
# matgraph, as a subproject, must not replace it with its default (Release).
if(NOT BUILD_TYPE)
  set(BUILD_TYPE NoOpt)
endif()
set(args -S ${SOURCE_DIR} -B ${WORK_DIR} -G Ninja -DMATGRAPH_SOURCE_DIR=${MATGRAPH_SOURCE_DIR}
    -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DSUBPROJECT_BUILD_TYPE=${BUILD_TYPE})
if(NOT CXX_COMPILER_LAUNCHER)
  find_program(CXX_COMPILER_LAUNCHER ccache)
endif()
if(CXX_COMPILER_LAUNCHER)
  list(APPEND args -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_COMPILER_LAUNCHER} -DCMAKE_C_COMPILER_LAUNCHER=${CXX_COMPILER_LAUNCHER})
endif()
if(DEFINED BUILD_SHARED_LIBS)
  list(APPEND args -DBUILD_SHARED_LIBS=${BUILD_SHARED_LIBS})
endif()
execute_process(COMMAND ${CMAKE_COMMAND} ${args} RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "subproject configure failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR} -j2 --target subproject_app subproject_app_c
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "subproject build failed (${rc})")
endif()
# matgraph's libraries follow the parent's CMAKE_LIBRARY_OUTPUT_DIRECTORY / ARCHIVE_OUTPUT_DIRECTORY.
file(GLOB libs ${WORK_DIR}/app-lib/libmatgraph.* ${WORK_DIR}/app-lib/libmatgraph_c.*)
if(NOT libs)
  message(FATAL_ERROR "no libmatgraph in the parent project's output directory ${WORK_DIR}/app-lib")
endif()
foreach(exe subproject_app subproject_app_c)
  execute_process(COMMAND ${WORK_DIR}/app-bin/${exe} ${GRAPH} RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "${exe} failed (${rc})")
  endif()
endforeach()
