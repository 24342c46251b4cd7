# docs/plots/flow_stress_profile.gp: σ_zz of a lattice column under gravity-like loads, coarse
# grained in slabs of height d, against the hydrostatic (H − k − ½) mg/d² (docs/analysis.md).
# Run from the repository root:  gnuplot docs/plots/flow_stress_profile.gp
# Input:  docs/data/flow/stress_profile.csv (examples/flow_analysis docs/data/flow)
# Output: docs/img/flow_stress_profile.png
set terminal pngcairo size 700,700 font "Sans,11"
set output "docs/img/flow_stress_profile.png"
set datafile separator ","
file = "docs/data/flow/stress_profile.csv"
set grid
set xlabel "{/Symbol s}_{zz} [mg/d^2]"
set ylabel "z [d]"
set key top right
set title "lattice column, 12 layers on a glued base"
plot file skip 1 using 2:1 w p pt 7 ps 1.5 lc rgb "#1f77b4" title "coarse-grained (slabs of height d)", \
     [0:12] (12 - x) w l lw 2 lc rgb "#d62728" title "{/Symbol r}_{bulk} g (H d - z)"
