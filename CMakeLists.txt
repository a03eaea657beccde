cmake_minimum_required(VERSION 3.25)
project(softgl VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SOFTGL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SOFTGL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SOFTGL_SANITIZE_THREAD "Build with ThreadSanitizer; parallel loops on std::thread" OFF)
option(SOFTGL_FUZZ "Build libFuzzer targets (clang only)" OFF)
option(SOFTGL_BUILD_BENCH "Build the benchmarks (bench/, make bench)" ON)

# Warnings are errors everywhere in our own code. No -march=native: the binary must run on
# other CPUs (see ../shared/docs/toolchain-notes.md); SIMD goes through Highway's dispatch.
add_compile_options(-Wall -Wextra -Wpedantic -Werror)
# No fused multiply-add contraction: the SIMD span loop (src/pipeline/span_shading.cpp) and the
# per-fragment path must round every product and sum alike to give the same bytes, whatever
# the target Highway picks at run time.
add_compile_options(-ffp-contract=off)
if(SOFTGL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# ThreadSanitizer (make test-tsan). Debian's oneTBB is not instrumented, so TSan would report
# its task handoff as races; the parallel loop runs on std::thread instead (tiled_draw.cpp).
if(SOFTGL_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
  add_compile_definitions(SOFTGL_PARALLEL_STD_THREAD=1)
endif()

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(hwy REQUIRED)
find_package(Freetype REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)

include(cmake/SoftglStage.cmake)

add_subdirectory(src)
add_subdirectory(apps)
if(SOFTGL_FUZZ)
  add_subdirectory(fuzz)
endif()
if(SOFTGL_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(SOFTGL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
