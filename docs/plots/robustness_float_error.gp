# docs/plots/robustness_float_error.gp: error of the float kernels against long double
# (docs/robustness.md, "Float precision").
# Run from the repository root:  gnuplot docs/plots/robustness_float_error.gp
#   (or gnuplot -e "data='DIR'; img='IMGDIR'" docs/plots/robustness_float_error.gp)
# Input:  docs/data/robustness_float_error.csv (benchmarks/precision_study --out docs/data)
# Output: docs/img/robustness_float_error.png
if (!exists("data")) data = "docs/data"
if (!exists("img")) img = "docs/img"
set terminal pngcairo size 1600,560 font "Sans,10"
set output img."/robustness_float_error.png"
set datafile separator ","
set logscale xy
set format x "10^{%T}"
set format y "10^{%T}"
set grid
set key top left font ",9" spacing 1.1
file = data."/robustness_float_error.csv"
clipy(y) = (y < 1e-3 ? 1e-3 : y)
sel(law, variant, col) = sprintf("< awk -F, '$1==\"%s\" && $2==\"%s\" {print $3\",\"$%d}' %s", law, variant, col, file)
set yrange [1e-3:1e6]
set ylabel "largest error per bin / float eps"
set multiplot layout 1,3 title "float kernels against long double, 64 random overlaps per bin (x86-64, no FMA contraction)"

set title "Hookean-JKR (k = 2^{17} mg/d, N_c = 100 mg)"
set xlabel "δ / δ_{eq}"
plot sel("jkr_hooke","header",4) u 1:(clipy($2)) w l lw 2 lc rgb "#1f77b4" t "header, rel. to the terms", \
     sel("jkr_hooke","header",5) u 1:(clipy($2)) w l lw 2 dt 2 lc rgb "#1f77b4" t "header, rel. to |N|", \
     sel("jkr_hooke","fma",5) u 1:(clipy($2)) w l lw 2 lc rgb "#d62728" t "fma form, rel. to |N|", \
     sel("jkr_hooke","double",5) u 1:(clipy($2)) w l lw 1 lc rgb "#2ca02c" t "double inside, rel. to |N|"

set title "Hertzian-DMT (k = 2^{20} mg/d^{3/2}, N_c = 64 mg)"
plot sel("dmt_hertz","header",4) u 1:(clipy($2)) w l lw 2 lc rgb "#1f77b4" t "header, rel. to the terms", \
     sel("dmt_hertz","header",5) u 1:(clipy($2)) w l lw 2 dt 2 lc rgb "#1f77b4" t "header, rel. to |N|", \
     sel("dmt_hertz","fma",5) u 1:(clipy($2)) w l lw 2 lc rgb "#d62728" t "compensated fma, rel. to |N|", \
     sel("dmt_hertz","double",5) u 1:(clipy($2)) w l lw 1 lc rgb "#2ca02c" t "double inside, rel. to |N|"

set title "hysteretic, unloading line, k'/k = 1000 and 3 (k = 2e5 mg/d, N_c = 100 mg)"
set key top left
set xlabel "δ_{max} / (N_c/k_n)"
plot sel("dmt_hooke_hysteretic_r1000","header",6) u 1:(clipy($2)) w l lw 2 lc rgb "#1f77b4" t "1000: header / (kδ+N_c)", \
     sel("dmt_hooke_hysteretic_r1000","header",5) u 1:(clipy($2)) w l lw 2 dt 2 lc rgb "#1f77b4" t "1000: header / |N|", \
     sel("dmt_hooke_hysteretic_r1000","fma",6) u 1:(clipy($2)) w l lw 2 lc rgb "#d62728" t "1000: turning point / (kδ+N_c)", \
     sel("dmt_hooke_hysteretic_r3","header",6) u 1:(clipy($2)) w l lw 2 lc rgb "#9467bd" t "3: header / (kδ+N_c)", \
     sel("dmt_hooke_hysteretic_r3","header",5) u 1:(clipy($2)) w l lw 1 dt 2 lc rgb "#9467bd" t "3: header / |N|"
unset multiplot
