#!/bin/sh
# Rebuilds the PNGs of docs/img from the example's CSV files.
#   docs/plots/make_plots.sh [build_dir]     (default: build-docs; it must have laws_table)
# Needs gnuplot with the pngcairo terminal (Debian: apt-get install -y gnuplot-nox).
set -eu
src=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$src/build-docs}
data=$build/laws_table
"$build/examples/laws_table" "$data" >/dev/null
gnuplot -e "data='$data'; img='$src/docs/img'" "$src/docs/plots/laws.gp"
ls -l "$src/docs/img"
