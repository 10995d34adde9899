cmake_minimum_required(VERSION 3.18)
project(dem2d VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -O3 without -ffast-math: results must be reproducible bit for bit (docs/architecture.md).
# The pair loop takes simd_width contacts at once (core/simd.hpp): 8 with AVX-512 (x86-64-v4),
# 4 with AVX2 (x86-64-v3), else 2 (SSE2), the widest the building machine has. No FMA
# anywhere, so each lane does the scalar code's operations exactly and every width gives the
# same bits: -ffp-contract=off stops the compiler fusing a * b + c, and -mno-fma stops Eigen,
# which calls FMA itself when the target has it (seen: x86-64-v3 alone changed the bench
# pile's state_hash through the walls). Eigen will not build for AVX-512 without FMA, so the
# x86-64-v4 build turns Eigen's own vectorisation off (it is used for 2-vectors and small
# matrices only; the bench piles' state_hash is the one of the x86-64-v3 build).
include(CheckCXXSourceRuns)
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"x86-64-v4\") ? 0 : 1; }"
  DEM2D_HOST_HAS_X86_64_V4)
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"x86-64-v3\") ? 0 : 1; }"
  DEM2D_HOST_HAS_X86_64_V3)
if(DEM2D_HOST_HAS_X86_64_V4)
  set(DEM2D_ARCH_DEFAULT x86-64-v4)
elseif(DEM2D_HOST_HAS_X86_64_V3)
  set(DEM2D_ARCH_DEFAULT x86-64-v3)
else()
  set(DEM2D_ARCH_DEFAULT x86-64-v2)
endif()
set(DEM2D_ARCH ${DEM2D_ARCH_DEFAULT} CACHE STRING
    "-march= of the build (x86-64-v2: SSE2 lanes, x86-64-v3: AVX2 lanes, x86-64-v4: AVX-512 lanes)")
