# The Python module `oasis` (pybind11): thin bindings of the backend, the snapshot, the planner
# and the survey simulator (src/bindings.h). Built into build/python/ (PYTHONPATH=build/python)
# and installed into lib/python3/dist-packages.
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "OASIS_BUILD_PYTHON needs pybind11 for a Python 3 with NumPy (Debian: pybind11-dev "
                      "python3-dev python3-numpy)")
endif()
file(GLOB OASIS_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
pybind11_add_module(oasis_python NO_EXTRAS ${OASIS_PYTHON_SOURCES})
set_target_properties(oasis_python PROPERTIES
  OUTPUT_NAME oasis
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
  INSTALL_RPATH "$ORIGIN/../..")
target_link_libraries(oasis_python PRIVATE oasis::core oasis::plugins oasis::survey)
target_compile_options(oasis_python PRIVATE -Wall -Wextra)
install(TARGETS oasis_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
