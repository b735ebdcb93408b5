# fig4a_granular_temperature.gp: Figure 4A of the paper, granular temperature
# Written by `lfb plot`; it reads fig4a_granular_temperature.dat in this folder. Restyle it, then run it here: gnuplot fig4a_granular_temperature.gp
set encoding utf8
do for [format in "svg png"] {
  if (format eq "svg") {
    set terminal svg size 800,600 dynamic enhanced font "Sans,12" background rgb "white"
  } else {
    set terminal pngcairo size 1000,750 enhanced font "Sans,13" background rgb "white"
  }
  set output "fig4a_granular_temperature.".format
  set bmargin 3.9
  set label 80 "the runs' builds are not known (no point_*/seed_*/summary.json)" at screen 0.005, screen 0.006 offset 0, 0 left front noenhanced font ",8" tc rgb "#5d6d7e"
  set grid lc rgb "#d0d0d0"
  set key box opaque samplen 2
  set mxtics
  set mytics
  set title "Figure 4A of the paper: granular temperature θ vs. solid volume fraction ε_s"
  set xlabel "solid volume fraction ε_s [-]"
  set ylabel "granular temperature θ [m^2/s^2]"
  set key top right
  set yrange [0:*]
  set offsets 0, 0, graph 0.25, 0
  plot "fig4a_granular_temperature.dat" using 1:3:2:4 with xyerrorbars pt 7 ps 1.3 lw 1.5 lc rgb "#1f4e9c" title "DEM, θ = <|v - v̄_{cell}|^2>/3 (Eq. 4)", \
       "" using 1:5 with linespoints pt 6 ps 1 dt 2 lw 1.2 lc rgb "#c0392b" title "axial component", \
       "" using 1:7 with linespoints pt 4 ps 1 dt 3 lw 1.2 lc rgb "#1e8449" title "radial component"
  set output
}
