# Consumer of the SOURCE TREE through add_subdirectory(<cohesive> <binary dir>).
# Built and run by the ctest test consumer_add_subdirectory.
cmake_minimum_required(VERSION 3.16...3.28)
project(cohesive_consumer_add_subdirectory LANGUAGES CXX)

if(NOT COHESIVE_SOURCE_DIR)
  message(FATAL_ERROR "pass -DCOHESIVE_SOURCE_DIR=<the cohesive source tree>")
endif()
add_subdirectory(${COHESIVE_SOURCE_DIR} cohesive-build)

# Not the top-level project there: its tests, examples, benchmarks and install rules are off.
foreach(option COHESIVE_BUILD_TESTS COHESIVE_BUILD_EXAMPLES COHESIVE_BUILD_BENCHMARKS
               COHESIVE_INSTALL)
  if(${option})
    message(FATAL_ERROR "${option} is on in a subproject build")
  endif()
endforeach()
if(TARGET scalar_laws_without_eigen OR TARGET cohesive_warnings)
  message(FATAL_ERROR "cohesive's own test targets leak into a subproject build")
endif()

add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE cohesive::cohesive)
if(TARGET cohesive::collision)
  target_link_libraries(consumer PRIVATE cohesive::collision)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(consumer PRIVATE
    -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Werror)
endif()
