# The Python module `radreg` (docs/python.md): radreg/_radreg, the compiled part (pybind11),
# beside the Python files of python/radreg/. It is laid out in <build>/python/radreg, so that
# PYTHONPATH=<build>/python imports it from the build tree, and installed into the
# interpreter's own site-packages folder under the prefix.
#
# The interpreter: -DPython3_EXECUTABLE=...; otherwise the first of `python3` on PATH and
# /usr/bin/python3 that has numpy (a PATH may lead to a bare interpreter of a version manager
# first, without the system's packages).
if(NOT DEFINED Python3_EXECUTABLE)
  find_program(_radreg_path_python python3 NO_CACHE)
  foreach(_py IN ITEMS ${_radreg_path_python} /usr/bin/python3)
    if(EXISTS ${_py})
      execute_process(COMMAND ${_py} -c "import numpy" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
      if(_rc EQUAL 0)
        set(Python3_EXECUTABLE ${_py} CACHE FILEPATH "The Python interpreter of the radreg module")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
set(_numpy_rc 1)
if(Python3_FOUND)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE _numpy_rc
                  OUTPUT_QUIET ERROR_QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND OR NOT _numpy_rc EQUAL 0)
  message(STATUS "radreg: no Python module (it needs pybind11-dev, python3-dev and python3-numpy)")
  set(RADREG_HAVE_PYTHON OFF PARENT_SCOPE)
  return()
endif()
set(RADREG_HAVE_PYTHON ON PARENT_SCOPE)
set(RADREG_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)

# Where the interpreter looks under a prefix: Debian's python3 takes /usr/local/lib/python3.X/
# dist-packages (its posix_local scheme), others <prefix>/lib/python3.X/site-packages.
if(NOT DEFINED RADREG_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
            "import os, sysconfig; s = sysconfig.get_default_scheme(); p = sysconfig.get_path('platlib', s, {'base': '/', 'platbase': '/'}); print(os.path.relpath(p, '/local' if s == 'posix_local' else '/'))"
    OUTPUT_VARIABLE _site OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(RADREG_PYTHON_INSTALL_DIR ${_site} CACHE STRING
      "Where the radreg Python package is installed, under the prefix")
endif()

set(_pkg ${PROJECT_BINARY_DIR}/python/radreg)
pybind11_add_module(radreg_python MODULE NO_EXTRAS src/module.cpp src/tables.cpp src/registration.cpp
                                         src/simulation.cpp)
set_target_properties(radreg_python PROPERTIES OUTPUT_NAME _radreg LIBRARY_OUTPUT_DIRECTORY ${_pkg})
target_link_libraries(radreg_python PRIVATE radreg::report radreg::sim radreg::pipeline)
target_compile_definitions(radreg_python PRIVATE RADREG_VERSION="${PROJECT_VERSION}")
radreg_warnings(radreg_python)
# The Python files beside the module, copied at configure time (an edit reconfigures).
foreach(_f __init__.py __init__.pyi py.typed)
  configure_file(radreg/${_f} ${_pkg}/${_f} COPYONLY)
endforeach()
# A shared build's module finds radreg's libraries in the prefix's library folder.
if(BUILD_SHARED_LIBS)
  file(RELATIVE_PATH _to_lib /${RADREG_PYTHON_INSTALL_DIR}/radreg /${CMAKE_INSTALL_LIBDIR})
  set_target_properties(radreg_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_to_lib}")
endif()
install(TARGETS radreg_python LIBRARY DESTINATION ${RADREG_PYTHON_INSTALL_DIR}/radreg)
install(FILES radreg/__init__.py radreg/__init__.pyi radreg/py.typed
        DESTINATION ${RADREG_PYTHON_INSTALL_DIR}/radreg)
