# The Python module `droplab` (python/README.md): built into build/python/droplab, so that
# PYTHONPATH=build/python python3 -c "import droplab" works after scripts/setup.sh.
#
# Debian's Python: python3-numpy, python3-pytest, python3-matplotlib and python3-nbclient install
# their modules for /usr/bin/python3; a python3 found earlier on PATH (pyenv, a virtualenv) has
# none of them. -DPython_EXECUTABLE=... chooses another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(package_dir ${CMAKE_BINARY_DIR}/python/droplab)
pybind11_add_module(droplab_python module.cpp case_binding.cpp simulation.cpp filming.cpp
  simulation_binding.cpp png_binding.cpp
  reference_binding.cpp)
set_target_properties(droplab_python PROPERTIES OUTPUT_NAME _droplab
  LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_include_directories(droplab_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(droplab_python PRIVATE droplab_interactive droplab_case droplab_render
  droplab_video droplab_engine)

# The pure-Python part of the package, copied beside the compiled one.
foreach(file __init__.py reference.py)
  configure_file(droplab/${file} ${package_dir}/${file} COPYONLY)
endforeach()

if(DROPLAB_TESTS)
  add_test(NAME Python.Pytest COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
    ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.Pytest PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;DROPLAB_BIN=$<TARGET_FILE:droplab>")
endif()
