#include "policy/weights/load_options.h"

#include "core/error.h"

namespace foresight::weights {
namespace {

void AppendList(std::string& out, const char* title, const std::vector<std::string>& items,
                std::size_t max_listed) {
  if (items.empty()) return;
  out += StrCat("\n  ", title, " (", items.size(), "):");
  for (std::size_t i = 0; i < items.size() && i < max_listed; ++i) out += "\n    " + items[i];
  if (items.size() > max_listed)
    out += StrCat("\n    ... and ", items.size() - max_listed, " more");
}

}  // namespace

std::string LoadReport::Describe(std::size_t max_listed) const {
  std::string out = StrCat(checkpoint, " (layout ", layout, "): ", loaded_tensors, " tensors, ",
                           loaded_elements, " elements loaded");
  if (converted_tensors > 0)
    out += StrCat(", ", converted_tensors, " converted to the module dtype");
  AppendList(out, "missing from the checkpoint", missing, max_listed);
  AppendList(out, "unexpected in the checkpoint", unexpected, max_listed);
  AppendList(out, "wrong shape", wrong_shape, max_listed);
  AppendList(out, "notes", notes, max_listed);
  return out;
}

}  // namespace foresight::weights
