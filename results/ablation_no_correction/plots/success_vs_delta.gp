set terminal pngcairo size 720,380 font 'DejaVu Sans,10'
set output '/work/main/results/ablation_no_correction/plots/success_vs_delta.png'
set grid
set key inside bottom left box opaque
set termoption noenhanced
set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05
set multiplot layout 1,1 title 'Success rate vs latency'
set xlabel 'latency Δ (control steps)'
set ylabel 'success rate (%)'
set yrange [0:100]
set title 'libero_spatial' noenhanced
plot '/work/main/results/ablation_no_correction/plots/success_vs_delta.dat' index 0 using 3:4 with linespoints lw 2 pt 5 title 'Ours' noenhanced
unset multiplot
