// Demonstration episodes as the training pipeline sees them (torch-free).
//
// The pipeline only needs, per frame: the two camera images, the 8-D proprio
// [ee_pos(3), ee_ori axis-angle(3), gripper_states(2)] and the 7-D action, plus one language
// instruction per episode. DemoSource hides where they come from: an in-memory fixture (tests)
// or LIBERO-layout HDF5 files (LoadHdf5Demos).
#ifndef FORESIGHT_POLICY_TRAIN_DEMO_SOURCE_H_
#define FORESIGHT_POLICY_TRAIN_DEMO_SOURCE_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/types.h"

namespace foresight::train {

struct DemoEpisode {
  std::string task;         // task identifier (file stem), for per-task splits
  std::string instruction;  // language instruction = the prompt
  std::vector<ImageU8> agentview;  // one per frame, HWC uint8
  std::vector<ImageU8> wrist;      // one per frame
  std::vector<Proprio> proprio;    // one per frame
  std::vector<Action> actions;     // one per frame: the action taken at that frame
  // One per frame, or empty: 1 where the executed action was not actions[t] (demos recorded
  // with action noise). A chunk's targets after such a frame are masked out of the loss.
  std::vector<std::uint8_t> perturbed;
  int length() const { return static_cast<int>(actions.size()); }
};

class DemoSource {
 public:
  virtual ~DemoSource() = default;
  virtual int num_episodes() const = 0;
  virtual const DemoEpisode& episode(int index) const = 0;
  // A hash of the data's content (episode lengths, instructions, actions, proprio, image
  // bytes sampled), hex; recorded as provenance in checkpoints.
  virtual std::string Fingerprint() const = 0;
};

// Episodes held in memory. Checks every episode's arrays have one entry per frame.
class InMemoryDemoSource : public DemoSource {
 public:
  explicit InMemoryDemoSource(std::vector<DemoEpisode> episodes);
  int num_episodes() const override { return static_cast<int>(episodes_.size()); }
  const DemoEpisode& episode(int index) const override { return episodes_.at(index); }
  std::string Fingerprint() const override { return fingerprint_; }

 private:
  std::vector<DemoEpisode> episodes_;
  std::string fingerprint_;
};

// Content hash used by InMemoryDemoSource (FNV-1a 64 over the episodes), hex.
std::string FingerprintEpisodes(const std::vector<DemoEpisode>& episodes);

// A subset of another source's episodes (the training or the held-out split).
std::vector<int> TrainEpisodes(const DemoSource& source, int held_out_per_task);
std::vector<int> HeldOutEpisodes(const DemoSource& source, int held_out_per_task);

// The *_demo.hdf5 files under `paths` (files or directories, recursive), sorted.
std::vector<std::string> FindDemoFiles(const std::vector<std::string>& paths);

// Reads LIBERO-layout files: data/demo_<i>/obs/{agentview_rgb, eye_in_hand_rgb, ee_pos, ee_ori,
// gripper_states} and data/demo_<i>/actions; the instruction from the attribute
// "language_instruction" (on data/ or the root) or problem_info's JSON; data/demo_<i>/perturbed
// when present (foresight's noisy demos). Images are flipped to
// top-row-first when the file's attribute "image_origin" says "bottom" (robosuite's raw layout).
// Files are read `threads` at a time; throws foresight::Error naming the file and dataset.
std::unique_ptr<DemoSource> LoadHdf5Demos(const std::vector<std::string>& files,
                                          int max_episodes_per_file, int threads);

}  // namespace foresight::train

#endif  // FORESIGHT_POLICY_TRAIN_DEMO_SOURCE_H_
