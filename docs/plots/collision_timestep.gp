# docs/plots/collision_timestep.gp: explicit velocity-Verlet time-step study (docs/collision.md).
# Run from the repository root:  gnuplot docs/plots/collision_timestep.gp
#   (or gnuplot -e "data='DIR'; img='IMGDIR'" docs/plots/collision_timestep.gp for other folders)
# Input:  docs/data/collision_timestep.csv (benchmarks/timestep_study --out docs/data)
# Output: docs/img/collision_timestep.png
if (!exists("data")) data = "docs/data"
if (!exists("img")) img = "docs/img"
set terminal pngcairo size 1500,900 font "Sans,10"
set output img."/collision_timestep.png"
set datafile separator ","
set logscale xy
set format y "10^{%T}"
set grid
file = data."/collision_timestep.csv"
laws = "jkr_hooke dmt_hertz hysteretic_r2"
titles = "Hookean-JKR Hertzian-DMT hysteretic(k'/k=2)"
qs = "1.2 10 100"
array col[3] = ["#1f77b4","#d62728","#2ca02c"]
clip(x) = (x < 1e-7 ? 1e-7 : x)
maxe(a,b) = (a > b ? a : b)
set multiplot layout 2,3 title "velocity Verlet (kick-drift-kick, damping at u_{n+1/2}): error against dt = t_{el}/N and against CPU time"
do for [i=1:3] {
  L = word(laws, i)
  set title word(titles, i)
  set xlabel "N = t_{el}/dt"
  set ylabel "relative error"
  set xrange [4:2500]
  set yrange [1e-7:2]
  nlib = (i == 2 ? 500 : 100)
  set arrow 1 from nlib,1e-7 to nlib,2 nohead dt 3 lc rgb "gray40"
  set label 1 sprintf("t_{el}/%d (library)", nlib) at nlib*1.1,0.5 font ",8"
  if (i == 1) { set key bottom left font ",8" } else { unset key }
  plot 0.01 w l lc rgb "gray60" dt 2 notitle, \
    for [j=1:3] file skip 1 using ((strcol(1) eq L && $2 == word(qs,j)+0 && strcol(3) eq "ladder") ? $4 : 1/0):(clip(maxe($6,$7))) \
      w lp lc rgb col[j] pt 7 ps 0.6 title sprintf("Q = %s: restitution (2 v_c, 10 v_c)", word(qs,j)), \
    for [j=1:3] file skip 1 using ((strcol(1) eq L && $2 == word(qs,j)+0 && strcol(3) eq "ladder") ? $4 : 1/0):(clip($8)) \
      w lp lc rgb col[j] dt 2 pt 4 ps 0.6 title sprintf("Q = %s: v_c", word(qs,j))
  unset arrow 1
  unset label 1
}
do for [i=1:3] {
  L = word(laws, i)
  set title word(titles, i)." : cost"
  set xlabel "CPU time of the v_c bisection with Verlet [ms]"
  set ylabel "relative error in v_c"
  set xrange [0.01:100]
  set yrange [1e-7:2]
  unset key
  plot 0.01 w l lc rgb "gray60" dt 2 notitle, \
    for [j=1:3] file skip 1 using ((strcol(1) eq L && $2 == word(qs,j)+0 && strcol(3) eq "ladder") ? 1e3*$13 : 1/0):(clip($8)) \
      w lp lc rgb col[j] pt 4 ps 0.6 title sprintf("Q = %s", word(qs,j))
}
unset multiplot