set(DEM2D_ARCH_FLAGS "-march=${DEM2D_ARCH} -mno-fma -ffp-contract=off")
if(DEM2D_ARCH STREQUAL "x86-64-v4")
  string(APPEND DEM2D_ARCH_FLAGS " -DEIGEN_DONT_VECTORIZE")
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 ${DEM2D_ARCH_FLAGS} -DNDEBUG")
message(STATUS "dem2d: -march=${DEM2D_ARCH}")
# GCC notes that a 32-byte vector (vdouble4, core/simd.hpp) passed by value has another ABI
# without AVX; every such function is inline in one build, so the note is noise.
add_compile_options(-Wno-psabi)
# Address and undefined-behaviour sanitizers (tools/ci/sanitize_test.sh builds the unit tests
# and the command with them in a build of its own): every report is an error, and -O1 (after
# the Release -O3 on the command line, so it wins) keeps the stack traces whole.
option(DEM2D_SANITIZE "build with -fsanitize=address,undefined" OFF)
if(DEM2D_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -O1 -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(fmt REQUIRED)
find_package(OpenMP REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
find_package(tomlplusplus QUIET)
# JSON of the validation layer (validation/study/json_file.hpp), header-only; the engine's
# installed headers do not include it, so the dem2d-dev package does not depend on it.
find_package(nlohmann_json 3.2 REQUIRED)

# Version and commit are written into every output file (as HDF5 attributes): a generated
# source (core/build_info.hpp), rewritten at every build only when the commit has changed.
set(DEM2D_BUILD_INFO ${CMAKE_BINARY_DIR}/generated/build_info.cpp)
add_custom_target(dem2d_build_info
  COMMAND ${CMAKE_COMMAND} -DDEM2D_BI_SOURCE_DIR=${CMAKE_SOURCE_DIR} -DDEM2D_BI_VERSION=${PROJECT_VERSION}
          -DDEM2D_BI_OUT=${DEM2D_BUILD_INFO} -P ${CMAKE_SOURCE_DIR}/cmake/write_build_info.cmake
  BYPRODUCTS ${DEM2D_BUILD_INFO}
  COMMENT "build_info.cpp: the source commit")
# once at configure time too, in this scope: the file exists before the first build, and
# its commit is the one the package files name (cmake/install.cmake)
set(DEM2D_BI_SOURCE_DIR ${CMAKE_SOURCE_DIR})
set(DEM2D_BI_VERSION ${PROJECT_VERSION})
set(DEM2D_BI_OUT ${DEM2D_BUILD_INFO})
include(${CMAKE_SOURCE_DIR}/cmake/write_build_info.cmake)
set(DEM2D_GIT_COMMIT ${DEM2D_BI_COMMIT})

# The engine is the library a study links (installed as dem2d::dem2d, cmake/install.cmake):
# src/, whole. Its headers need Eigen and OpenMP only; HDF5, GSL, fmt and toml++ are used in
# its sources. The command line and the benchmark sit above it, in app/.
file(GLOB_RECURSE DEM2D_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
add_library(dem2d_engine STATIC ${DEM2D_ENGINE_SOURCES} ${DEM2D_BUILD_INFO})
add_dependencies(dem2d_engine dem2d_build_info)
target_include_directories(dem2d_engine PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:include/dem2d>)
target_include_directories(dem2d_engine PRIVATE ${HDF5_INCLUDE_DIRS} /usr/include/toml++)
target_compile_definitions(dem2d_engine PRIVATE TOML_EXCEPTIONS=1)
target_link_libraries(dem2d_engine PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE GSL::gsl fmt::fmt ${HDF5_C_LIBRARIES})
target_compile_options(dem2d_engine PRIVATE -Wall -Wextra)
# The headers' templates (the step, core/simd.hpp) are compiled in the study that includes
# them, so an installed study needs the engine's -march (it sets simd_width) and its no-FMA,
# no-contraction choice, or its steps are not the engine's bits. Only a Release build has
# them (CMAKE_CXX_FLAGS_RELEASE); in the tree every target gets them from there.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  separate_arguments(DEM2D_ARCH_OPTIONS UNIX_COMMAND "${DEM2D_ARCH_FLAGS}")
  target_compile_options(dem2d_engine INTERFACE "$<INSTALL_INTERFACE:${DEM2D_ARCH_OPTIONS}>")
endif()

# The rest of the program, linked by the executable and the tests: the verification and
# validation cases, and above them the command line (app/cli), the benchmark (app/bench) and
# the program's allocator (app/aligned_heap.cpp, which replaces the global operator new and
# delete, so it is not in the engine a study links). app/main.cpp is the executable's alone.
file(GLOB_RECURSE DEM2D_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/verification/*.cpp
     ${CMAKE_SOURCE_DIR}/validation/*.cpp ${CMAKE_SOURCE_DIR}/app/cli/*.cpp ${CMAKE_SOURCE_DIR}/app/bench/*.cpp)
add_library(dem2d_lib STATIC ${DEM2D_LIB_SOURCES} ${CMAKE_SOURCE_DIR}/app/aligned_heap.cpp)
target_include_directories(dem2d_lib PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/app
  ${HDF5_INCLUDE_DIRS} /usr/include/toml++)
target_compile_definitions(dem2d_lib PUBLIC DEM2D_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TOML_EXCEPTIONS=1)
target_link_libraries(dem2d_lib PUBLIC dem2d_engine Eigen3::Eigen GSL::gsl fmt::fmt OpenMP::OpenMP_CXX
  nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES})
target_compile_options(dem2d_lib PRIVATE -Wall -Wextra)
# The audit's baselines name the instruction set they were made with (one file, so that the
# rest of the library keeps its compile line).
set_source_files_properties(${CMAKE_SOURCE_DIR}/validation/audit/baseline_file.cpp PROPERTIES
  COMPILE_DEFINITIONS "DEM2D_ARCH_NAME=\"${DEM2D_ARCH}\"")

add_executable(dem2d app/main.cpp)
# whole archive: the verification cases are found through weak references (all_cases.cpp)
target_link_libraries(dem2d PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,dem2d_lib>")

# Tests: one Boost.Test executable per folder; ctest runs each test case separately
# so a failure names the law and the case.
enable_testing()
file(GLOB DEM2D_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/unit/*.cpp)
add_executable(unit_tests ${DEM2D_UNIT_TESTS})
target_link_libraries(unit_tests PRIVATE dem2d_lib Boost::unit_test_framework)
target_compile_definitions(unit_tests PRIVATE BOOST_TEST_DYN_LINK)
add_test(NAME unit_tests COMMAND unit_tests --report_level=short --log_level=message)
set_tests_properties(unit_tests PROPERTIES ENVIRONMENT "DEM2D_EXE=$<TARGET_FILE:dem2d>")

file(GLOB DEM2D_VERIFY_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/verification/*.cpp)
if(DEM2D_VERIFY_TESTS)
  add_executable(verification_tests ${DEM2D_VERIFY_TESTS})
  target_link_libraries(verification_tests PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,dem2d_lib>" Boost::unit_test_framework)
  target_compile_definitions(verification_tests PRIVATE BOOST_TEST_DYN_LINK)
  add_test(NAME verification_tests COMMAND verification_tests --report_level=short --log_level=message)
endif()

file(GLOB DEM2D_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/cli/*.sh)
foreach(t ${DEM2D_CLI_TESTS})
  get_filename_component(tn ${t} NAME_WE)
  add_test(NAME cli_${tn} COMMAND bash ${t} $<TARGET_FILE:dem2d> ${CMAKE_SOURCE_DIR})
endforeach()
# The Slurm test skips (exit 77) where Slurm and munge are not installed or it is not root.
if(TEST cli_slurm_reproduce)
  set_tests_properties(cli_slurm_reproduce PROPERTIES SKIP_RETURN_CODE 77)
endif()

# Install rules, the CMake package (find_package(dem2d)) and the Debian packages.
include(${CMAKE_SOURCE_DIR}/cmake/install.cmake)
