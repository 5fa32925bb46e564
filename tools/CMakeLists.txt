# Hand-run benchmarks and harnesses; never part of ctest.
add_executable(gjk_crosscheck gjk_crosscheck.cpp)
target_link_libraries(gjk_crosscheck PRIVATE afpack_core afpack_testlib)
target_compile_options(gjk_crosscheck PRIVATE ${AFPACK_WARNINGS})
if(benchmark_FOUND)
  add_executable(bench_core bench_core.cpp)
  target_link_libraries(bench_core PRIVATE afpack_core afpack_testlib benchmark::benchmark)
  target_compile_options(bench_core PRIVATE ${AFPACK_WARNINGS} ${AFPACK_CGAL_HEAVY})
endif()
