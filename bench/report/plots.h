// gnuplot-driven PNG plots for reports (see report.h for the list).
#ifndef FORESIGHT_BENCH_REPORT_PLOTS_H_
#define FORESIGHT_BENCH_REPORT_PLOTS_H_

#include <optional>
#include <string>
#include <vector>

#include "bench/records/episode_record.h"
#include "bench/report/report.h"

namespace foresight {

// Writes <plot_dir>/<name>.dat, .gp and (when gnuplot runs) .png for every plot that has data;
// appends written paths to out.files and problems to out.warnings.
void WritePlots(const std::vector<EpisodeRecord>& main_records,
                const std::vector<EpisodeRecord>& all_records,
                const std::optional<SweepConfig>& config, const std::string& plot_dir,
                const ReportOptions& options, ReportOutputs& out);

}  // namespace foresight

#endif  // FORESIGHT_BENCH_REPORT_PLOTS_H_
