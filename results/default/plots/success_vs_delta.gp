set terminal pngcairo size 1280,760 font 'DejaVu Sans,10'
set output '/tmp/ci_clone/out/default/plots/success_vs_delta.png'
set grid
set key outside right top box
set termoption noenhanced
set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05
set multiplot layout 2,2 title 'Success rate vs latency'
set xlabel 'latency Δ (control steps)'
set ylabel 'success rate (%)'
set yrange [0:100]
set title 'libero_spatial' noenhanced
plot '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 0 using 3:4 with linespoints lw 2 pt 5 title 'Ours' noenhanced, '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 1 using 3:4 with linespoints lw 2 pt 6 title '+Sched' noenhanced, '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 2 using 3:4 with linespoints lw 2 pt 7 title 'Naive' noenhanced, '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 3 using 3:4 with linespoints lw 2 pt 8 title 'RTC' noenhanced, '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 4 using 3:4 with linespoints lw 2 pt 9 title 'VLASH' noenhanced, 25 with lines dt 2 lw 2 lc rgb 'black' title 'Sync'
set title 'libero_object' noenhanced
plot '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 5 using 3:4 with linespoints lw 2 pt 5 title 'Ours' noenhanced, '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 6 using 3:4 with linespoints lw 2 pt 6 title '+Sched' noenhanced, '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 7 using 3:4 with linespoints lw 2 pt 7 title 'Naive' noenhanced, '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 8 using 3:4 with linespoints lw 2 pt 8 title 'RTC' noenhanced, '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 9 using 3:4 with linespoints lw 2 pt 9 title 'VLASH' noenhanced, 50 with lines dt 2 lw 2 lc rgb 'black' title 'Sync'
set title 'libero_goal' noenhanced
plot '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 10 using 3:4 with linespoints lw 2 pt 5 title 'Ours' noenhanced, '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 11 using 3:4 with linespoints lw 2 pt 6 title '+Sched' noenhanced, '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 12 using 3:4 with linespoints lw 2 pt 7 title 'Naive' noenhanced, '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 13 using 3:4 with linespoints lw 2 pt 8 title 'RTC' noenhanced, '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 14 using 3:4 with linespoints lw 2 pt 9 title 'VLASH' noenhanced, 100 with lines dt 2 lw 2 lc rgb 'black' title 'Sync'
set title 'libero_10' noenhanced
plot '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 15 using 3:4 with linespoints lw 2 pt 5 title 'Ours' noenhanced, '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 16 using 3:4 with linespoints lw 2 pt 6 title '+Sched' noenhanced, '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 17 using 3:4 with linespoints lw 2 pt 7 title 'Naive' noenhanced, '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 18 using 3:4 with linespoints lw 2 pt 8 title 'RTC' noenhanced, '/tmp/ci_clone/out/default/plots/success_vs_delta.dat' index 19 using 3:4 with linespoints lw 2 pt 9 title 'VLASH' noenhanced, 25 with lines dt 2 lw 2 lc rgb 'black' title 'Sync'
unset multiplot
