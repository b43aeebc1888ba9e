cmake_minimum_required(VERSION 3.25)
project(oto_explore LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Programs land in build/bin, libraries in build/lib.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(OTO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OTO_BUILD_TESTS "Build tests" ON)
option(OTO_BUILD_BENCHMARKS "Build google-benchmark programs" ON)

# Warnings apply to our targets only (not to third-party headers, which are SYSTEM).
add_library(oto_warnings INTERFACE)
target_compile_options(oto_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local)
if(OTO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen/src/Core/util/Memory.h turns off EIGEN_GLIBC_MALLOC_ALREADY_ALIGNED
  # when __SANITIZE_ADDRESS__ is defined, so our ASan objects would allocate and
  # free Eigen memory with its handmade allocator (pointer stashed before the
  # block) while Debian's PCL, built without ASan, uses plain malloc/free: Eigen
  # objects crossing the PCL boundary (e.g. ~RandomSampleConsensus) then free
  # the wrong pointer. Pin the Release (and PCL) choice for the whole build;
  # glibc and ASan's malloc both return 16-byte aligned blocks on x86-64
  # (EIGEN_DEFAULT_ALIGN_BYTES is 16: no -mavx here).
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(octomap REQUIRED)
# PCL: keep VTK, Qt and MPI out of the build (DESIGN.md §5).
set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)
find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree search features sample_consensus segmentation filters)

find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Threads REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of the files a run records

# Robot side (no simulator libraries): core types, solvers, perception, planners.
add_subdirectory(core)
add_subdirectory(solvers/atsp)
add_subdirectory(perception)
add_subdirectory(planners)
add_subdirectory(nav)
# File formats, then the simulator (the true world and its judge), then the
# programs where the two meet.
add_subdirectory(io)
add_subdirectory(sim)
add_subdirectory(apps)

if(OTO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
