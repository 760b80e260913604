cmake_minimum_required(VERSION 3.25)
project(rotorwake VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the wake solver is compute-bound and a Debug build is ~20x slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ROTORWAKE_WERROR "Treat warnings as errors (on in CI)" OFF)
option(ROTORWAKE_WITH_MPI "Build the MPI-distributed velocity evaluation" OFF)
option(ROTORWAKE_WITH_EGL "Build the EGL (surfaceless) GL context next to OSMesa" ON)
option(ROTORWAKE_NATIVE "Compile for the build machine's instruction set (-march=native)" OFF)
option(ROTORWAKE_BUILD_TESTS "Build the GoogleTest suite and benchmarks" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer on every target, any report fatal; with clang also
# the libFuzzer harnesses of fuzz/ (scripts/build-sanitize, docs/design.md "Sanitizers and fuzzing").
option(ROTORWAKE_SANITIZE "Build with ASan and UBSan (and the fuzzers, with clang)" OFF)

add_compile_options(-Wall -Wextra)
if(ROTORWAKE_WERROR)
  add_compile_options(-Werror)
  # GCC 12's -Wrestrict fires on std::string copies inlined at -O3 (GCC bug 105329, a false
  # positive seen in std::variant and std::to_string of our tests): kept a warning, not an error.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    add_compile_options(-Wno-error=restrict)
  endif()
  # clang reports an `omp simd` loop it did not vectorise (-Wpass-failed), as at the sanitizer
  # job's -O1: a note about the optimiser, not about the code, so it stays a warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-Wno-error=pass-failed)
  endif()
endif()
if(ROTORWAKE_NATIVE)
  add_compile_options(-march=native)
endif()
if(ROTORWAKE_SANITIZE)
  # Line tables are enough for symbolised reports and cost far less to build than full -g.
  set(ROTORWAKE_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all)
  add_compile_options(${ROTORWAKE_SANITIZER_FLAGS} -fno-omit-frame-pointer
    $<IF:$<CXX_COMPILER_ID:Clang>,-gline-tables-only,-g1>)
  add_link_options(${ROTORWAKE_SANITIZER_FLAGS})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(PNG 1.6 REQUIRED)
find_package(Freetype 2.10 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(spdlog 1.10 REQUIRED)
find_package(OpenMP 4.5 REQUIRED)
find_package(ZLIB 1.2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa>=8.0)
if(ROTORWAKE_WITH_EGL)
  pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl>=1.5)
endif()
if(ROTORWAKE_WITH_MPI)
  find_package(MPI 3.1 REQUIRED COMPONENTS CXX)
endif()

# Git SHA for provenance in manifest.json (docs/design.md §6).
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE ROTORWAKE_GIT_SHA
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT ROTORWAKE_GIT_SHA)
  set(ROTORWAKE_GIT_SHA "unknown")
endif()

include(GNUInstallDirs)
# Where an installed rotorwake keeps its data (the gallery), relative to the install prefix.
set(ROTORWAKE_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/rotorwake")
include(cmake/RotorwakeModule.cmake)
add_subdirectory(common)
add_subdirectory(solver)
add_subdirectory(render)
add_subdirectory(analysis)
add_subdirectory(cli)

# fuzz/: the in-memory entry points of the readers (always: the unit tests replay the fuzzers'
# regressions through them) and, in a sanitizer build with clang, the libFuzzer harnesses.
add_subdirectory(fuzz)

# cmake --install and the .deb (docs/install.md): the executable, the gallery, the man page and
# the physics libraries as a CMake package.
include(cmake/RotorwakeInstall.cmake)

if(ROTORWAKE_BUILD_TESTS)
  enable_testing()
  find_package(GTest 1.11 REQUIRED)
  find_package(benchmark 1.6 REQUIRED)
  add_subdirectory(tests)
endif()
