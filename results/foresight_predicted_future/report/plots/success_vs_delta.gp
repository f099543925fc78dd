set terminal pngcairo size 1280,760 font 'DejaVu Sans,10'
set output 'results/foresight_predicted_future/report/plots/success_vs_delta.png'
set grid
set key inside bottom left box opaque
set termoption noenhanced
set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05
set multiplot layout 2,2 title 'Success rate vs latency'
set xlabel 'latency Δ (control steps)'
set ylabel 'success rate (%)'
set yrange [0:100]
set title 'libero_spatial' noenhanced
plot 'results/foresight_predicted_future/report/plots/success_vs_delta.dat' index 0 using 3:4 with linespoints lw 2 pt 5 title 'Ours' noenhanced, 'results/foresight_predicted_future/report/plots/success_vs_delta.dat' index 1 using 3:4 with linespoints lw 2 pt 6 title '+Sched' noenhanced
set title 'libero_object' noenhanced
plot 'results/foresight_predicted_future/report/plots/success_vs_delta.dat' index 2 using 3:4 with linespoints lw 2 pt 5 title 'Ours' noenhanced, 'results/foresight_predicted_future/report/plots/success_vs_delta.dat' index 3 using 3:4 with linespoints lw 2 pt 6 title '+Sched' noenhanced
set title 'libero_goal' noenhanced
plot 'results/foresight_predicted_future/report/plots/success_vs_delta.dat' index 4 using 3:4 with linespoints lw 2 pt 5 title 'Ours' noenhanced, 'results/foresight_predicted_future/report/plots/success_vs_delta.dat' index 5 using 3:4 with linespoints lw 2 pt 6 title '+Sched' noenhanced
unset multiplot
