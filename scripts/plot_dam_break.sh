#!/usr/bin/env bash
# Plots a dam-break run against Martin & Moyce (1952): front.png (Z = x/L against T = t sqrt(2g/L))
# and height.png (H = eta/2L against tau = t sqrt(g/L)), from the CSV files `sph run` writes.
#   scripts/plot_dam_break.sh OUTDIR [OUTDIR2 ...]   (several runs: overlaid, labelled by directory)
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 OUTDIR [OUTDIR ...]" >&2; exit 1; }
command -v gnuplot >/dev/null || { echo "$0: gnuplot is missing (scripts/install-deps.sh installs it)" >&2; exit 1; }
first=$1
for d in "$@"; do
  [ -f "$d/dam_break_validation.csv" ] || { echo "$0: $d/dam_break_validation.csv not found (not a dam-break run?)" >&2; exit 1; }
done
front_series="" height_series=""
for d in "$@"; do
  label=$(basename "$d")
  front_series+="'$d/dam_break_validation.csv' using 1:2 with lines lw 2 title '$label', "
  height_series+="'$d/dam_break_validation.csv' using 3:4 with lines lw 2 title '$label', "
done
gnuplot <<GP
set datafile separator ','
set key autotitle columnhead
set terminal pngcairo size 900,600 font ',12' noenhanced  # run names keep their underscores
set grid
set output '$first/front.png'
set title 'Surge front: SPH against Martin & Moyce (1952), Table 2'
set xlabel 'T = t sqrt(2g/L)'; set ylabel 'Z = x / L'
set xrange [0:4]; set yrange [1:4.2]
set key left top
plot ${front_series} '$first/martin_moyce_front.csv' using 1:2 with points pt 7 ps 1.4 title 'Martin & Moyce 1952'
set output '$first/height.png'
set title 'Column height at the back wall: SPH against Martin & Moyce (1952), Table 6'
set xlabel 'tau = t sqrt(g/L)'; set ylabel 'H = eta / 2L'
set xrange [0:8]; set yrange [0:1.05]
set key right top
plot ${height_series} '$first/martin_moyce_height.csv' using 1:2 with points pt 7 ps 1.4 title 'Martin & Moyce 1952'
GP
echo "wrote $first/front.png and $first/height.png"
