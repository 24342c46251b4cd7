# docs/plots/collision_G.gp: the critical-energy factor G(Q) = E_c/(N_c δ_eq), E_c = ½ m v_c²
# (m one particle's mass), for the three laws (docs/collision.md).
# Run from the repository root:  gnuplot docs/plots/collision_G.gp
#   (or gnuplot -e "data='DIR'; img='IMGDIR'" docs/plots/collision_G.gp for other folders)
# Input:  docs/data/collision_G.csv (examples/binary_collision docs/data)
# Output: docs/img/collision_G.png
if (!exists("data")) data = "docs/data"
if (!exists("img")) img = "docs/img"
set terminal pngcairo size 1000,700 font "Sans,11"
set output img."/collision_G.png"
set datafile separator ","
set logscale xy
set format x "10^{%T}"
set format y "10^{%T}"
set grid
set xrange [0.3:1500]
set yrange [1e-3:1e9]
set xlabel "quality factor Q"
set ylabel "G(Q) = E_c / (N_c {/Symbol d}_{eq})"
set title "Critical sticking energy E_c = N_c {/Symbol d}_{eq} G(Q)  (hysteretic: {/Symbol d}_{eq} = N_c/k_n)"
file = data."/collision_G.csv"
ok(x) = (x > 0 && x < 1e300 ? x : 1/0)
set arrow 1 from 0.353553,1e-3 to 0.353553,1e9 nohead dt 3 lc rgb "#1f77b4"
set arrow 2 from 1.02022,1e-3 to 1.02022,1e9 nohead dt 3 lc rgb "#d62728"
set label 1 "Q* = 1/(2{/Symbol \326}2)" at 0.37,3e-3 tc rgb "#1f77b4" font ",9"
set label 2 "Q* = 1.0202" at 1.07,3e-3 tc rgb "#d62728" font ",9"
set key top right
plot file skip 1 using 1:(ok($2)) w lp pt 7 ps 0.7 lc rgb "#1f77b4" title "Hookean-JKR  (2 F_1^2)", \
     file skip 1 using 1:(ok($3)) w lp pt 5 ps 0.7 lc rgb "#d62728" title "Hertzian-DMT  (F_2^2/2)", \
     file skip 1 using 1:(ok($4)) w lp pt 9 ps 0.7 lc rgb "#2ca02c" title "hysteretic k'/k = 1.5 (0 above Q = 1.34)", \
     file skip 1 using 1:(ok($5)) w lp pt 11 ps 0.7 lc rgb "#9467bd" title "hysteretic k'/k = 2", \
     file skip 1 using 1:(ok($6)) w lp pt 13 ps 0.7 lc rgb "#8c564b" title "hysteretic k'/k = 3", \
     [3:1500] 2*4.388/x w l dt 2 lc rgb "#1f77b4" title "8.78/Q (lightly damped limit, JKR)", \
     [3:1500] 14.38/2/x w l dt 2 lc rgb "#d62728" title "7.19/Q (lightly damped limit, DMT)"
