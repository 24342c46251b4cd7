# Consumer of the SOURCE TREE through FetchContent, declared as a project that pins cohesive
# would declare it. The test replaces the download by the local tree with FetchContent's own
# override, -DFETCHCONTENT_SOURCE_DIR_COHESIVE=<tree>, so it needs no network (the URL below is
# never contacted). Built and run by the ctest test consumer_fetch_content.
cmake_minimum_required(VERSION 3.16...3.28)
project(cohesive_consumer_fetch_content LANGUAGES CXX)

if(NOT FETCHCONTENT_SOURCE_DIR_COHESIVE)
  message(FATAL_ERROR "pass -DFETCHCONTENT_SOURCE_DIR_COHESIVE=<the cohesive source tree>")
endif()
include(FetchContent)
FetchContent_Declare(cohesive
  GIT_REPOSITORY https://example.invalid/cohesive.git
  GIT_TAG        v0.1.0)
FetchContent_MakeAvailable(cohesive)

if(COHESIVE_BUILD_TESTS OR COHESIVE_INSTALL OR TARGET scalar_laws_without_eigen)
  message(FATAL_ERROR "cohesive's tests or install rules are on in a FetchContent build")
endif()

add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE cohesive::cohesive)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(consumer PRIVATE
    -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Werror)
endif()
