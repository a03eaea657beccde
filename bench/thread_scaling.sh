#!/bin/bash
# Going from 1 to 2 threads (the speed issue's scaling target): softgl's frame_bench run with
# SOFTGL_THREADS=1 and =2 in turn, ROUNDS times, on the scenes bench_frames wrote; prints the
# fastest frame of each thread count (frame_bench's second number) and their ratio.
# Usage: bench/thread_scaling.sh [build dir] (ROUNDS, FRAMES, SCENES, MODES from the environment)
set -euo pipefail
build=${1:-build}
rounds=${ROUNDS:-4}
frames=${FRAMES:-10}
scenes=${SCENES:-bunny dragon sphere_1m sphere_6k layers tiny_1m}
modes=${MODES:-flat gouraud phong}
program="$build/bench/gl/softgl/frame_bench"
[ -x "$program" ] || { echo "thread_scaling: $program not built" >&2; exit 1; }
echo "| scene | shading | 1 thread fastest ms | 2 threads fastest ms | speed-up |"
echo "|---|---|---|---|---|"
for scene in $scenes; do
  mesh="$build/bench/scenes/$scene.sgmesh"
  [ -f "$mesh" ] || { echo "thread_scaling: $mesh missing (run make bench once)" >&2; exit 1; }
  for mode in $modes; do
    one=1e30 two=1e30
    for _ in $(seq "$rounds"); do
      for threads in 1 2; do
        fastest=$(SOFTGL_THREADS=$threads "$program" "$mesh" "$mode" 1920 1080 "$frames" \
          /dev/null | awk '{print $2}')
        if [ "$threads" = 1 ]; then
          one=$(awk -v a="$one" -v b="$fastest" 'BEGIN {print (b < a) ? b : a}')
        else
          two=$(awk -v a="$two" -v b="$fastest" 'BEGIN {print (b < a) ? b : a}')
        fi
      done
    done
    awk -v s="$scene" -v m="$mode" -v a="$one" -v b="$two" \
      'BEGIN {printf "| %s | %s | %.2f | %.2f | %.2fx |\n", s, m, a, b, a / b}'
  done
done
