# docs/plots/flow_mu_of_i.gp: μ(I) for the SI 8 presets and SI Eq. 5 at C^eff = 0, 0.02, 0.05,
# 0.09 (docs/analysis.md).
# Run from the repository root:  gnuplot docs/plots/flow_mu_of_i.gp
# Input:  docs/data/flow/mu_of_i.csv (examples/flow_analysis docs/data/flow)
# Output: docs/img/flow_mu_of_i.png
set terminal pngcairo size 1000,700 font "Sans,11"
set output "docs/img/flow_mu_of_i.png"
set datafile separator ","
file = "docs/data/flow/mu_of_i.csv"
set logscale x
set format x "10^{%T}"
set xrange [1e-3:1]
set yrange [0.34:0.72]
set grid
set xlabel "inertial number I"
set ylabel "{/Symbol m}"
set title "{/Symbol m}(C^{eff}, I), SI Eq. 5 with SI 8's fit ({/Symbol m}_s = 0.37, {/Symbol m}_m = 0.76, I_0 = 0.34, {/Symbol b} = 4, {/Symbol a} = 0.1)"
set key bottom right
# SI 8: the law misses the flat μ(I) of the most cohesive flows at low I.
set object 1 rect from 1e-3,0.34 to 0.03,0.72 fc rgb "#eeeeee" fs solid 0.5 noborder behind
set label 1 "SI 8: at high C^{eff} the data are flat in I here;\nEq. 5 does not capture it" at 1.2e-3,0.69 font ",9"
plot file skip 1 using 1:2 w l lw 2 dt 2 lc rgb "#000000" title "cohesionless preset (0.36, 0.75, 0.37)", \
     file skip 1 using 1:3 w l lw 2 lc rgb "#1f77b4" title "C^{eff} = 0", \
     file skip 1 using 1:4 w l lw 2 lc rgb "#2ca02c" title "C^{eff} = 0.02", \
     file skip 1 using 1:5 w l lw 2 lc rgb "#ff7f0e" title "C^{eff} = 0.05", \
     file skip 1 using 1:6 w l lw 2 lc rgb "#d62728" title "C^{eff} = 0.09 (largest fitted)"
