set terminal pngcairo size 1000,400 font 'DejaVu Sans,10'
set output '/tmp/ci_clone/out/default/plots/confidence_episode.png'
set grid
set key outside right top box
set termoption noenhanced
set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05
set title 'libero_10/00_soup_and_sauce_in_basket (init 0, Δ=9): confidence over time, VLM calls marked' noenhanced
set xlabel 'control step'
set ylabel 'confidence κ of the chunk in use'
plot '/tmp/ci_clone/out/default/plots/confidence_episode.dat' index 0 using 1:2 with steps lw 2 title 'confidence', '/tmp/ci_clone/out/default/plots/confidence_episode.dat' index 1 using 1:2 with impulses lw 1 lc rgb 'red' notitle, '/tmp/ci_clone/out/default/plots/confidence_episode.dat' index 1 using 1:2 with points pt 7 ps 1 lc rgb 'red' title 'VLM call', -1 with lines dt 2 lc rgb 'black' title 'θ'
