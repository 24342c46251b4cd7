# The LAMMPS yardstick (docs/lammps.md "Speed"): yardstick_driver times the library's kernels on
# the contact set of yardstick.in; run_yardstick.sh runs both and prints the ratios.
add_executable(yardstick_driver yardstick_driver.cpp)
target_link_libraries(yardstick_driver PRIVATE cohesive::cohesive cohesive_warnings)
target_compile_options(yardstick_driver PRIVATE $<$<CONFIG:Release>:-O3>)
if(COHESIVE_NATIVE)
  target_compile_options(yardstick_driver PRIVATE -march=native)
endif()

# Smoke test: a 6^3 lattice dumped by Debian's lmp, two passes of every kernel.
find_program(COHESIVE_LMP lmp)
if(COHESIVE_BUILD_TESTS AND COHESIVE_LMP)
  add_test(NAME smoke_yardstick_driver
           COMMAND bash -c "cd '${CMAKE_CURRENT_BINARY_DIR}' && '${COHESIVE_LMP}' -in '${CMAKE_CURRENT_SOURCE_DIR}/yardstick.in' -var n 6 -var dump 1 -log none -screen none && '$<TARGET_FILE:yardstick_driver>' yardstick.dump 2 1")
endif()
