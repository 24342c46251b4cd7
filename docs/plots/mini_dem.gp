# docs/plots/mini_dem.gp: the profiles of the mini DEM's 2D cohesive incline (docs/embedding.md).
# Run from the repository root:  gnuplot docs/plots/mini_dem.gp
# Input:  docs/data/mini_dem_profiles_nc10.csv, docs/data/mini_dem_profiles_nc20.csv
#         docs/data/mini_dem_series_nc10.csv, docs/data/mini_dem_series_nc20.csv
#         (examples/mini_dem: `mini_dem --adhesion 10 OUT` and `mini_dem --adhesion 20 OUT`,
#         each OUT/mini_dem_profiles.csv and OUT/mini_dem_series.csv copied with its suffix)
# Output: docs/plots/mini_dem_profiles.png, docs/plots/mini_dem_series.png
set terminal pngcairo size 1200,800 font "Sans,11"
set datafile separator ","
a = "docs/data/mini_dem_profiles_nc10.csv"
b = "docs/data/mini_dem_profiles_nc20.csv"
ca = "#1f77b4"; cb = "#d62728"
tan_theta = tan(22 * pi / 180)
set output "docs/plots/mini_dem_profiles.png"
set multiplot layout 2,3 title "2D incline, {/Symbol q} = 22°, hysteretic Hookean-DMT (k_n = 2·10^4 mg/d, k'_n = 2k_n, Q = 0.94), 1000 grains"
set grid
set ylabel "z [d]"
set yrange [0:*]
set key bottom right
# only the slabs that hold grains
ok(phi, v) = phi > 0.3 ? v : 1/0
set xlabel "v_x [(gd)^{1/2}]"
plot a skip 1 u (ok($2,$3)):1 w lp pt 7 ps 0.6 lc rgb ca t "N_c = 10 mg", \
     b skip 1 u (ok($2,$3)):1 w lp pt 5 ps 0.6 lc rgb cb t "N_c = 20 mg"
set xlabel "solid fraction {/Symbol f} (area)"
plot a skip 1 u (ok($2,$2)):1 w lp pt 7 ps 0.6 lc rgb ca t "N_c = 10 mg", \
     b skip 1 u (ok($2,$2)):1 w lp pt 5 ps 0.6 lc rgb cb t "N_c = 20 mg"
set xlabel "u_{rms} [(gd)^{1/2}]"
set key top left
plot a skip 1 u (ok($2,$4)):1 w lp pt 7 ps 0.6 lc rgb ca t "N_c = 10 mg", \
     b skip 1 u (ok($2,$4)):1 w lp pt 5 ps 0.6 lc rgb cb t "N_c = 20 mg"
set xlabel "{/Symbol s}_{zz} [mg/d]"
set key top right
plot a skip 1 u (ok($2,$5)):1 w p pt 7 ps 0.8 lc rgb ca t "{/Symbol s}_{zz}, N_c = 10", \
     a skip 1 u (ok($2,$8)):1 w l lw 2 lc rgb "black" t "weight above × cos {/Symbol q}", \
     b skip 1 u (ok($2,$5)):1 w p pt 5 ps 0.8 lc rgb cb t "{/Symbol s}_{zz}, N_c = 20"
set xlabel "{/Symbol m} = -{/Symbol s}_{xz}/{/Symbol s}_{zz}"
set xrange [0.2:0.6]
set arrow 1 from tan_theta, graph 0 to tan_theta, graph 1 nohead lw 2 dt 2 lc rgb "black"
set key bottom left
plot a skip 1 u (ok($2,$9)):1 w lp pt 7 ps 0.6 lc rgb ca t "N_c = 10 mg", \
     b skip 1 u (ok($2,$9)):1 w lp pt 5 ps 0.6 lc rgb cb t "N_c = 20 mg", \
     NaN w l lw 2 dt 2 lc rgb "black" t "tan {/Symbol q}"
unset arrow 1
set xrange [*:*]
set xlabel "inertial number I"
set key bottom right
set logscale x
plot a skip 1 u (ok($2,$11)):1 w lp pt 7 ps 0.6 lc rgb ca t "N_c = 10 mg", \
     b skip 1 u (ok($2,$11)):1 w lp pt 5 ps 0.6 lc rgb cb t "N_c = 20 mg"
unset logscale x
unset multiplot

set output "docs/plots/mini_dem_series.png"
set terminal pngcairo size 800,450 font "Sans,11"
set multiplot layout 1,2 title "progress lines of the same runs"
set yrange [0:*]
set xlabel "t [(d/g)^{1/2}]"
set ylabel "mean v_x [(gd)^{1/2}]"
set key top left
plot "docs/data/mini_dem_series_nc10.csv" skip 1 u 1:4 w l lw 2 lc rgb ca t "N_c = 10 mg", \
     "docs/data/mini_dem_series_nc20.csv" skip 1 u 1:4 w l lw 2 lc rgb cb t "N_c = 20 mg"
set ylabel "contacts"
plot "docs/data/mini_dem_series_nc10.csv" skip 1 u 1:3 w l lw 2 lc rgb ca t "N_c = 10 mg", \
     "docs/data/mini_dem_series_nc20.csv" skip 1 u 1:3 w l lw 2 lc rgb cb t "N_c = 20 mg"
unset multiplot
