#!/bin/sh
# Peak resident memory (/usr/bin/time %M) of the DEM as the LIGGGHTS comparison drives it
# (dem_gas_scene, phi = 0.3, 2 blocks) and as a user runs it (cgcm run on the phi = 0.3
# granular-gas scene, box scaled to the same N, output on), plus the fixed costs: `cgcm info`
# and dem_gas_scene at n_side 4 (libraries + the Open MPI singleton's MPI_Init).
#   bench/dem_memory.sh [BUILD_DIR] [n_side ...]      (default: build 22 34 46)
set -eu
build=${1:-build}
[ $# -gt 0 ] && shift
sides=${*:-22 34 46}
scene=$(dirname "$0")/../reproduce/scenes/dem/granular_gas_phi0.3.toml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rss() { /usr/bin/time -f "%M" "$@" 2>&1 >/dev/null | tail -1; }
echo "cgcm info:                 $(rss "$build/cgcm" info "$scene") KB"
echo "dem_gas_scene n_side 4:    $(rss "$build/bench/programs/dem_gas_scene" 4 0.3 7.52e-7 2.25e-5 2) KB"
printf '%8s %22s %16s\n' N "dem_gas_scene [KB]" "cgcm run [KB]"
for ns in $sides; do
  n=$((ns * ns * ns))
  # box edge in d for N particles at phi = 0.3: (N pi / (6 phi))^(1/3)
  l=$(python3 -c "import math; print(round((${n} * math.pi / 1.8) ** (1 / 3), 3))")
  a=$(rss "$build/bench/programs/dem_gas_scene" "$ns" 0.3 7.52e-7 2.25e-5 2)
  b=$(rss "$build/cgcm" run "$scene" --out "$work/n$ns" --set "domain.size=[$l,$l,$l]")
  printf '%8d %22s %16s\n' "$n" "$a" "$b"
done
