# The Python bindings (docs/python.md): the extension cohesive._cohesive, the pure-Python
# package around it (the calculator cohesive.calc), the `cohesive-calc` command, and their tests.
#
# In the build tree the package is ${CMAKE_CURRENT_BINARY_DIR}/cohesive (PYTHONPATH=that
# directory's parent) and the command ${CMAKE_CURRENT_BINARY_DIR}/cohesive-calc.
if(NOT TARGET cohesive::collision OR NOT COHESIVE_WITH_EIGEN)
  message(FATAL_ERROR "cohesive: COHESIVE_BUILD_PYTHON needs GSL and Eigen (Debian: libgsl-dev, "
                      "libeigen3-dev)")
endif()

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/cohesive)
# NO_EXTRAS: no link-time optimisation or stripping, which cost build time and change nothing
# of the kernels' code.
pybind11_add_module(cohesive_python MODULE NO_EXTRAS
  src/module.cpp src/laws.cpp src/adhesive.cpp src/analysis.cpp src/common.cpp)
target_link_libraries(cohesive_python PRIVATE cohesive::collision)
if(TARGET cohesive_warnings)
  target_link_libraries(cohesive_python PRIVATE cohesive_warnings)
endif()
set_target_properties(cohesive_python PROPERTIES
  OUTPUT_NAME _cohesive
  LIBRARY_OUTPUT_DIRECTORY ${package_dir}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

set(COHESIVE_PYTHON_SOURCES __init__.py calc.py)
foreach(file IN LISTS COHESIVE_PYTHON_SOURCES)
  configure_file(cohesive/${file} ${package_dir}/${file} COPYONLY)
endforeach()

# The command: the interpreter the module was built for, and the package's directory relative
# to the script (so that an installed tree can be moved as a whole).
set(COHESIVE_CALC_MODULE_DIR ".")
configure_file(cohesive-calc.in ${CMAKE_CURRENT_BINARY_DIR}/cohesive-calc @ONLY)
file(CHMOD ${CMAKE_CURRENT_BINARY_DIR}/cohesive-calc PERMISSIONS OWNER_READ OWNER_WRITE
     OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

if(COHESIVE_INSTALL)
  set(COHESIVE_PYTHON_INSTALL_DIR
      "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
      CACHE STRING "Where `cmake --install` puts the Python package cohesive (relative to the prefix)")
  install(TARGETS cohesive_python LIBRARY DESTINATION ${COHESIVE_PYTHON_INSTALL_DIR}/cohesive)
  foreach(file IN LISTS COHESIVE_PYTHON_SOURCES)
    install(FILES cohesive/${file} DESTINATION ${COHESIVE_PYTHON_INSTALL_DIR}/cohesive)
  endforeach()
  file(RELATIVE_PATH COHESIVE_CALC_MODULE_DIR /prefix/${CMAKE_INSTALL_BINDIR}
       /prefix/${COHESIVE_PYTHON_INSTALL_DIR})
  configure_file(cohesive-calc.in ${CMAKE_CURRENT_BINARY_DIR}/install/cohesive-calc @ONLY)
  install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/install/cohesive-calc
          DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(COHESIVE_BUILD_TESTS)
  # The reference values: the C++ API itself, printed as JSON, for pytest to compare with.
  add_executable(cohesive_python_reference tests/reference.cpp)
  target_link_libraries(cohesive_python_reference PRIVATE cohesive::collision)
  if(TARGET cohesive_warnings)
    target_link_libraries(cohesive_python_reference PRIVATE cohesive_warnings)
  endif()
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, pytest"
                  RESULT_VARIABLE python_test_modules OUTPUT_QUIET ERROR_QUIET)
  if(NOT python_test_modules EQUAL 0)
    message(STATUS "cohesive: ${Python3_EXECUTABLE} lacks numpy or pytest (Debian: python3-numpy, "
                   "python3-pytest); the Python tests are skipped")
  else()
    set(python_env
      "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}"
      "COHESIVE_REFERENCE=$<TARGET_FILE:cohesive_python_reference>"
      "COHESIVE_CALC=${CMAKE_CURRENT_BINARY_DIR}/cohesive-calc"
      "COHESIVE_EXAMPLE=${PROJECT_SOURCE_DIR}/examples/python/glass_beads.py"
      "MPLBACKEND=Agg"
      "PYTHONDONTWRITEBYTECODE=1")
    foreach(name bindings arrays calculator)
      add_test(NAME python_${name}
               COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                       ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${name}.py)
      set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${python_env}")
    endforeach()
  endif()
endif()
