# paper_study: the effective-adhesion study of docs/paper.md (2D incline flows in the mini_dem
# host), and the CTest of its quick mode, which checks the plumbing only.
add_executable(paper_study paper_study.cpp)
target_include_directories(paper_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../mini_dem)
target_link_libraries(paper_study PRIVATE cohesive::cohesive cohesive_warnings)

if(COHESIVE_BUILD_TESTS)
  # The quick mode (seconds): six short runs of a small scene, then the whole analysis; the exit
  # status checks that every output exists and parses and every run has a steady-state verdict.
  set(out ${CMAKE_CURRENT_BINARY_DIR}/smoke)
  file(MAKE_DIRECTORY ${out})
  add_test(NAME smoke_example_paper_study COMMAND paper_study --quick --check ${out})
  set_tests_properties(smoke_example_paper_study PROPERTIES TIMEOUT 120)
endif()
