# docs/plots/flow_r2_map.gp: the combined R² = R²_1 + R²_2 over the exponents (a, b) of N_c^eff,
# from synthetic Hookean-JKR records made with a = 1/2, b = 1/4 (docs/analysis.md; SI Fig. S3).
# Run from the repository root:  gnuplot docs/plots/flow_r2_map.gp
# Input:  docs/data/flow/r2_map.csv (examples/flow_analysis docs/data/flow)
# Output: docs/img/flow_r2_map.png
set terminal pngcairo size 900,780 font "Sans,11"
set output "docs/img/flow_r2_map.png"
set datafile separator ","
file = "docs/data/flow/r2_map.csv"
set xrange [0:1]
set yrange [0:1]
set cbrange [0:2]
set xlabel "a  (exponent of N_c/(k_n d))"
set ylabel "b  (exponent of 1/Q)"
set title "combined R^2 of the power-law fits against N_c^{eff}(a, b), synthetic data (truth a = 1/2, b = 1/4)"
set palette defined (0 "#30123b", 0.6 "#4686fb", 1.0 "#1ae4b6", 1.4 "#a2fc3c", 1.8 "#faba39", 2 "#7a0403")
set view map
set size ratio 1
set contour base
set cntrparam levels discrete 1.0, 1.5, 1.8, 1.9, 1.95, 1.98, 1.99
unset clabel
set pm3d map interpolate 2,2
set key off
# Contours as white lines on the heat map; the truth as a cross.
splot file using 1:2:3 with pm3d nocontour, \
      file using 1:2:3 with lines nosurface lc rgb "#ffffff" lw 1, \
      "+" using (0.5):(0.25):(2.0) every ::0::0 with points pt 2 ps 2.5 lw 3 lc rgb "#ffffff" nocontour
