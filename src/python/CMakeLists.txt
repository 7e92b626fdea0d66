# SPDX-License-Identifier: LGPL-3.0-or-later
# The Python module `ponyx` (docs/python.md): the native extension
# ponyx._ponyx (pybind11) and the Python package around it, laid out in
# <build>/python/ponyx so that PYTHONPATH=<build>/python imports it.

# Debian's interpreter first (its python3-numpy, -pytest, -matplotlib).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PONYX_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "the interpreter the module is built for")
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(PONYX_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/ponyx)
pybind11_add_module(ponyx_python MODULE NO_EXTRAS module.cpp)
set_target_properties(ponyx_python PROPERTIES
  OUTPUT_NAME _ponyx
  LIBRARY_OUTPUT_DIRECTORY ${PONYX_PYTHON_DIR})
target_include_directories(ponyx_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(ponyx_python PRIVATE ${PONYX_WARN_FLAGS})
target_link_libraries(ponyx_python PRIVATE ponyx::lab)

# The pure-Python files, copied next to the extension at every build.
set(PONYX_PYTHON_FILES ponyx/__init__.py ponyx/__init__.pyi ponyx/py.typed ponyx/plotting.py)
add_custom_target(ponyx_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PONYX_PYTHON_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${PONYX_PYTHON_FILES} ${PONYX_PYTHON_DIR}/
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} VERBATIM)

# Installed where the interpreter looks (Debian: lib/python3.X/dist-packages
# under /usr/local), relative to the install prefix.
if(NOT PONYX_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python_EXECUTABLE} -c
    "import sysconfig as s\nif s.get_default_scheme() == 'posix_local':\n  print(s.get_path('platlib', vars={'base': '/usr', 'platbase': '/usr'})[len('/usr/local/'):])\nelse:\n  print(s.get_path('platlib', 'posix_prefix', vars={'base': '/', 'platbase': '/'}).lstrip('/'))"
    OUTPUT_VARIABLE dir OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  set(PONYX_PYTHON_INSTALL_DIR ${dir} CACHE STRING "Where cmake --install puts the Python package, relative to the prefix")
endif()
# The installed extension finds libponyx relative to itself (any prefix).
file(RELATIVE_PATH to_lib /p/${PONYX_PYTHON_INSTALL_DIR}/ponyx /p/${CMAKE_INSTALL_LIBDIR})
set_target_properties(ponyx_python PROPERTIES INSTALL_RPATH "$ORIGIN/${to_lib}")
install(TARGETS ponyx_python LIBRARY DESTINATION ${PONYX_PYTHON_INSTALL_DIR}/ponyx)
install(FILES ${PONYX_PYTHON_FILES} DESTINATION ${PONYX_PYTHON_INSTALL_DIR}/ponyx)
