# The Python module homotopath (pybind11, numpy): built in-tree into
# ${CMAKE_CURRENT_BINARY_DIR}/homotopath (PYTHONPATH=<build>/python), or by
# `pip install --no-build-isolation .` through setup.py, which runs this file.
#
# The interpreter: Python3_EXECUTABLE when given; otherwise the first of `python3` on
# PATH and /usr/bin/python3 that imports numpy and pybind11 (a pyenv or other python3
# first on PATH often has neither; Debian's python3-numpy and python3-pybind11 are for
# /usr/bin/python3).
if(NOT DEFINED Python3_EXECUTABLE)
  find_program(HOMOTOPATH_PATH_PYTHON3 python3)
  foreach(candidate ${HOMOTOPATH_PATH_PYTHON3} /usr/bin/python3)
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy, pybind11"
                      RESULT_VARIABLE import_status OUTPUT_QUIET ERROR_QUIET)
      if(import_status EQUAL 0)
        set(Python3_EXECUTABLE "${candidate}" CACHE FILEPATH "Python for the homotopath module")
        break()
      endif()
    endif()
  endforeach()
endif()

find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
set(homotopath_python_found OFF)
if(Python3_FOUND AND Python3_NumPy_FOUND)
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import pybind11; print(pybind11.get_cmake_dir())"
                  OUTPUT_VARIABLE pybind11_hint OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  find_package(pybind11 2.6 CONFIG QUIET HINTS "${pybind11_hint}")
  if(pybind11_FOUND)
    set(homotopath_python_found ON)
  endif()
endif()

# Off by default in sanitizer and fuzzing builds: an instrumented module only loads into
# a python3 started with the sanitizer's runtime preloaded.
set(homotopath_python_default ${homotopath_python_found})
if(HOMOTOPATH_SANITIZE OR HOMOTOPATH_BUILD_FUZZ)
  set(homotopath_python_default OFF)
endif()
option(HOMOTOPATH_BUILD_PYTHON "Build the Python module (needs pybind11 and numpy)"
       ${homotopath_python_default})
if(NOT HOMOTOPATH_BUILD_PYTHON)
  return()
endif()
if(NOT homotopath_python_found)
  message(FATAL_ERROR "HOMOTOPATH_BUILD_PYTHON: needs Python 3 with numpy and pybind11 (Debian: "
                      "python3-dev python3-numpy pybind11-dev python3-pybind11); found "
                      "Python3_EXECUTABLE=${Python3_EXECUTABLE}")
endif()
message(STATUS "homotopath Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), "
               "pybind11 ${pybind11_VERSION}")

find_package(nlohmann_json 3 REQUIRED)
# NO_EXTRAS: no link-time optimisation, so that the module runs the very objects of
# libhomotopath that the CLI runs (the tests compare their paths bit for bit).
pybind11_add_module(homotopath_python NO_EXTRAS src/module.cpp)
set_target_properties(homotopath_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/homotopath)
target_link_libraries(homotopath_python PRIVATE homotopath::homotopath homotopath::io
                      nlohmann_json::nlohmann_json homotopath_warnings)
target_compile_definitions(homotopath_python PRIVATE HOMOTOPATH_VERSION="${PROJECT_VERSION}")

# The package's Python files next to the module, so that <build>/python is importable.
set(package_files __init__.py __init__.pyi plot.py py.typed)
set(copied_files)
foreach(file ${package_files})
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/homotopath/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/homotopath/${file}
            ${CMAKE_CURRENT_BINARY_DIR}/homotopath/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/homotopath/${file})
  list(APPEND copied_files ${CMAKE_CURRENT_BINARY_DIR}/homotopath/${file})
endforeach()
add_custom_target(homotopath_python_files ALL DEPENDS ${copied_files})
add_dependencies(homotopath_python homotopath_python_files)

if(HOMOTOPATH_BUILD_TESTS)
  # ctest -L python: pytest on the built package, one test per file, and each example.
  set(python_env "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" "PYTHONDONTWRITEBYTECODE=1"
                 "MPLBACKEND=Agg" "HOMOTOPATH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(TARGET homotopath_cli)
    list(APPEND python_env "HOMOTOPATH_CLI=$<TARGET_FILE:homotopath_cli>")
  endif()
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file ${python_tests})
    get_filename_component(name ${test_file} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python.${name} PROPERTIES LABELS python ENVIRONMENT "${python_env}"
                         TIMEOUT 300)
  endforeach()
  file(GLOB python_examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/python/*.py)
  foreach(example ${python_examples})
    get_filename_component(name ${example} NAME_WE)
    add_test(NAME python.example.${name} COMMAND ${Python3_EXECUTABLE} ${example})
    set_tests_properties(python.example.${name} PROPERTIES LABELS python
                         ENVIRONMENT "${python_env}" TIMEOUT 120)
  endforeach()
endif()
