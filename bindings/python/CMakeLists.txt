# The Python package: the pybind11 module `_core` plus the pure-Python files of python/matgraph/,
# assembled in ${PROJECT_BINARY_DIR}/python/matgraph so that
#   PYTHONPATH=<build>/python python3 -c "import matgraph"
# works without installing.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
find_package(pybind11 2.10 CONFIG REQUIRED)

# The module is only usable from an interpreter that has the torch of the libtorch it links
# (on Debian: /usr/bin/python3 with python3-torch, not a pyenv or venv python).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import torch; print(torch.__version__)"
                RESULT_VARIABLE _mg_torch_rc OUTPUT_VARIABLE _mg_torch_version ERROR_QUIET
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT _mg_torch_rc EQUAL 0)
  message(WARNING "${Python3_EXECUTABLE} cannot import torch: the matgraph Python package will not import "
                  "with it. Configure with -DPython3_EXECUTABLE=/usr/bin/python3 (Debian's python3-torch).")
else()
  message(STATUS "matgraph Python package for ${Python3_EXECUTABLE} (torch ${_mg_torch_version})")
endif()

# Tensors cross the boundary through torch's own pybind11 casters, which live in libtorch_python.
find_library(MATGRAPH_TORCH_PYTHON_LIBRARY torch_python
  HINTS ${TORCH_INSTALL_PREFIX}/lib /usr/lib/x86_64-linux-gnu REQUIRED)

set(MATGRAPH_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/matgraph)

# NO_EXTRAS: no LTO (link time on small machines) and no stripping (readable backtraces).
pybind11_add_module(_core MODULE NO_EXTRAS module.cpp graph.cpp tensors.cpp sbs.cpp optim.cpp dataset.cpp sequence.cpp models.cpp)
target_link_libraries(_core PRIVATE matgraph ${MATGRAPH_TORCH_PYTHON_LIBRARY})
matgraph_target_defaults(_core)
target_compile_options(_core PRIVATE -Wall -Wextra)

# Build tree: find libmatgraph in build/lib relative to the module; installed: relative to the
# install prefix's library dir.
file(RELATIVE_PATH _mg_build_rel ${MATGRAPH_PYTHON_PACKAGE_DIR} ${PROJECT_BINARY_DIR}/lib)
# Debian's python3 searches <prefix>/lib/python3/dist-packages (not the multiarch libdir).
set(MATGRAPH_PYTHON_INSTALL_DIR lib/python3/dist-packages/matgraph CACHE STRING
    "Where the Python package is installed, relative to the prefix")
file(RELATIVE_PATH _mg_install_rel ${CMAKE_INSTALL_PREFIX}/${MATGRAPH_PYTHON_INSTALL_DIR}
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
# A wheel (pip install ., python/build_backend) holds libmatgraph next to the module.
option(MATGRAPH_PYTHON_WHEEL "Install the Python package as a self-contained wheel (component matgraph_wheel)" OFF)
if(MATGRAPH_PYTHON_WHEEL)
  set(_mg_install_rpath "$ORIGIN")
else()
  set(_mg_install_rpath "$ORIGIN/${_mg_install_rel}")
endif()
set_target_properties(_core PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${MATGRAPH_PYTHON_PACKAGE_DIR}
  BUILD_RPATH_USE_ORIGIN ON
  BUILD_RPATH "$ORIGIN/${_mg_build_rel}"
  INSTALL_RPATH "${_mg_install_rpath}")

# Copy the package's Python files next to the module at build time, so edits propagate on the
# next build. Listed explicitly: the test `sources.listed` fails when a file of python/matgraph/
# is missing here.
set(MATGRAPH_PYTHON_SOURCES)
foreach(name __init__.py _core.pyi _registry.py dataset.py py.typed)
  list(APPEND MATGRAPH_PYTHON_SOURCES ${PROJECT_SOURCE_DIR}/python/matgraph/${name})
endforeach()
set(MATGRAPH_PYTHON_COPIES "")
foreach(src IN LISTS MATGRAPH_PYTHON_SOURCES)
  get_filename_component(name ${src} NAME)
  set(dst ${MATGRAPH_PYTHON_PACKAGE_DIR}/${name})
  add_custom_command(OUTPUT ${dst}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${dst}
    DEPENDS ${src}
    COMMENT "Copying python/matgraph/${name}"
    VERBATIM)
  list(APPEND MATGRAPH_PYTHON_COPIES ${dst})
endforeach()
add_custom_target(matgraph_python_files ALL DEPENDS ${MATGRAPH_PYTHON_COPIES})
set_property(TARGET matgraph_python_files PROPERTY MATGRAPH_LISTED_SOURCES ${MATGRAPH_PYTHON_SOURCES})
add_dependencies(_core matgraph_python_files)

if(MATGRAPH_INSTALL)
  install(TARGETS _core LIBRARY DESTINATION ${MATGRAPH_PYTHON_INSTALL_DIR})
  install(FILES ${MATGRAPH_PYTHON_SOURCES} DESTINATION ${MATGRAPH_PYTHON_INSTALL_DIR})
endif()

# The wheel's contents, relative to its root (the build backend installs this component only):
# matgraph/{*.py, _core.pyi, py.typed, _core.<abi>.so, libmatgraph.so.<soversion>}.
if(MATGRAPH_PYTHON_WHEEL)
  install(TARGETS _core LIBRARY DESTINATION matgraph COMPONENT matgraph_wheel)
  install(TARGETS matgraph LIBRARY DESTINATION matgraph NAMELINK_SKIP COMPONENT matgraph_wheel)
  install(FILES ${MATGRAPH_PYTHON_SOURCES} DESTINATION matgraph COMPONENT matgraph_wheel)
endif()
