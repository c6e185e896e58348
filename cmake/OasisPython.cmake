# The Python interpreters oasis uses: one that imports matplotlib for scripts/draw_pictures.py
# (OASIS_PICTURE_PYTHON) and one with NumPy that the bindings are built for (Python3_EXECUTABLE,
# chosen before pybind11 looks). Each is the first of: the Python3 CMake finds, then Debian's
# /usr/bin/python3 (a pyenv or virtualenv python3 first on PATH often lacks Debian's packages).

# `out`: the first candidate interpreter that imports every module of `modules` (a list), or "".
function(oasis_python_with out modules)
  find_package(Python3 COMPONENTS Interpreter QUIET)
  string(REPLACE ";" ", " imports "${modules}")
  foreach(candidate IN ITEMS "${Python3_EXECUTABLE}" /usr/bin/python3)
    if(candidate AND EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import ${imports}" RESULT_VARIABLE failed OUTPUT_QUIET ERROR_QUIET)
      if(NOT failed)
        set(${out} "${candidate}" PARENT_SCOPE)
        return()
      endif()
    endif()
  endforeach()
  set(${out} "" PARENT_SCOPE)
endfunction()

function(oasis_find_picture_python)
  if(DEFINED CACHE{OASIS_PICTURE_PYTHON})
    return()
  endif()
  oasis_python_with(chosen "matplotlib;numpy")
  if(chosen)
    message(STATUS "oasis: pictures drawn with ${chosen} (matplotlib)")
  else()
    message(STATUS "oasis: no Python 3 with matplotlib (Debian: python3-matplotlib); the picture test is skipped")
  endif()
  set(OASIS_PICTURE_PYTHON "${chosen}" CACHE FILEPATH "Python 3 with matplotlib, for scripts/draw_pictures.py")
endfunction()

# pybind11 (Debian: pybind11-dev, python3-dev) for a Python 3 that imports NumPy: sets
# pybind11_FOUND, left false (the module is not built) when no such Python is found.
macro(oasis_find_pybind11)
  if(NOT DEFINED Python3_EXECUTABLE)
    oasis_python_with(oasis_numpy_python "numpy")
    if(oasis_numpy_python)
      set(Python3_EXECUTABLE "${oasis_numpy_python}" CACHE FILEPATH "Python 3 the bindings are built for")
    endif()
  endif()
  set(pybind11_FOUND FALSE)
  if(DEFINED Python3_EXECUTABLE)
    execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy" RESULT_VARIABLE oasis_no_numpy
      OUTPUT_QUIET ERROR_QUIET)
    if(NOT oasis_no_numpy)
      find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
      if(Python3_FOUND)
        set(PYBIND11_FINDPYTHON ON)
        find_package(pybind11 CONFIG QUIET)
      endif()
    endif()
  endif()
  if(NOT pybind11_FOUND)
    message(STATUS "oasis: no pybind11 for a Python 3 with NumPy (Debian: pybind11-dev python3-dev python3-numpy); "
                   "the Python module is not built")
  endif()
endmacro()
