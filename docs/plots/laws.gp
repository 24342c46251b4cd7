# docs/plots/laws.gp: the force curves of docs/models.md, from the CSV files of the example
# examples/laws_table.cpp. Rerun (from the repository root) with docs/plots/make_plots.sh, or:
#   gnuplot -e "data='DIR'; img='docs/img'" docs/plots/laws.gp
# where DIR holds the CSV files written by `laws_table DIR`.
if (!exists("data")) data = "build-docs/laws_table"
if (!exists("img")) img = "docs/img"

set datafile separator ","
set terminal pngcairo size 900,600 enhanced font "DejaVu Sans,12" linewidth 1.5
set grid lc rgb "#dddddd"
set key top left box opaque
set xzeroaxis lt 1 lc rgb "#888888"

green = "#1a9641"; blue = "#2b83ba"; red = "#d7191c"

# ---- Fig. S1, Hertzian-DMT ---------------------------------------------------------------
set output img."/fig_s1_dmt_hertz.png"
set title "Hertzian-DMT (SI Eq. 1, Fig. S1): forces without damping"
set xlabel "δ / δ_{eq}"
set ylabel "N / N_c   (positive = repulsive)"
set yrange [-1.3:3]
plot data."/fig_s1_dmt_hertz.csv" skip 1 using 2:3 with lines lw 2 lc rgb green \
       title "elastic  k_n δ^{3/2}", \
     "" skip 1 using 2:4 with lines lw 2 lc rgb blue title "adhesive  −N_c", \
     "" skip 1 using 2:5 with lines lw 2.5 lc rgb red title "total"

# ---- Hookean-JKR analogue ---------------------------------------------------------------
set output img."/fig_s1_jkr_hooke.png"
set title "Hookean-JKR (main text): forces without damping"
set yrange [*:*]
plot data."/fig_s1_jkr_hooke.csv" skip 1 using 2:3 with lines lw 2 lc rgb green \
       title "elastic  k_n δ", \
     "" skip 1 using 2:4 with lines lw 2 lc rgb blue title "adhesive  −(4 N_c k_n δ)^{1/2}", \
     "" skip 1 using 2:5 with lines lw 2.5 lc rgb red title "total"

# ---- hysteretic Hookean-DMT: the three lines ----------------------------------------------
set output img."/fig_s1_dmt_hooke_hysteretic.png"
set title "Hysteretic Hookean-DMT (SI 2, SI Eq. 2): the three lines, k'_n = 2 k_n"
set xlabel "δ k_n / N_c"
set key top left
plot data."/fig_s1_dmt_hooke_hysteretic.csv" skip 1 using 2:3 with lines lw 2 lc rgb green \
       title "loading  k_n δ", \
     "" skip 1 using 2:4 with lines lw 2 lc rgb red title "adhesive  k_n δ − N_c", \
     "" skip 1 using 2:5 with lines lw 1.5 dt 2 lc rgb blue \
       title "unloading line from δ_{max} = 2 δ_C  (unclipped)", \
     "" skip 1 using 2:6 with lines lw 3 lc rgb "black" \
       title "force after loading to 2 δ_C  (the clip)"

# ---- hysteretic loop along Fig. S2's path ------------------------------------------------
loop = data."/hysteretic_loop.csv"
stats loop skip 1 using ($3 > 0 ? $2 / $3 : NaN) name "DC" nooutput
delta_c = DC_max  # δ_C = N_c / (k'_n − k_n), from the file

set output img."/hysteretic_loop.png"
set title "Hysteretic Hookean-DMT: quasi-static path A B C D E F E H G I J D K L A (Fig. S2)"
set xlabel "δ / δ_C,   δ_C = N_c / (k'_n − k_n)"
set ylabel "N / N_c"
set key bottom right box opaque
set xrange [-0.05:3.05]
set yrange [-1.25:3.1]
px = 0; py = 0
# The example samples every segment with 100 steps: rows 0, 100, 200, ... (column 1) are the
# lettered points, rows 50, 150, ... the middles of the segments, where the arrows go. (The
# point letter is read only on lettered rows: gnuplot misreads an empty last CSV field.)
arrow_x(x, y, s) = (dx = x - px, dy = y - py, px = x, py = y, (int(s) % 100 == 50) ? x : NaN)
unit(d) = 0.16 * d / sqrt(dx * dx + dy * dy + 1e-30)
plot data."/fig_s1_dmt_hooke_hysteretic.csv" skip 1 using ($1 / delta_c):3 with lines \
       lw 1 dt 3 lc rgb green title "loading line", \
     "" skip 1 using ($1 / delta_c):4 with lines lw 1 dt 3 lc rgb red title "adhesive line", \
     loop skip 1 using 3:5 with lines lw 2.5 lc rgb blue title "the law along the path", \
     loop skip 1 using (arrow_x($3, $5, $1)):5:(unit(dx)):(unit(dy)) with vectors \
       head filled size screen 0.012,25 lw 2 lc rgb "black" notitle, \
     loop skip 1 using 3:(int($1) % 100 == 0 ? $5 : NaN) with points pt 7 ps 1.2 lc rgb "black" \
       notitle, \
     loop skip 1 using 3:(int($1) % 100 == 0 ? $5 : NaN):(strcol(9)) with labels \
       offset char 1.3,0.7 font "DejaVu Sans,13" notitle
