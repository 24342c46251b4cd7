# docs/plots/collision_work_precision.gp: work-precision of critical_velocity (docs/collision.md).
# Run from the repository root:  gnuplot docs/plots/collision_work_precision.gp
#   (or gnuplot -e "data='DIR'; img='IMGDIR'" docs/plots/collision_work_precision.gp for other folders)
# Input:  docs/data/collision_work_precision.csv (benchmarks/work_precision --out docs/data)
# Output: docs/img/collision_work_precision.png
if (!exists("data")) data = "docs/data"
if (!exists("img")) img = "docs/img"
set terminal pngcairo size 1500,1250 font "Sans,10"
set output img."/collision_work_precision.png"
set datafile separator ","
set logscale xy
set format x "10^{%T}"
set format y "10^{%T}"
set grid
set xrange [0.3:3000]
set yrange [1e-13:1]
file = data."/collision_work_precision.csv"
steppers = "rk2 rk4 rkf45 rkck rk8pd rk1imp rk2imp rk4imp bsimp msadams msbdf automatic"
laws = "jkr_hooke dmt_hertz hysteretic_r2"
titles = "Hookean-JKR Hertzian-DMT hysteretic(k'/k=2)"
qs = "1.2 10 100"
# colours and point types per stepper
array col[12] = ["#1f77b4","#ff7f0e","#2ca02c","#d62728","#9467bd","#8c564b","#e377c2","#7f7f7f","#bcbd22","#17becf","#000000","#aa0000"]
array pt[12] = [1,2,3,4,5,6,7,8,9,10,11,12]
clip(x) = (x < 1e-13 ? 1e-13 : x)
set multiplot layout 3,3 title "critical\\_velocity: relative error in v_c against CPU time (median), tolerances 1e-4 ... 1e-12"
do for [i=1:3] {
  do for [j=1:3] {
    L = word(laws, i)
    Q = word(qs, j) + 0
    set title sprintf("%s, Q = %g", word(titles, i), Q)
    set xlabel "CPU time per v_c [ms]"
    set ylabel "relative error in v_c"
    if (i == 1 && j == 1) { set key outside right top vertical font ",8" } else { unset key }
    plot for [k=1:12] file skip 1 using \
      ((strcol(1) eq L && $2 == Q && strcol(3) eq word(steppers,k) && strcol(6) eq "ok") ? 1e3*$10 : 1/0):(clip($8)) \
      with linespoints lc rgb col[k] pt pt[k] ps 0.8 title word(steppers,k)
  }
}
unset multiplot
