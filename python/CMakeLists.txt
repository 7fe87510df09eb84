# The Python package hdmm: the pybind11 module hdmm._core over the library, and the pure-Python
# package around it, put together in the build tree (build/python/hdmm), which
# scripts/build.sh puts on the Python path of Debian's python3 (a .pth file).
# Python3_EXECUTABLE picks the interpreter; by default Debian's /usr/bin/python3, the one its
# python3-numpy and pybind11 packages are for (another python3 may come first on PATH).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the package is built for")
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(hdmm_package_dir "${CMAKE_CURRENT_BINARY_DIR}/hdmm")
pybind11_add_module(hdmm_python MODULE NO_EXTRAS
  src/module.cpp src/config_binding.cpp src/runs_binding.cpp src/select_binding.cpp
  src/emla_binding.cpp)
set_target_properties(hdmm_python PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY "${hdmm_package_dir}")
target_link_libraries(hdmm_python PRIVATE hdmm::hdmm hdmm::select)
# The static libraries go into a shared module.
set_target_properties(hdmm hdmm_select PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The pure-Python files, copied beside the module whenever they change.
# _core.pyi and py.typed (PEP 561): the types of the package, for checkers and IDEs.
set(hdmm_python_files hdmm/__init__.py hdmm/distributed.py hdmm/_core.pyi hdmm/py.typed)
set(hdmm_python_copies)
foreach(f IN LISTS hdmm_python_files)
  add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/${f}"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${CMAKE_CURRENT_SOURCE_DIR}/${f}"
            "${CMAKE_CURRENT_BINARY_DIR}/${f}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${f}" VERBATIM)
  list(APPEND hdmm_python_copies "${CMAKE_CURRENT_BINARY_DIR}/${f}")
endforeach()
add_custom_target(hdmm_python_files ALL DEPENDS ${hdmm_python_copies})
add_dependencies(hdmm_python hdmm_python_files)

# For scripts/test.sh and tests/python: where the package is, and the interpreter it is for.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/python-path.txt" "${CMAKE_CURRENT_BINARY_DIR}\n")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/python-executable.txt" "${Python3_EXECUTABLE}\n")
