# The Python module `softgfx` for Debian's /usr/bin/python3 (docs/python.md): built into
# build/python/softgfx when that interpreter's headers (python3-dev), pybind11 (pybind11-dev) and
# numpy (python3-numpy) are present, else skipped with a message.  FindPython (not FindPython3,
# whose cache the include-rule tests use) is pointed at SOFTGFX_PYTHON.
set(SOFTGFX_PYTHON "/usr/bin/python3" CACHE FILEPATH "The Python interpreter the module is built for")
if(SOFTGFX_SANITIZE OR SOFTGFX_FUZZ)
  # An instrumented module would need the sanitizer runtime preloaded into the interpreter.
  message(STATUS "softgfx: no Python module in a sanitizer or fuzzing build")
  return()
endif()
if(NOT SKBUILD AND NOT EXISTS "${SOFTGFX_PYTHON}")
  message(STATUS "softgfx: no Python module (no interpreter ${SOFTGFX_PYTHON}; scripts/bootstrap installs it)")
  return()
endif()
if(SKBUILD)
  set(SOFTGFX_PYTHON "${Python_EXECUTABLE}")  # pip install .: the interpreter pip runs
else()
  set(Python_EXECUTABLE "${SOFTGFX_PYTHON}" CACHE FILEPATH "" FORCE)
endif()
find_package(Python COMPONENTS Interpreter Development.Module NumPy)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT Python_Development.Module_FOUND OR NOT Python_NumPy_FOUND OR NOT pybind11_FOUND)
  message(STATUS "softgfx: no Python module (needs python3-dev, pybind11-dev and python3-numpy for "
                 "${SOFTGFX_PYTHON}; scripts/bootstrap installs them)")
  return()
endif()
message(STATUS "softgfx: Python module for ${Python_EXECUTABLE} (${Python_VERSION}) in ${CMAKE_BINARY_DIR}/python")

# The module links the library and the commands as compiled for the tool (position-independent
# executable code, Debian's default), so the tool's code and speed stay as they are and nothing
# is compiled twice: the module exports only its entry point (module.map) and -Bsymbolic binds
# its references to its own definitions, and libstdc++ is linked in (its archive is position
# independent), so that no reference of that code reaches another shared object's data (any that
# did would fail to link, never silently); the one such datum, glibc's __libc_single_threaded, the
# module defines itself (softgfx_module.cpp).  (With POSITION_INDEPENDENT_CODE on softgfx and
# softgfx_cmd none of this would be needed, at the price of compiling them for a shared object.)
set(SOFTGFX_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/softgfx)
pybind11_add_module(softgfx_python MODULE NO_EXTRAS softgfx_module.cpp)  # (no LTO: the library is not)
set_target_properties(softgfx_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${SOFTGFX_PYTHON_DIR})
target_link_libraries(softgfx_python PRIVATE softgfx_cmd softgfx_no_mpi softgfx_options)  # (no --distribute from Python)
target_link_options(softgfx_python PRIVATE -Wl,-Bsymbolic -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/module.map
                    -static-libstdc++ -static-libgcc)
set_target_properties(softgfx_python PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/module.map)
# pybind11 itself is not -Wshadow / -Wold-style-cast clean: its headers are system headers here.
target_include_directories(softgfx_python SYSTEM PRIVATE ${pybind11_INCLUDE_DIRS} ${Python_INCLUDE_DIRS})

# The pure-Python half, copied beside the native one (configure_file reruns on changes).
file(GLOB SOFTGFX_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/softgfx/*.py)
foreach(py IN LISTS SOFTGFX_PY_SOURCES)
  get_filename_component(name ${py} NAME)
  configure_file(${py} ${SOFTGFX_PYTHON_DIR}/${name} COPYONLY)
endforeach()

# Installed where that interpreter looks for a prefix's packages: lib/python3.X/site-packages, or
# dist-packages on Debian (on its sys.path for the prefixes /usr/local and /usr).
execute_process(COMMAND ${Python_EXECUTABLE} -c [=[
import sys, sysconfig
p = sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '', 'base': ''}).lstrip('/')
print(p.replace('site-packages', 'dist-packages') if any(s.endswith('dist-packages') for s in sys.path) else p)
]=] OUTPUT_VARIABLE SOFTGFX_PYTHON_PLATLIB OUTPUT_STRIP_TRAILING_WHITESPACE)
set(SOFTGFX_PYTHON_INSTALL_DIR "${SOFTGFX_PYTHON_PLATLIB}" CACHE STRING
    "Where cmake --install puts the Python package softgfx, relative to the prefix")
if(SKBUILD)
  set(SOFTGFX_PYTHON_INSTALL_DIR ".")  # the wheel's root
endif()
install(TARGETS softgfx_python LIBRARY DESTINATION ${SOFTGFX_PYTHON_INSTALL_DIR}/softgfx COMPONENT python)
install(FILES ${SOFTGFX_PY_SOURCES} DESTINATION ${SOFTGFX_PYTHON_INSTALL_DIR}/softgfx COMPONENT python)

if(SOFTGFX_BUILD_TESTS)
  add_test(NAME python_module
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_module PROPERTIES TIMEOUT 120
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;SOFTGFX_BINARY=$<TARGET_FILE:softgfx_cli>;SOFTGFX_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
