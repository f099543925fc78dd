// `foresight weights inspect FILE`: lists a safetensors checkpoint's tensors, dtypes, shapes,
// parameter counts and metadata without loading any tensor data.
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "app/command.h"
#include "core/error.h"
#include "policy/weights/layout.h"
#include "policy/weights/tensor_map.h"

namespace foresight::app {
namespace {

struct InspectArgs {
  std::string path;
  std::string filter;       // substring a tensor name must contain to be listed
  int group_depth = 0;      // > 0: also sum parameters per name prefix of this many parts
  bool no_tensors = false;  // print totals and metadata only
  std::size_t max_metadata_chars = 300;
};

std::string Prefix(const std::string& name, int depth) {
  size_t pos = 0;
  for (int i = 0; i < depth; ++i) {
    pos = name.find('.', pos);
    if (pos == std::string::npos) return name;
    ++pos;
  }
  return name.substr(0, pos - 1);
}

void RunInspect(const InspectArgs& args) {
  const weights::TensorMap map = weights::TensorMap::Open(args.path);
  const auto names = map.Names();
  auto layout_it = map.metadata().find(weights::kLayoutMetadataKey);
  const weights::Layout layout =
      weights::DetectLayout(names, layout_it == map.metadata().end() ? "" : layout_it->second);
  std::printf("checkpoint: %s\nlayout (detected): %s\n", map.Describe().c_str(),
              weights::LayoutName(layout));
  std::map<std::string, std::pair<std::int64_t, std::uint64_t>> by_dtype;  // params, bytes
  std::map<std::string, std::int64_t> by_group;
  std::int64_t total = 0;
  std::uint64_t total_bytes = 0;
  int listed = 0;
  for (const std::string& n : names) {
    const weights::TensorInfo& t = *map.Find(n).info;
    const std::int64_t numel = t.numel();
    total += numel;
    total_bytes += t.nbytes();
    by_dtype[weights::DTypeName(t.dtype)].first += numel;
    by_dtype[weights::DTypeName(t.dtype)].second += t.nbytes();
    if (args.group_depth > 0) by_group[Prefix(n, args.group_depth)] += numel;
    if (args.no_tensors || n.find(args.filter) == std::string::npos) continue;
    std::printf("  %-90s %-5s %-22s %14lld\n", n.c_str(), weights::DTypeName(t.dtype),
                weights::ShapeString(t.shape).c_str(), static_cast<long long>(numel));
    ++listed;
  }
  if (!args.filter.empty()) std::printf("(%d tensors match '%s')\n", listed, args.filter.c_str());
  std::printf("total: %zu tensors, %lld parameters (%.4f B), %.3f GB of tensor data\n",
              names.size(), static_cast<long long>(total), total / 1e9, total_bytes / 1e9);
  for (const auto& [dtype, pb] : by_dtype) {
    std::printf("  %-5s %14lld parameters  %.3f GB\n", dtype.c_str(),
                static_cast<long long>(pb.first), pb.second / 1e9);
  }
  if (!by_group.empty()) {
    std::printf("parameters by prefix (depth %d):\n", args.group_depth);
    for (const auto& [g, n] : by_group) {
      std::printf("  %-80s %14lld (%.2f M)\n", g.c_str(), static_cast<long long>(n), n / 1e6);
    }
  }
  std::printf("metadata: %zu entries\n", map.metadata().size());
  for (const auto& [k, v] : map.metadata()) {
    std::string shown = v.substr(0, args.max_metadata_chars);
    if (v.size() > shown.size()) shown += StrCat("... (", v.size(), " chars)");
    std::printf("  %s: %s\n", k.c_str(), shown.c_str());
  }
}

void AddWeightsCommand(CLI::App& root) {
  CLI::App* weights = root.add_subcommand("weights", "Inspect safetensors checkpoints");
  weights->require_subcommand(1);
  auto args = std::make_shared<InspectArgs>();
  CLI::App* inspect = weights->add_subcommand(
      "inspect", "List tensors (name, dtype, shape, parameters), totals and metadata");
  inspect
      ->add_option("file", args->path,
                   "a .safetensors file, a *.safetensors.index.json or a checkpoint directory")
      ->required();
  inspect->add_option("--filter", args->filter, "list only tensors whose name contains this");
  inspect->add_option("--group-depth", args->group_depth,
                      "also sum parameters per name prefix of this many dot-separated parts");
  inspect->add_flag("--no-tensors", args->no_tensors, "print totals and metadata only");
  inspect->add_option("--max-metadata-chars", args->max_metadata_chars,
                      "truncate metadata values to this many characters");
  inspect->callback([args] { RunInspect(*args); });
}

}  // namespace

FORESIGHT_REGISTER_COMMAND(AddWeightsCommand);

}  // namespace foresight::app
