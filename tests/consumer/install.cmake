# consumer_install: a fresh install of the build tree BINARY_DIR into PREFIX.
# The prefix is emptied first, so that a file left by an earlier install cannot hide a missing
# install rule.
if(NOT PREFIX OR NOT BINARY_DIR)
  message(FATAL_ERROR "usage: cmake -DPREFIX=... -DBINARY_DIR=... -P install.cmake")
endif()
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BINARY_DIR}" --prefix "${PREFIX}"
                RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${result})")
endif()
foreach(file include/cohesive/jkr_hooke.hpp include/cohesive/dmt_hertz.hpp
             include/cohesive/dmt_hooke_hysteretic.hpp share/cohesive/cmake/cohesive-config.cmake
             share/cohesive/cmake/cohesive-config-version.cmake
             share/cohesive/cmake/cohesive-targets.cmake)
  if(NOT EXISTS "${PREFIX}/${file}")
    message(FATAL_ERROR "not installed: ${file}")
  endif()
endforeach()
message(STATUS "cohesive installed into ${PREFIX}")
