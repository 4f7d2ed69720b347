# Plots for ACCURACY.md from the CSV files the accuracy benchmarks write.
#   gnuplot -e "data='DIR'; out='DIR'" accuracy.gp      (run by accuracy.sh)
set datafile separator ","
set datafile missing "NaN"
set terminal pngcairo size 900,600 font "DejaVu Sans,11" noenhanced
set key below
set grid xtics ytics mxtics mytics lc rgb "#dddddd"
set logscale xy
set format y "10^{%T}"
set terminal pngcairo size 900,600 font "DejaVu Sans,11" enhanced

# Ten distinguishable line colours (the defaults repeat after eight).
set linetype 1 lc rgb "#1f77b4"
set linetype 2 lc rgb "#ff7f0e"
set linetype 3 lc rgb "#2ca02c"
set linetype 4 lc rgb "#d62728"
set linetype 5 lc rgb "#9467bd"
set linetype 6 lc rgb "#8c564b"
set linetype 7 lc rgb "#e377c2"
set linetype 8 lc rgb "#7f7f7f"
set linetype 9 lc rgb "#bcbd22"
set linetype 10 lc rgb "#17becf"

prims = "sph cyl cone ring torus"
colors = "#1f77b4 #ff7f0e #2ca02c #d62728 #9467bd"

# ---- tessellation -----------------------------------------------------------------------------
set output out."/tessellation_area.png"
set title "Tessellation: relative area error against N (points measured, lines closed form)"
set xlabel "N (divisions per quarter circle)"
set ylabel "|A_N / A - 1|"
plot for [i=1:5] data."/tessellation.csv" using 2:(strcol(1) eq word(prims,i) ? abs($4) : NaN) \
       with points pt 7 ps 1 lc rgb word(colors,i) title word(prims,i), \
     for [i=1:5] data."/tessellation.csv" using 2:(strcol(1) eq word(prims,i) ? abs($5) : NaN) \
       with lines lw 1.5 lc rgb word(colors,i) notitle

set output out."/tessellation_deviation.png"
set title "Tessellation: maximum deviation from the surface / radius against N"
set ylabel "max distance / r"
plot for [i=1:5] data."/tessellation.csv" using 2:(strcol(1) eq word(prims,i) && $6 > 0 ? $6 : NaN) \
       with points pt 7 ps 1 lc rgb word(colors,i) title word(prims,i), \
     for [i=1:5] data."/tessellation.csv" using 2:(strcol(1) eq word(prims,i) && $6 > 0 ? $7 : NaN) \
       with lines lw 1.5 lc rgb word(colors,i) notitle

set output out."/tessellation_cost.png"
set title "Tessellation: time per primitive (solid) and with a 12-digit text round trip (dashed)"
set ylabel "ns per primitive"
set format y "10^{%T}"
plot for [i=1:5] data."/tessellation.csv" using 2:(strcol(1) eq word(prims,i) ? $8 : NaN) \
       with linespoints pt 7 ps 0.8 lw 1.5 lc rgb word(colors,i) title word(prims,i), \
     for [i=1:5] data."/tessellation.csv" using 2:(strcol(1) eq word(prims,i) ? $9 : NaN) \
       with lines dt 2 lw 1.5 lc rgb word(colors,i) notitle

# ---- colour -----------------------------------------------------------------------------------
set output out."/color_cct_pareto.png"
set title "cct -> xy: worst error against time per conversion"
set xlabel "ns per conversion"
set ylabel "max {/Symbol D}xy against the 1 nm integration"
set format x "10^{%T}"
set yrange [1e-7:1]
plot data."/cct_pareto.csv" using 2:($3 < 1e-7 ? 1e-7 : $3) with points pt 7 ps 1.5 lc rgb "#1f77b4" notitle, \
     data."/cct_pareto.csv" using 2:($3 < 1e-7 ? 1e-7 : $3):1 with labels offset char 0,1 font ",9" \
       noenhanced notitle
set autoscale y
set format x "% g"

set output out."/color_cct_T.png"
set title "cct -> xy: error against temperature (flat beyond 1e25 K up to {/Symbol \245})"
set xlabel "T (K)"
set format x "10^{%T}"
set xrange [1000:1e25]
set yrange [1e-8:1]
set key below noenhanced
plot for [i=2:10] data."/cct_error_vs_T.csv" using 1:i with lines lw 2 lt i title columnhead(i)
set autoscale x
set autoscale y
set key enhanced
set format x "% g"

set output out."/color_cspec.png"
set title "cspec -> xy: worst error against input spacing (Gaussians, FWHM 20-100 nm)"
set xlabel "input spacing (nm)"
set ylabel "max {/Symbol D}xy"
set key below noenhanced
plot for [i=2:5] data."/cspec_error_vs_spacing.csv" using 1:i with linespoints pt 7 lw 1.5 title columnhead(i)
set key enhanced

# ---- predicates -------------------------------------------------------------------------------
set output out."/predicates_range.png"
set title "orient3d: wrong signs against coordinate magnitude (near-coplanar input)"
set xlabel "log_{10} of the coordinate magnitude"
set ylabel "wrong signs (%)"
unset logscale
set logscale y
set yrange [0.01:200]
set format y "%g"
set format x "%g"
plot data."/predicates_range.csv" using 1:($2 > 0 ? $2 : 0.01) with linespoints pt 7 lw 1.5 title "plain doubles", \
     data."/predicates_range.csv" using 1:($3 > 0 ? $3 : 0.01) with linespoints pt 5 lw 1.5 title "exact expansions, no rescaling", \
     data."/predicates_range.csv" using 1:($4 > 0 ? $4 : 0.01) with linespoints pt 9 lw 1.5 title "library (rescaled): 0 everywhere (0 drawn at 0.01)"
set autoscale y

set output out."/predicates_cost.png"
set title "orient3d: time per call by input family"
set style data histogram
set style histogram clustered gap 1
set style fill solid 0.8 border -1
set boxwidth 0.9
set ylabel "ns per call"
set logscale y
set format y "10^{%T}"
unset xlabel
set xtics rotate by -20 noenhanced
plot data."/predicates.csv" using 4:xtic(1) title "plain doubles", \
     "" using 5 title "library (exact)", \
     "" using 6 title "GMP rationals"

set key noenhanced
set output out."/numbers.png"
set title "Number parsing: time per number (all three correctly rounded except naive)"
plot data."/numbers.csv" using 2:xtic(1) title "std::from_chars (syntax::parse_float)", \
     "" using 3 title "glibc strtod", \
     "" using 4 title "naive digits x 10^e"
set key enhanced
set style data lines
set xtics norotate

# ---- transforms -------------------------------------------------------------------------------
set output out."/transform_drift.png"
set title "Array instance k of -a n -rz 1: error against the exact rotation"
set xlabel "k"
set ylabel "max matrix-entry error"
set logscale xy
set format x "10^{%T}"
plot data."/transform_drift.csv" using 1:2 with linespoints pt 7 lw 1.5 title "incremental product", \
     data."/transform_drift.csv" using 1:3 with linespoints pt 5 lw 1.5 title "direct (library); 1e-18 = exact", \
     data."/transform_drift.csv" using 1:(2*$1*2**-53) with lines dt 2 title "2 k u"
