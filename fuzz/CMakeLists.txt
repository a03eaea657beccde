# libFuzzer targets (clang only). Configure a build folder of their own with clang and the
# sanitizers on everything, so that the libraries are instrumented for coverage as well:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DSOFTGL_FUZZ=ON -DSOFTGL_BUILD_TESTS=OFF
#     -DCMAKE_C_FLAGS=... -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined ..."
# `make fuzz` does exactly that; docs/ROBUSTNESS.md says how to run them by hand.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SOFTGL_FUZZ needs clang (libFuzzer); configure with CC=clang CXX=clang++")
endif()

foreach(target fuzz_model_import fuzz_pipeline fuzz_gl)
  add_executable(${target} ${target}.cpp)
  # -fsanitize=fuzzer links libFuzzer's main(); the libraries only carry coverage counters
  # (fuzzer-no-link), so nothing else in the tree gets a second main().
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
target_link_libraries(fuzz_model_import PRIVATE softgl)
target_link_libraries(fuzz_pipeline PRIVATE softgl)
# The GL layer through its C entry points only: the static libsoftgl_osmesa (the shared one
# does not link in this build, see docs/ROBUSTNESS.md), with the system's GL headers.
target_link_libraries(fuzz_gl PRIVATE softgl_osmesa_static)
target_compile_definitions(fuzz_gl PRIVATE GL_GLEXT_PROTOTYPES)
