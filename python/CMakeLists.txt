# The Python module `oasis` (pybind11): thin bindings of the backend, the snapshot, the planner
# and the survey simulator (src/bindings.h). Built into build/python/ (PYTHONPATH=build/python)
# and installed into lib/python3/dist-packages.
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "OASIS_BUILD_PYTHON needs pybind11 for a Python 3 with NumPy (Debian: pybind11-dev "
                      "python3-dev python3-numpy)")
endif()
file(GLOB OASIS_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
pybind11_add_module(oasis_python NO_EXTRAS ${OASIS_PYTHON_SOURCES})
# Installed where that Python looks under the prefix (Debian: lib/python3.11/dist-packages, on
# sys.path for the prefix /usr/local), finding oasis' libraries relative to itself.
if(NOT DEFINED OASIS_PYTHON_INSTALL_DIR)
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c
      "import sysconfig; print('dist-packages' if 'dist-packages' in sysconfig.get_path('platlib') else 'site-packages')"
    OUTPUT_VARIABLE packages OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed)
  if(failed OR NOT packages)
    set(packages site-packages)
  endif()
  set(OASIS_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${packages}"
    CACHE STRING "Where the module oasis is installed, under the prefix")
endif()
file(RELATIVE_PATH to_libraries "/${OASIS_PYTHON_INSTALL_DIR}" "/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(oasis_python PROPERTIES
  OUTPUT_NAME oasis
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
  INSTALL_RPATH "$ORIGIN/${to_libraries}")
target_link_libraries(oasis_python PRIVATE oasis::core oasis::plugins oasis::survey oasis::support)
target_compile_options(oasis_python PRIVATE -Wall -Wextra)
install(TARGETS oasis_python LIBRARY DESTINATION ${OASIS_PYTHON_INSTALL_DIR})
