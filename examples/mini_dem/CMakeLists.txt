# mini_dem: a small DEM host built on cohesive's contacts (docs/embedding.md).
add_executable(mini_dem main.cpp)
target_link_libraries(mini_dem PRIVATE cohesive::cohesive cohesive_warnings)

if(COHESIVE_BUILD_TESTS)
  # The quick run (seconds): a 2D cohesive incline; its exit status checks the vertical
  # balance of the coarse-grained stress against the weight of the grains (incline.hpp).
  set(out ${CMAKE_CURRENT_BINARY_DIR}/smoke)
  file(MAKE_DIRECTORY ${out})
  add_test(NAME smoke_example_mini_dem COMMAND mini_dem --quick --check ${out})
  set_tests_properties(smoke_example_mini_dem PROPERTIES TIMEOUT 60)
endif()
