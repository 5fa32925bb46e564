# Exact oracles and pair generators shared with tools/ (CGAL-heavy: compiled once).
add_library(afpack_testlib STATIC support/gjk_oracle.cpp)
target_include_directories(afpack_testlib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(afpack_testlib PUBLIC afpack_core)
target_compile_options(afpack_testlib PRIVATE ${AFPACK_WARNINGS} ${AFPACK_CGAL_HEAVY})

include(GoogleTest)
function(afpack_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE afpack_core afpack_testlib GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${AFPACK_WARNINGS} ${AFPACK_CGAL_HEAVY})
  target_compile_definitions(${name} PRIVATE AFPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

afpack_test(test_core core/test_detmath.cpp core/test_distribution.cpp core/test_shape.cpp)
afpack_test(test_locus geometry/test_locus.cpp)
afpack_test(test_geometry geometry/test_contact.cpp geometry/test_placement.cpp geometry/test_gjk.cpp)
