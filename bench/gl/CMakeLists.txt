# frame_bench, twice from one source: against Mesa's libOSMesa and against libsoftgl_osmesa.
find_library(SOFTGL_BENCH_MESA_OSMESA OSMesa REQUIRED)
foreach(flavour mesa softgl)
  add_executable(frame_bench_${flavour} frame_bench.c)
  set_target_properties(frame_bench_${flavour} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON
                        C_EXTENSIONS OFF OUTPUT_NAME frame_bench
                        RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/${flavour}")
  target_compile_definitions(frame_bench_${flavour} PRIVATE _POSIX_C_SOURCE=199309L
                             GL_GLEXT_PROTOTYPES)
endforeach()
target_link_libraries(frame_bench_mesa PRIVATE ${SOFTGL_BENCH_MESA_OSMESA} m)
target_link_libraries(frame_bench_softgl PRIVATE softgl_osmesa m)
