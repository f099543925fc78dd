// Which frames a training sample reads (torch-free): the alignment of images, state, action
// targets and committed actions for BC, VLASH and the correction stages.
//
// All indices are frame indices into one episode of `length` frames. Chunk targets past the
// episode's end repeat its last action and are masked out of the loss (step_valid = 0).
#ifndef FORESIGHT_POLICY_TRAIN_SAMPLERS_H_
#define FORESIGHT_POLICY_TRAIN_SAMPLERS_H_

#include <cstdint>
#include <vector>

#include "core/rng.h"

namespace foresight::train {

struct SampleAlignment {
  int episode = 0;
  int image_t = 0;          // frame of the prompt images (VLM input)
  int state_t = 0;          // frame of the proprio fed to the model / correction module
  int target_start = 0;     // first frame of the action targets
  std::vector<int> target_frames;        // chunk_len frames (clamped to the episode)
  std::vector<std::uint8_t> step_valid;  // chunk_len flags: 1 when the frame is inside
  int offset = 0;           // VLASH k or correction delta
  int future_image_t = -1;  // correction: frame of the future observation (t + delta)
  std::vector<int> committed_frames;  // correction: actions a_t .. a_{t+delta-1}
};

// Chunk target frames [start, start + chunk_len) clamped to length - 1, with validity flags.
void FillTargets(int start, int length, int chunk_len, SampleAlignment& s);

// Masks (step_valid = 0) each target that a perturbed frame comes before within the chunk:
// target i is kept only if no frame in [target_start, target_start + i) is perturbed. The state
// at such a target depends on noise the sample's input never showed, so its label is a
// response to that noise. `perturbed` is per frame, or empty (nothing masked).
void MaskAfterPerturbation(const std::vector<std::uint8_t>& perturbed, SampleAlignment& s);

// BC: images, state and targets all at t.
SampleAlignment AlignBc(int episode, int t, int length, int chunk_len);
// VLASH: images at t; state and targets at t + k (k clamped so that t + k < length).
SampleAlignment AlignVlash(int episode, int t, int k, int length, int chunk_len);
// Correction (stages 1 and 2): images and state at t; the future observation at t + delta;
// committed actions t .. t + delta - 1; targets from t + delta. Needs t + delta < length.
SampleAlignment AlignCorrection(int episode, int t, int delta, int length, int chunk_len);

// Draws samples uniformly over the frames of `episodes` (indices into `lengths`).
class FrameSampler {
 public:
  FrameSampler(std::vector<int> episodes, std::vector<int> lengths);
  // A frame t uniform over all frames of all episodes: (episode, t).
  std::pair<int, int> DrawFrame(Rng& rng) const;
  // delta ~ U{1..delta_max}, then (episode, t) uniform over frames with t + delta < length
  // (episodes too short for delta are skipped; delta shrinks if no episode is long enough).
  // Returns (episode, t, delta).
  std::tuple<int, int, int> DrawWithDelta(Rng& rng, int delta_max) const;
  int length(int episode) const { return lengths_.at(episode); }

 private:
  std::vector<int> episodes_;
  std::vector<int> lengths_;       // by episode index
  std::vector<std::int64_t> cum_;  // cumulative frames over episodes_
};

}  // namespace foresight::train

#endif  // FORESIGHT_POLICY_TRAIN_SAMPLERS_H_
