// Options and report of loading a checkpoint into a module (torch-free).
#ifndef FORESIGHT_POLICY_WEIGHTS_LOAD_OPTIONS_H_
#define FORESIGHT_POLICY_WEIGHTS_LOAD_OPTIONS_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace foresight::weights {

struct LoadOptions {
  // Fail when a module tensor is missing from the checkpoint or a checkpoint tensor has no
  // place in the module. Wrongly shaped tensors always fail.
  bool strict = true;
  // Checkpoint tensors (foresight names after layout mapping; '*' matches any run of
  // characters) that may be left unused, each reported as a note.
  std::vector<std::string> ignore_unexpected;
  // Module tensors that may keep their initial values when the checkpoint lacks them.
  std::vector<std::string> allow_missing;
  // When the file holds both lm_head and embed_tokens but the module has no lm_head, compare
  // their bytes and say in a note whether they are tied (reads the embedding twice).
  bool check_tied_lm_head = true;
  // Names listed per category in a mismatch error; the rest are counted.
  std::size_t max_listed = 25;
  // Drop each tensor's file pages after copying, so loading a 7 GB file does not keep 7 GB of
  // page cache charged to the process next to the model itself.
  bool release_pages = true;
};

struct LoadReport {
  std::string checkpoint;  // what was loaded, for messages
  std::string layout;
  std::int64_t loaded_tensors = 0;
  std::int64_t loaded_elements = 0;
  std::int64_t converted_tensors = 0;    // dtype differed from the module's and was converted
  std::vector<std::string> missing;      // module names absent from the checkpoint
  std::vector<std::string> unexpected;   // checkpoint keys (as in the file) with no module tensor
  std::vector<std::string> wrong_shape;  // "name: checkpoint [..] vs module [..]"
  std::vector<std::string> notes;        // tied / ignored tensors, conversions

  bool ok() const { return wrong_shape.empty() && missing.empty() && unexpected.empty(); }
  // Multi-line human-readable summary; each category truncated to `max_listed` names.
  std::string Describe(std::size_t max_listed = 25) const;
};

}  // namespace foresight::weights

#endif  // FORESIGHT_POLICY_WEIGHTS_LOAD_OPTIONS_H_
