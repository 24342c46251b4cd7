# Consumer of the INSTALLED package: find_package(cohesive) from CMAKE_PREFIX_PATH.
# Built and run by the ctest test consumer_find_package (after consumer_install).
cmake_minimum_required(VERSION 3.16...3.28)
project(cohesive_consumer_find_package LANGUAGES CXX)

find_package(cohesive 0.1 REQUIRED)

# The package found must be the one just installed, with its headers under that prefix (not
# the source tree): the program below then includes only the installed headers.
if(COHESIVE_EXPECTED_PREFIX)
  get_filename_component(expected "${COHESIVE_EXPECTED_PREFIX}" REALPATH)
  get_filename_component(found "${cohesive_DIR}" REALPATH)
  string(FIND "${found}" "${expected}/" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "cohesive found in ${found}, not under ${expected}")
  endif()
  get_target_property(includes cohesive::cohesive INTERFACE_INCLUDE_DIRECTORIES)
  foreach(dir IN LISTS includes)
    get_filename_component(dir "${dir}" REALPATH)
    string(FIND "${dir}" "${expected}/" at)
    if(NOT at EQUAL 0 AND NOT dir MATCHES "eigen3")
      message(FATAL_ERROR "cohesive::cohesive includes ${dir}, outside the install prefix")
    endif()
  endforeach()
endif()
message(STATUS "cohesive ${cohesive_VERSION} from ${cohesive_DIR}")

add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE cohesive::cohesive)
# cohesive::collision exists where the package was built with GSL and GSL is found here.
if(TARGET cohesive::collision)
  message(STATUS "cohesive::collision is available")
  target_link_libraries(consumer PRIVATE cohesive::collision)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(consumer PRIVATE
    -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Werror)
endif()
