# foresight_bench: episode runner, sweeps, reports; micro/ holds Google Benchmark targets.
foresight_add_subdirs()
