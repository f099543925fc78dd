// Plain data types shared by the simulator, the policies and the schedulers.
//
// Nothing here depends on MuJoCo or libtorch: schedulers and policies exchange only these.
#ifndef FORESIGHT_CORE_TYPES_H_
#define FORESIGHT_CORE_TYPES_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace foresight {

// Number of action dimensions: [dx dy dz dax day daz gripper], each in [-1, 1].
// Position deltas scale to +-0.05 m and rotation deltas to +-0.5 rad per control step;
// gripper -1 opens, +1 closes (robosuite's convention).
inline constexpr int kActionDim = 7;
// Proprio state: eef position (3, world, m), eef axis-angle (3, rad), two finger joints (2, m).
inline constexpr int kProprioDim = 8;

using Action = std::array<double, kActionDim>;
using Proprio = std::array<double, kProprioDim>;

// The all-zero arm delta with the gripper open: the no-op LIBERO evaluators send while
// objects settle.
inline Action NoOpAction() { return Action{0, 0, 0, 0, 0, 0, -1}; }

// An 8-bit image stored row-major, top row first, channels interleaved (HWC).
// Images are upright and unmirrored: pixel (0, 0) is the top-left corner of what the camera
// sees, as a photograph would show it.
struct ImageU8 {
  int width = 0;
  int height = 0;
  int channels = 3;
  std::vector<std::uint8_t> pixels;  // height * width * channels bytes

  bool empty() const { return pixels.empty(); }
  std::uint8_t* Row(int y) { return pixels.data() + static_cast<size_t>(y) * width * channels; }
  const std::uint8_t* Row(int y) const {
    return pixels.data() + static_cast<size_t>(y) * width * channels;
  }
};

// What a policy sees at one control step.
struct Observation {
  ImageU8 agentview;  // third-person camera; empty when not rendered this step
  ImageU8 wrist;      // eye-in-hand camera; empty when not rendered this step
  Proprio proprio{};  // see kProprioDim
  std::array<double, 7> joint_pos{};  // arm joint angles, rad
};

// A chunk of consecutive actions predicted by one inference (H actions, H = chunk_len).
using ActionChunk = std::vector<Action>;

}  // namespace foresight

#endif  // FORESIGHT_CORE_TYPES_H_
