# Benchmarks (docs/PERFORMANCE.md): Google Benchmark micro-benchmarks per stage (bench_stages)
# and the whole-frame comparison with Mesa's llvmpipe that `make bench` runs (bench_frames,
# driving gl/frame_bench). Built with everything else so that they cannot rot; run only on
# request, never as tests.
find_package(benchmark REQUIRED)

add_library(softgl_bench_mesh STATIC bench_mesh.cpp)
target_include_directories(softgl_bench_mesh PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(softgl_bench_mesh PUBLIC softgl_scene)

add_executable(bench_stages stages_bench.cpp)
target_link_libraries(bench_stages PRIVATE softgl_bench_mesh softgl_pipeline benchmark::benchmark)

add_subdirectory(gl)

add_executable(bench_frames frame_driver.cpp)
target_link_libraries(bench_frames PRIVATE softgl_bench_mesh softgl_output CLI11::CLI11)
target_compile_definitions(bench_frames PRIVATE
  SOFTGL_BENCH_PROGRAMS_DIR="${CMAKE_CURRENT_BINARY_DIR}/gl"
  SOFTGL_BENCH_SCENES_DIR="${CMAKE_CURRENT_BINARY_DIR}/scenes"
  SOFTGL_SHARED_MODELS_DIR="${PROJECT_SOURCE_DIR}/../shared/models")
add_dependencies(bench_frames frame_bench_mesa frame_bench_softgl)
