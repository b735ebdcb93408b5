# fig3_bed_expansion.gp: Figure 3 of the paper, bed expansion against Richardson-Zaki
# Written by `lfb plot`; it reads fig3_bed_expansion.dat in this folder. Restyle it, then run it here: gnuplot fig3_bed_expansion.gp
set encoding utf8
do for [format in "svg png"] {
  if (format eq "svg") {
    set terminal svg size 800,600 dynamic enhanced font "Sans,12" background rgb "white"
  } else {
    set terminal pngcairo size 1000,750 enhanced font "Sans,13" background rgb "white"
  }
  set output "fig3_bed_expansion.".format
  set bmargin 3.9
  set label 80 "the runs' builds are not known (no point_*/seed_*/summary.json)" at screen 0.005, screen 0.006 offset 0, 0 left front noenhanced font ",8" tc rgb "#5d6d7e"
  set grid lc rgb "#d0d0d0"
  set key box opaque samplen 2
  set mxtics
  set mytics
  set title "Figure 3 of the paper: bed expansion, u_{sf} vs. ε_L - DEM against Richardson-Zaki (n = 2.39)"
  set xlabel "liquid volume fraction ε_L [-]"
  set ylabel "liquid superficial velocity u_{sf} [m/s]"
  set key top left
  set xrange [*:1]
  set yrange [0:*]
  plot "fig3_bed_expansion.dat" index 1 using 1:4:5 with filledcurves fs transparent solid 0.2 noborder lc rgb "#5d6d7e" title "references with the wall, 4 of 7 in range", \
       "" index 0 using 1:3:2 with xerrorbars pt 7 ps 1.3 lw 1.5 lc rgb "#1f4e9c" title "DEM (± 1 standard error)", \
       "" index 1 using 1:2 with lines lw 2 lc rgb "#c0392b" title "Richardson-Zaki, v_∞ = v_t = 0.540 m/s", \
       "" index 1 using 1:3 with lines lw 2 dt 2 lc rgb "#1e8449" title "Richardson-Zaki, v_∞ = v_t 10^{-d/D_c} = 0.341 m/s"
  set output
}
