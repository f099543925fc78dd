#include "bench/latency/latency_table.h"

#include <algorithm>
#include <sstream>

#include "core/format.h"

namespace foresight::latency {

std::string LatencyMarkdown(const LatencyReport& r) {
  std::ostringstream s;
  s << "# " << r.title << "\n\n";
  s << "- device: **" << r.device_name << "**\n";
  if (!r.machine_note.empty()) s << "- machine: " << r.machine_note << "\n";
  for (const auto& line : r.setup) s << "- " << line << "\n";
  s << "- command: `" << r.command << "`\n\n";
  s << "Reaction time = one full inference (VLM + action expert); with the VLM skipped (the "
       "scheduling optimisation: the expert denoises again on a cached prefix) it is one action-"
       "expert call. Control frequency = 1000 / reaction time. Medians after warm-up.\n\n";
  s << "| Method | dtype | ViT (ms) | LLM (ms) | Action Expert (ms) | Total (ms) | Reaction Time "
       "(ms) | Control Frequency (Hz) | Reaction, VLM skipped (ms) | Control Frequency, VLM "
       "skipped (Hz) | Peak GPU mem (GiB) | Speed-up vs "
    << (r.rows.empty() ? "" : r.rows[r.baseline_row].method) << " |\n";
  s << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  const double base = r.rows.empty() ? 0.0 : r.rows[r.baseline_row].total_ms;
  for (const auto& row : r.rows) {
    s << "| " << row.method << " | " << row.dtype << " | " << FormatNumber("%.2f", row.vit_ms)
      << " | " << FormatNumber("%.2f", row.llm_ms) << " | " << FormatNumber("%.2f", row.expert_ms)
      << " | " << FormatNumber("%.2f", row.total_ms) << " | "
      << FormatNumber("%.2f", row.reaction_ms()) << " | "
      << FormatNumber("%.1f", 1e3 / row.reaction_ms()) << " | "
      << FormatNumber("%.2f", row.skipped_reaction_ms()) << " | "
      << FormatNumber("%.1f", 1e3 / row.skipped_reaction_ms()) << " | "
      << (row.peak_gib > 0 ? FormatNumber("%.2f", row.peak_gib) : std::string("-")) << " | "
      << FormatNumber("%.2fx", base / row.total_ms) << " |\n";
  }
  // The headline ratios of the targets: all optimisations against naive and the peer.
  const LatencyRow* opt = nullptr;
  const LatencyRow* peer = nullptr;
  for (const auto& row : r.rows) {
    if (row.profile_key == "optimized") opt = &row;
    if (row.spec == "python eager") peer = &row;
  }
  if (opt != nullptr && !r.rows.empty()) {
    s << "\nAll optimisations (" << opt->dtype << "): total " << FormatNumber("%.2f", opt->total_ms)
      << " ms, action expert " << FormatNumber("%.2f", opt->expert_ms) << " ms; "
      << FormatNumber("%.2fx", base / opt->total_ms) << " faster than "
      << r.rows[r.baseline_row].method;
    if (peer != nullptr) {
      s << ", " << FormatNumber("%.2fx", peer->total_ms / opt->total_ms) << " faster than "
        << peer->method;
    }
    s << ".\n";
  }
  s << "\nEngine spec per row (`foresight model forward --engine SPEC`, "
       "`DeviceOptions::engine`):\n\n";
  for (const auto& row : r.rows) {
    s << "- " << row.method << ": `" << row.spec << "`";
    if (!row.notes.empty()) s << " (" << row.notes << ")";
    s << "\n";
  }
  // Physical floor against the fastest measured row of the floor's dtype.
  const LatencyRow* best = nullptr;
  for (const auto& row : r.rows) {
    if (row.dtype == r.floor_dtype && row.spec != "python eager" &&
        (best == nullptr || row.total_ms < best->total_ms)) {
      best = &row;
    }
  }
  s << "\n## Physical floor (" << r.floor_dtype << ")\n\n";
  s << "Measured on this device in this run: "
    << FormatNumber("%.1f", r.rates.matmul_flops_per_s / 1e12) << " TFLOP/s (" << r.rates.matmul_n
    << "^3 matmul, " << r.floor_dtype << "), "
    << FormatNumber("%.1f", r.rates.copy_bytes_per_s / 1e9) << " GB/s copy bandwidth ("
    << FormatNumber("%.0f", r.rates.copy_mib)
    << " MiB device copy, read + write). Floor = max(FLOPs / rate, bytes / bandwidth); bytes are "
       "weights read once per use plus KV-cache reads (activations not counted), so the floor is "
       "a lower bound.\n\n";
  s << "| Component | GFLOP | MB moved | Floor (ms) | Best measured (ms) | Measured / floor |\n";
  s << "|---|---:|---:|---:|---:|---:|\n";
  struct Part {
    const char* name;
    const ComponentCost* c;
    double measured;
  };
  ComponentCost total{r.cost.vit.flops + r.cost.llm.flops + r.cost.expert.flops,
                      r.cost.vit.bytes + r.cost.llm.bytes + r.cost.expert.bytes};
  const double sum_floor =
      FloorMs(r.cost.vit, r.rates) + FloorMs(r.cost.llm, r.rates) + FloorMs(r.cost.expert, r.rates);
  Part parts[] = {{"ViT", &r.cost.vit, best ? best->vit_ms : 0.0},
                  {"LLM (prefix)", &r.cost.llm, best ? best->llm_ms : 0.0},
                  {"Action expert (all steps)", &r.cost.expert, best ? best->expert_ms : 0.0}};
  for (const auto& p : parts) {
    const double f = FloorMs(*p.c, r.rates);
    s << "| " << p.name << " | " << FormatNumber("%.2f", p.c->flops / 1e9) << " | "
      << FormatNumber("%.1f", p.c->bytes / 1e6) << " | " << FormatNumber("%.3f", f) << " | "
      << FormatNumber("%.2f", p.measured) << " | " << FormatNumber("%.1fx", p.measured / f)
      << " |\n";
  }
  s << "| Total (sum of per-component floors) | " << FormatNumber("%.2f", total.flops / 1e9)
    << " | " << FormatNumber("%.1f", total.bytes / 1e6) << " | " << FormatNumber("%.3f", sum_floor)
    << " | " << FormatNumber("%.2f", best ? best->total_ms : 0.0) << " | "
    << FormatNumber("%.1fx", (best ? best->total_ms : 0.0) / sum_floor) << " |\n";
  if (best != nullptr) s << "\nBest measured row: " << best->method << ".\n";
  return s.str();
}

std::string DeviceProfileYaml(const LatencyReport& r, const std::string& device_id) {
  std::ostringstream s;
  s << "# Device latency profile measured by `foresight bench latency` (see orin_30w.yaml for the\n"
       "# format). Written from the bench output; re-run the command below to refresh it.\n";
  s << "device: " << device_id << "\n";
  s << "description: \"" << r.device_name << "\"\n";
  s << "source: \"" << r.command << "\"\n";
  s << "paths:\n";
  for (const auto& row : r.rows) {
    if (row.profile_key.empty()) continue;
    s << "  " << row.profile_key << ": {vit_ms: " << FormatNumber("%.3f", row.vit_ms)
      << ", llm_ms: " << FormatNumber("%.3f", row.llm_ms)
      << ", expert_ms: " << FormatNumber("%.3f", row.expert_ms) << ", total_ms: "
      << FormatNumber("%.3f",
                      std::max(row.total_ms, row.vit_ms + row.llm_ms + row.expert_ms - 0.999))
      << "}\n";
  }
  return s.str();
}

}  // namespace foresight::latency
