cmake_minimum_required(VERSION 3.16)
project(afpack CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# CGAL's precondition checks stay on in every build: with -DNDEBUG CGAL turns
# violated preconditions into hangs or wrong answers (CGAL-NOTES). We keep our own
# asserts on as well; they are cheap.
set(CMAKE_CXX_FLAGS_RELEASE "-O2")

find_package(CGAL REQUIRED)
find_package(GTest REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_library(MUPARSER_LIB muparser REQUIRED)
find_path(MUPARSER_INCLUDE muParser.h REQUIRED)
# CHOLMOD (libsuitesparse-dev) for the VEM solve, through Eigen's CholmodSupport.
find_library(CHOLMOD_LIB cholmod)
find_path(CHOLMOD_INCLUDE cholmod.h PATH_SUFFIXES suitesparse)
find_package(benchmark QUIET)

# The sanitized build (tools/test runs it after the plain one): AddressSanitizer and
# UndefinedBehaviorSanitizer over everything, CGAL's assertions on as in every build;
# with AFPACK_FUZZ (clang) also libFuzzer's coverage, and the fuzz targets are built.
option(AFPACK_SANITIZE "Build with ASan and UBSan" OFF)
option(AFPACK_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(AFPACK_SANITIZE)
  # Recoverable UBSan checks (halt_on_error=1 in tools/test stops at the first): a
  # suppression (tests/sanitizer/ubsan.supp) only applies to recoverable ones.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer's coverage instrumentation only where the fuzzers explore (the library, the
# command, the fuzz targets), not in the tests' own units (test_packing_stats.cpp under
# ASan: 27.8 -> 23.0 s to compile without it).
set(AFPACK_FUZZ_COVERAGE "")
if(AFPACK_FUZZ)
  set(AFPACK_FUZZ_COVERAGE -fsanitize=fuzzer-no-link)
endif()

# Same bits on every machine: no fused multiply-add contraction (determinism). -Werror in
# the GCC build; clang (the sanitized build) reports but does not fail on warnings.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(AFPACK_WARNINGS -Wall -Wextra -Wpedantic -Werror -ffp-contract=off)
else()
  set(AFPACK_WARNINGS -Wall -Wextra -ffp-contract=off)
endif()
# Units that instantiate CGAL's Boolean operations trip GCC 12 false positives inside
# CGAL's own headers (array-bounds, maybe-uninitialized); only those units relax them.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(AFPACK_CGAL_HEAVY -Wno-array-bounds -Wno-maybe-uninitialized)
else()
  set(AFPACK_CGAL_HEAVY "")
endif()

# Geometry core: one translation unit per kernel instantiates all templated code.
add_library(afpack_core STATIC
  src/core/detmath.cpp src/core/memory.cpp src/core/rng.cpp src/core/distribution.cpp src/core/shape.cpp
  src/geometry/hull.cpp src/geometry/gjk.cpp src/geometry/penetration.cpp src/geometry/kernel_mode.cpp
  src/geometry/instantiate_fast.cpp src/geometry/instantiate_filtered.cpp
  src/geometry/instantiate_exact.cpp
  src/domain/domain.cpp src/domain/partition.cpp src/domain/locator.cpp src/domain/simplify.cpp src/io/wkt.cpp
  src/packing/particle_source.cpp src/packing/grid.cpp src/packing/inner_centre.cpp
  src/packing/particle_set.cpp src/packing/room_behind.cpp src/packing/pack.cpp src/packing/incremental_spaces.cpp
  src/packing/instantiate_fast.cpp src/packing/instantiate_filtered.cpp src/packing/instantiate_exact.cpp
  src/mesh/contacts.cpp src/mesh/weld.cpp src/mesh/topology.cpp src/mesh/mesh.cpp src/mesh/mesh_report.cpp src/mesh/arrangement.cpp src/mesh/arrangement_sweep.cpp src/mesh/refine.cpp
  src/effects/vem.cpp src/effects/effects_common.cpp src/effects/diffusion.cpp
  src/effects/effective_conductivity.cpp src/effects/registry.cpp
  src/scene/scene.cpp src/verify/verify.cpp src/stats/boundary_gap.cpp src/stats/empty_disc.cpp src/io/outputs.cpp src/io/mesh_exports.cpp
  src/io/svg_plot.cpp src/io/lmgc90.cpp src/stats/packing_stats.cpp)
target_include_directories(afpack_core PUBLIC include PRIVATE src)
target_link_libraries(afpack_core PUBLIC CGAL::CGAL Threads::Threads nlohmann_json::nlohmann_json
                      PRIVATE Eigen3::Eigen ${MUPARSER_LIB})
target_include_directories(afpack_core PRIVATE ${MUPARSER_INCLUDE})
if(CHOLMOD_LIB AND CHOLMOD_INCLUDE)
  target_include_directories(afpack_core PRIVATE ${CHOLMOD_INCLUDE})
  target_link_libraries(afpack_core PRIVATE ${CHOLMOD_LIB})
  set_source_files_properties(src/effects/vem.cpp PROPERTIES COMPILE_DEFINITIONS AFPACK_HAVE_CHOLMOD)
endif()
target_compile_options(afpack_core PRIVATE ${AFPACK_WARNINGS} ${AFPACK_FUZZ_COVERAGE})
# The domain's sweep (Arr_segment_traits_2 on Epeck) is CGAL-heavy too.
set_source_files_properties(src/domain/domain.cpp src/mesh/arrangement.cpp src/mesh/arrangement_sweep.cpp src/mesh/refine.cpp PROPERTIES COMPILE_OPTIONS "${AFPACK_CGAL_HEAVY}")

# Precompiled headers, build time only: the CGAL kernels and JSON that nearly every unit
# parses. A clean plain build (GCC, 2 cores) 7 min 55 s -> 7 min 35 s; clang with the
# sanitizers gains more per unit (tests/core/test_shape.cpp 11.4 -> 6.4 s). Targets
# compiled with afpack_core's flags reuse its PCH, the tests that of afpack_testlib.
option(AFPACK_PCH "Precompile the common third-party headers" ON)
set(AFPACK_PCH_HEADERS <CGAL/Simple_cartesian.h> <CGAL/Exact_predicates_exact_constructions_kernel.h>
    <CGAL/Exact_predicates_inexact_constructions_kernel.h> <CGAL/Polygon_2.h> <nlohmann/json.hpp> <vector> <string>
    <map> <functional>)
function(afpack_reuse_pch target donor)
  if(AFPACK_PCH)
    target_precompile_headers(${target} REUSE_FROM ${donor})
  endif()
endfunction()
if(AFPACK_PCH)
  target_precompile_headers(afpack_core PRIVATE ${AFPACK_PCH_HEADERS})
endif()

# The sanitized build (tools/test) leaves the command out: none of the tests it runs uses it.
option(AFPACK_BUILD_CLI "Build the afpack command" ON)
if(AFPACK_BUILD_CLI)
  add_executable(afpack src/cli/main.cpp)
  target_link_libraries(afpack PRIVATE afpack_core nlohmann_json::nlohmann_json)
  target_compile_options(afpack PRIVATE ${AFPACK_WARNINGS} ${AFPACK_FUZZ_COVERAGE})
  afpack_reuse_pch(afpack afpack_core)
endif()

enable_testing()
add_subdirectory(tests)
option(AFPACK_BUILD_TOOLS "Build the hand-run benchmarks and harnesses (tools/)" ON)
if(AFPACK_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
