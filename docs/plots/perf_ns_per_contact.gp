# docs/plots/perf_ns_per_contact.gp: ns per contact against the number of contacts n
# (docs/performance.md, "The matrix").
# Run from the repository root:  gnuplot docs/plots/perf_ns_per_contact.gp
#   (or gnuplot -e "data='DIR'; img='IMGDIR'" docs/plots/perf_ns_per_contact.gp)
# Input:  docs/data/perf_matrix.csv (python3 benchmarks/summarize.py --csv docs/data/perf_matrix.csv
#         docs/data/perf_matrix_default.json docs/data/perf_matrix_native.json)
# Output: docs/img/perf_ns_per_contact.png
if (!exists("data")) data = "docs/data"
if (!exists("img")) img = "docs/img"
set terminal pngcairo size 1500,1000 font "Sans,10" noenhanced
set output img."/perf_ns_per_contact.png"
set datafile separator ","
set logscale xy
set grid
file = data."/perf_matrix.csv"
cases = "law/jkr_hooke law/dmt_hooke_hysteretic contact/normal+tangential/3D contact/normal+tangential+rolling+twisting/3D"
variants = "hand library virtual batch bare"
array col[5] = ["#7f7f7f","#1f77b4","#d62728","#2ca02c","#9467bd"]
sel(cfg, c, s, v) = sprintf("< awk -F, '$1==\"%s\" && $2==\"%s\" && $3==\"%s\" && $6==\"%s\"' %s", cfg, c, s, v, file)
set multiplot layout 2,2 title "ns per contact against n (footprints in L1, L2, L3, main memory); double; solid: -march=native, dashed: default flags (SSE2)"
do for [i=1:4] {
  C = word(cases, i)
  set title C
  set xlabel "contacts n"
  set ylabel "ns per contact"
  set key top left
  plot for [v=1:5] sel("perf_matrix_native", C, "double", word(variants, v)) using 5:7 \
         with linespoints lw 2 pt 7 lc rgb col[v] title word(variants, v)." (native)", \
       for [v=1:5] sel("perf_matrix_default", C, "double", word(variants, v)) using 5:7 \
         with linespoints lw 1 dt 2 pt 6 lc rgb col[v] title word(variants, v)." (default)"
}
unset multiplot
