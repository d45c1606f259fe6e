# The Python module `bhydro` (issue 16): pybind11 bindings over the library (python/src/*.cpp)
# and a small pure-Python layer (python/bhydro/__init__.py: dicts, xarray, structured arrays).
# Build tree: ${PROJECT_BINARY_DIR}/python/bhydro (PYTHONPATH=${PROJECT_BINARY_DIR}/python).
# Install: the interpreter's site-packages under the install prefix (BHYDRO_PYTHON_INSTALL_DIR).

# The interpreter: the first of `python3` on PATH and /usr/bin/python3 that imports numpy
# (a pyenv or venv python3 first on PATH may lack Debian's python3-numpy).
if(NOT DEFINED Python3_EXECUTABLE)
  find_program(BHYDRO_PATH_PYTHON3 NAMES python3)
  foreach(candidate ${BHYDRO_PATH_PYTHON3} /usr/bin/python3)
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE has_numpy OUTPUT_QUIET ERROR_QUIET)
      if(has_numpy EQUAL 0)
        set(Python3_EXECUTABLE "${candidate}" CACHE FILEPATH "Python interpreter of the bhydro module")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 CONFIG)
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
  message(STATUS "bhydro Python module: not built (needs python3-dev, python3-numpy and pybind11-dev)")
  return()
endif()
message(STATUS "bhydro Python module: ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, numpy ${Python3_NumPy_VERSION})")

set(BHYDRO_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/bhydro)
file(GLOB BHYDRO_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation (pybind11's -flto link takes minutes on a loaded machine
# and the bindings only forward to libbhydro) and no strip; visibility stays hidden.
pybind11_add_module(bhydro_python MODULE NO_EXTRAS ${BHYDRO_PYTHON_SOURCES})
target_link_libraries(bhydro_python PRIVATE bhydro nlohmann_json::nlohmann_json)
if(TARGET bhydro_render)
  target_link_libraries(bhydro_python PRIVATE bhydro_render_capture)
  target_compile_definitions(bhydro_python PRIVATE BHYDRO_HAVE_RENDER=1)
endif()
target_compile_options(bhydro_python PRIVATE -Wall -Wextra)
set_target_properties(bhydro_python PROPERTIES OUTPUT_NAME _bhydro LIBRARY_OUTPUT_DIRECTORY ${BHYDRO_PYTHON_PACKAGE_DIR})

# The pure-Python part, copied next to the extension (re-copied when it changes).
file(GLOB BHYDRO_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bhydro/*.py)
foreach(py ${BHYDRO_PYTHON_FILES})
  get_filename_component(py_name ${py} NAME)
  configure_file(${py} ${BHYDRO_PYTHON_PACKAGE_DIR}/${py_name} COPYONLY)
endforeach()

# Where `cmake --install` puts the package, relative to the prefix: the interpreter's own
# site-packages layout (Debian: lib/python3.X/dist-packages under /usr/local).
execute_process(COMMAND "${Python3_EXECUTABLE}" -c
  "import os, sys, sysconfig; s = sysconfig.get_default_scheme(); base = sys.prefix + ('/local' if s == 'posix_local' else ''); print(os.path.relpath(sysconfig.get_path('platlib', s), base))"
  OUTPUT_VARIABLE BHYDRO_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(BHYDRO_PYTHON_INSTALL_DIR "${BHYDRO_PYTHON_SITE}" CACHE STRING "Install folder of the bhydro Python package, relative to the prefix")
# The extension finds libbhydro*.so in the prefix's library folder, wherever the prefix is.
file(RELATIVE_PATH BHYDRO_PYTHON_TO_LIB /prefix/${BHYDRO_PYTHON_INSTALL_DIR}/bhydro /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(bhydro_python PROPERTIES INSTALL_RPATH "$ORIGIN/${BHYDRO_PYTHON_TO_LIB}")
install(TARGETS bhydro_python LIBRARY DESTINATION ${BHYDRO_PYTHON_INSTALL_DIR}/bhydro)
install(FILES ${BHYDRO_PYTHON_FILES} DESTINATION ${BHYDRO_PYTHON_INSTALL_DIR}/bhydro)
if(TARGET bhydro_render)
  install(TARGETS bhydro_render bhydro_render_capture LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()

# pytest (python/tests) against the built `bhydro` program; skipped (77) without pytest.
if(BHYDRO_BUILD_TESTS)
  add_test(NAME PythonModule COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_pytest.py
           ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(PythonModule PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;BHYDRO_CLI=$<TARGET_FILE:bhydro_cli>;BHYDRO_SOURCE_DIR=${PROJECT_SOURCE_DIR};BHYDRO_BUILD_DIR=${PROJECT_BINARY_DIR};BHYDRO_CMAKE=${CMAKE_COMMAND};BHYDRO_PYTHON_INSTALL_DIR=${BHYDRO_PYTHON_INSTALL_DIR}")
endif()
