# Exact oracles shared with tools/ (compiled once). The GJK pair oracle and the exact
# convex predicates serve the geometry tests, the fuzzers and tools/; the heuristics'
# oracles (gravity and spaces) only the slow test_gravity_oracle, which pulls them into
# the build when it is built itself.
add_library(afpack_testlib STATIC support/gjk_oracle.cpp support/exact_convex.cpp)
option(AFPACK_BUILD_SLOW_TESTS "Build the test executables labelled slow" ON)
add_library(afpack_heuristic_oracles STATIC EXCLUDE_FROM_ALL support/gravity_oracle.cpp support/spaces_oracle.cpp)
# Every unit of tests/ but the fuzz targets is compiled with the same options
# (afpack_test_options), so all reuse afpack_testlib's precompiled headers.
function(afpack_test_options target)
  target_link_libraries(${target} PRIVATE GTest::gtest)
  target_compile_options(${target} PRIVATE ${AFPACK_WARNINGS} ${AFPACK_CGAL_HEAVY})
  target_compile_definitions(${target} PRIVATE AFPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(NOT target STREQUAL afpack_testlib)
    afpack_reuse_pch(${target} afpack_testlib)
  endif()
endfunction()
foreach(lib afpack_testlib afpack_heuristic_oracles)
  target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${lib} PUBLIC afpack_core)
  afpack_test_options(${lib})
endforeach()
target_link_libraries(afpack_heuristic_oracles PUBLIC afpack_testlib)
if(AFPACK_PCH)
  target_precompile_headers(afpack_testlib PRIVATE ${AFPACK_PCH_HEADERS} <gtest/gtest.h>)
endif()

include(GoogleTest)
# Everything ctest runs (tools/test builds only this target, not the hand-run tools/).
add_custom_target(afpack_tests)
if(TARGET afpack)
  add_dependencies(afpack_tests afpack)
endif()
# Test executables whose name is in AFPACK_SLOW_TESTS get the label "slow" (left out of
# the sanitized run). That run never executes them, so its build (tools/test configures it
# with AFPACK_BUILD_SLOW_TESTS=OFF) does not compile them either.
set(AFPACK_SLOW_TESTS test_completeness test_gravity_oracle)
function(afpack_test name)
  if(name IN_LIST AFPACK_SLOW_TESTS AND NOT AFPACK_BUILD_SLOW_TESTS)
    return()
  endif()
  add_executable(${name} ${ARGN})
  add_dependencies(afpack_tests ${name})
  target_link_libraries(${name} PRIVATE afpack_core afpack_testlib GTest::gtest_main)
  afpack_test_options(${name})
  if(name IN_LIST AFPACK_SLOW_TESTS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

afpack_test(test_core core/test_detmath.cpp core/test_distribution.cpp core/test_shape.cpp)
afpack_test(test_locus geometry/test_locus.cpp)
afpack_test(test_geometry geometry/test_contact.cpp geometry/test_placement.cpp geometry/test_gjk.cpp
            geometry/test_exact_convex.cpp)
afpack_test(test_scene scene/test_scene_errors.cpp scene/test_domain.cpp scene/test_simplify.cpp)
afpack_test(test_packing packing/test_verify.cpp packing/test_closed_form.cpp packing/test_room_behind.cpp
            packing/test_stamped_table.cpp)
afpack_test(test_hard_cases packing/test_hard_cases.cpp)
afpack_test(test_open_form packing/test_open_form.cpp)
afpack_test(test_completeness packing/test_completeness.cpp packing/test_fine_boundary.cpp)
afpack_test(test_gravity packing/test_gravity.cpp)
afpack_test(test_gravity_oracle packing/test_gravity_oracle.cpp)
if(TARGET test_gravity_oracle)
  target_link_libraries(test_gravity_oracle PRIVATE afpack_heuristic_oracles)
endif()
if(AFPACK_BUILD_SLOW_TESTS AND TARGET afpack)
  add_test(NAME cli.contract COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:afpack> ${PROJECT_SOURCE_DIR}/data)
endif()
afpack_test(test_mesh mesh/test_mesh.cpp)
afpack_test(test_mesh_io mesh/test_mesh_io.cpp io/test_lmgc90.cpp)
target_include_directories(test_mesh_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/mesh)
afpack_test(test_vem effects/test_vem.cpp)
afpack_test(test_stats stats/test_packing_stats.cpp)

# The CLI contract is slow too (seed sweeps are in test_completeness).
if(TEST cli.contract)
  set_tests_properties(cli.contract PROPERTIES LABELS slow)
endif()

# Fuzz targets (tests/fuzz): every build replays the seed corpus and the regression
# inputs (through a plain main(), or in the clang build (AFPACK_FUZZ) through the fuzzer
# with -runs=0), and the clang build also fuzzes each target for AFPACK_FUZZ_SECONDS
# (label fuzz).
set(AFPACK_FUZZ_SECONDS 60 CACHE STRING "Seconds per fuzz target in ctest")
foreach(t scene wkt verify geometry)
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${t})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${t})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${t})
  endif()
  if(AFPACK_FUZZ)
    # The fuzzer itself replays the inputs (-runs=0: each input once, then exit).
    # With the coverage instrumentation, as afpack_core, whose precompiled headers it
    # takes (clang refuses a PCH built without it).
    add_executable(fuzz_${t} fuzz/fuzz_${t}.cpp)
    add_dependencies(afpack_tests fuzz_${t})
    target_link_libraries(fuzz_${t} PRIVATE afpack_core afpack_testlib)
    target_compile_options(fuzz_${t} PRIVATE ${AFPACK_WARNINGS} ${AFPACK_CGAL_HEAVY} ${AFPACK_FUZZ_COVERAGE})
    afpack_reuse_pch(fuzz_${t} afpack_core)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz_corpus.${t} COMMAND fuzz_${t} -runs=0 ${inputs})
    add_test(NAME fuzz.${t} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh $<TARGET_FILE:fuzz_${t}>
             ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${t} ${AFPACK_FUZZ_SECONDS})
    set_tests_properties(fuzz.${t} PROPERTIES LABELS fuzz TIMEOUT 900)
  else()
    add_executable(replay_${t} fuzz/fuzz_${t}.cpp fuzz/replay_main.cpp)
    add_dependencies(afpack_tests replay_${t})
    target_link_libraries(replay_${t} PRIVATE afpack_core afpack_testlib)
    afpack_test_options(replay_${t})
    add_test(NAME fuzz_corpus.${t} COMMAND replay_${t} ${inputs})
  endif()
endforeach()
