# fig4b_granular_pressure.gp: Figure 4B of the paper, granular pressure
# Written by `lfb plot`; it reads fig4b_granular_pressure.dat in this folder. Restyle it, then run it here: gnuplot fig4b_granular_pressure.gp
set encoding utf8
do for [format in "svg png"] {
  if (format eq "svg") {
    set terminal svg size 800,1000 dynamic enhanced font "Sans,12" background rgb "white"
  } else {
    set terminal pngcairo size 1000,1250 enhanced font "Sans,13" background rgb "white"
  }
  set output "fig4b_granular_pressure.".format
  set bmargin 3.9
  set label 80 "the runs' builds are not known (no point_*/seed_*/summary.json)" at screen 0.005, screen 0.006 offset 0, 0 left front noenhanced font ",8" tc rgb "#5d6d7e"
  set grid lc rgb "#d0d0d0"
  set key box opaque samplen 2
  set mxtics
  set mytics
  set multiplot layout 2,1 title "Figure 4B of the paper: granular pressure vs. solid volume fraction ε_s - DEM against the models"
  set title "everything, on one linear scale (as the paper draws it)"
  set xlabel "solid volume fraction ε_s [-]"
  set ylabel "granular pressure P_s [Pa]"
  set key top left
  set yrange [0:*]
  set offsets 0, 0, graph 0.45, 0
  plot "fig4b_granular_pressure.dat" using 1:3:2:4 with xyerrorbars pt 7 ps 1.3 lw 1.5 lc rgb "#1f4e9c" title "DEM, direct: Σ impulse / (T π D_c h_e)", \
       "" using 1:5:2:6 with xyerrorbars pt 6 ps 1.2 lw 1 lc rgb "#1f4e9c" title "DEM, direct: collisional part", \
       "" using 1:9:2:10 with xyerrorbars pt 5 ps 1.2 lw 1.5 lc rgb "#7d3c98" title "DEM, Eq. 19: m v̄ (1+e) f_{p-w} / (π D_c h_e)", \
       "" using 1:13 with linespoints pt 4 ps 0.8 lw 2 lc rgb "#c0392b" title "Batchelor (Eqs. 1-2)", \
       "" using 1:15 with linespoints pt 8 ps 0.8 lw 2 dt 2 lc rgb "#1e8449" title "Ding-Gidaspow (Eq. 3) (g_0 Bagnold)", \
       "" using 1:17 with linespoints pt 12 ps 0.8 lw 2 dt 4 lc rgb "#d68910" title "Wang-Ge (Eq. 6) (g_0 Bagnold)"
  set title "the same up to 6.77 Pa: the collisional part, Eq. 19, Ding-Gidaspow and Wang-Ge"
  unset key
  set yrange [0:6.77302]
  set offsets 0, 0, 0, 0
  plot "fig4b_granular_pressure.dat" using 1:3:2:4 with xyerrorbars pt 7 ps 1.3 lw 1.5 lc rgb "#1f4e9c" title "DEM, direct: Σ impulse / (T π D_c h_e)", \
       "" using 1:5:2:6 with xyerrorbars pt 6 ps 1.2 lw 1 lc rgb "#1f4e9c" title "DEM, direct: collisional part", \
       "" using 1:9:2:10 with xyerrorbars pt 5 ps 1.2 lw 1.5 lc rgb "#7d3c98" title "DEM, Eq. 19: m v̄ (1+e) f_{p-w} / (π D_c h_e)", \
       "" using 1:13 with linespoints pt 4 ps 0.8 lw 2 lc rgb "#c0392b" title "Batchelor (Eqs. 1-2)", \
       "" using 1:15 with linespoints pt 8 ps 0.8 lw 2 dt 2 lc rgb "#1e8449" title "Ding-Gidaspow (Eq. 3) (g_0 Bagnold)", \
       "" using 1:17 with linespoints pt 12 ps 0.8 lw 2 dt 4 lc rgb "#d68910" title "Wang-Ge (Eq. 6) (g_0 Bagnold)"
  unset multiplot
  set output
}
