set terminal pngcairo size 1100,420 font 'DejaVu Sans,10'
set output '/tmp/ci_clone/out/default/plots/theta_ablation.png'
set grid
set key outside right top box
set termoption noenhanced
set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05
set multiplot layout 1,2 title 'Confidence threshold θ (foresight+sched)'
set xlabel 'θ'
set format x '%.2f'
set key below box
set ylabel 'success rate (%)'
set yrange [0:100]
plot '/tmp/ci_clone/out/default/plots/theta_ablation.dat' index 0 using 2:3 with linespoints lw 2 pt 7 title '+Sched Δ=5', 25 with lines dt 2 lw 2 title 'Ours w/o sched Δ=5'
set ylabel 'control frequency (chunks / s)'
set autoscale y
plot '/tmp/ci_clone/out/default/plots/theta_ablation.dat' index 0 using 2:4 with linespoints lw 2 pt 7 title '+Sched Δ=5', 2 with lines dt 2 lw 2 title 'Ours w/o sched Δ=5'
unset multiplot
