# fig5_collision_frequency.gp: Figure 5 of the paper, wall collision frequency
# Written by `lfb plot`; it reads fig5_collision_frequency.dat in this folder. Restyle it, then run it here: gnuplot fig5_collision_frequency.gp
set encoding utf8
do for [format in "svg png"] {
  if (format eq "svg") {
    set terminal svg size 800,600 dynamic enhanced font "Sans,12" background rgb "white"
  } else {
    set terminal pngcairo size 1000,750 enhanced font "Sans,13" background rgb "white"
  }
  set output "fig5_collision_frequency.".format
  set bmargin 3.9
  set label 80 "the runs' builds are not known (no point_*/seed_*/summary.json)" at screen 0.005, screen 0.006 offset 0, 0 left front noenhanced font ",8" tc rgb "#5d6d7e"
  set grid lc rgb "#d0d0d0"
  set key box opaque samplen 2
  set mxtics
  set mytics
  set title "Figure 5 of the paper: particle-wall collision frequency f_{p-w} vs. solid volume fraction ε_s"
  set xlabel "solid volume fraction ε_s [-]"
  set ylabel "side-wall collision frequency f_{p-w} [1/s]"
  set key top left
  set yrange [0:*]
  set offsets 0, 0, graph 0.2, 0
  plot "fig5_collision_frequency.dat" using 1:3:2:4 with xyerrorbars pt 7 ps 1.3 lw 1.5 lc rgb "#1f4e9c" title "DEM, every collision", \
       "" using 1:5:2:6 with xyerrorbars pt 5 ps 1.2 lw 1.5 lc rgb "#c0392b" title "DEM, impact speed above 5 mm/s"
  set output
}
