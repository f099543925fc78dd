// Demonstration files in LIBERO's HDF5 layout (one file per task):
//
//   /data                         attrs: language_instruction, suite, task_id, task_index,
//                                        arena, image_size, control_hz, init_stream, git_revision,
//                                        env_args (JSON), total (samples), num_demos, complete
//   /data/demo_<i>                attrs: num_samples, init_index (training init state)
//   /data/demo_<i>/obs/agentview_rgb    uint8 N x H x W x 3 (top row first; chunked, gzip)
//   /data/demo_<i>/obs/eye_in_hand_rgb  uint8 N x H x W x 3
//   /data/demo_<i>/obs/ee_pos           f64 N x 3   grip-site position, world m
//   /data/demo_<i>/obs/ee_ori           f64 N x 3   hand axis-angle, rad (robosuite quat2axisangle)
//   /data/demo_<i>/obs/gripper_states   f64 N x 2   finger joint positions, m
//   /data/demo_<i>/obs/joint_states     f64 N x 7   arm joint angles, rad
//   /data/demo_<i>/actions              f64 N x 7   the 7-D delta actions (gripper +-1)
//   /data/demo_<i>/states               f64 N x (1 + nq + nv) flattened [time, qpos, qvel]
//   /data/demo_<i>/rewards              f64 N       1 at the final (successful) step, else 0
//   /data/demo_<i>/dones                u8  N       1 at the final step
//   /data/demo_<i>/perturbed            u8  N       only in demos recorded with action noise:
//                                                   1 where the executed action was not actions[t]
// Observation t is what the policy saw before taking actions[t]. A file is written whole
// (temp file, then rename), and its `complete` attribute is set last, so a reader never sees a
// half-written file as valid.
#ifndef FORESIGHT_SIM_DEMOS_DEMO_FILE_H_
#define FORESIGHT_SIM_DEMOS_DEMO_FILE_H_

#include <cstdint>
#include <string>
#include <vector>

namespace foresight::sim {

// One demonstration's arrays (row-major, N samples).
struct DemoEpisode {
  int num_samples = 0;
  int init_index = 0;                         // index in the training init-state stream
  int image_size = 0;                         // H = W, px (0: no images)
  std::vector<std::uint8_t> agentview_rgb;    // N * H * W * 3
  std::vector<std::uint8_t> eye_in_hand_rgb;  // N * H * W * 3
  std::vector<double> ee_pos;                 // N * 3
  std::vector<double> ee_ori;                 // N * 3
  std::vector<double> gripper_states;         // N * 2
  std::vector<double> joint_states;           // N * 7
  std::vector<double> actions;                // N * 7
  int state_dim = 0;                          // 1 + nq + nv
  std::vector<double> states;                 // N * state_dim
  std::vector<double> rewards;                // N
  std::vector<std::uint8_t> dones;            // N
  std::vector<std::uint8_t> perturbed;        // N, or empty (no noise: the dataset is absent)

  bool operator==(const DemoEpisode& o) const;
};

// File-level attributes.
struct DemoFileInfo {
  std::string language_instruction;
  std::string suite;
  std::string task_id;
  int task_index = 0;
  std::string arena;
  int image_size = 128;
  int control_hz = 20;
  std::string init_stream = "train";
  std::string git_revision;
  std::string env_args;  // JSON
  bool operator==(const DemoFileInfo& o) const;
};

// Writes a complete file: `demos` as demo_0..demo_{n-1}. Writes `path`.tmp, then renames.
// Throws Error naming the file on any HDF5 failure.
void WriteDemoFile(const std::string& path, const DemoFileInfo& info,
                   const std::vector<DemoEpisode>& demos);

// Streaming form of WriteDemoFile (demos appended one by one; nothing visible until Finish).
class DemoFileWriter {
 public:
  DemoFileWriter(const std::string& path, const DemoFileInfo& info);
  ~DemoFileWriter();  // abandons (removes the temp file) unless Finish() ran
  void Append(const DemoEpisode& demo);
  void Finish();
  DemoFileWriter(const DemoFileWriter&) = delete;
  DemoFileWriter& operator=(const DemoFileWriter&) = delete;

 private:
  std::string path_, tmp_;
  long long file_ = -1;  // hid_t
  long long data_ = -1;
  int count_ = 0;
  long long total_ = 0;
  bool finished_ = false;
};

// Reads a demo file. Throws Error naming the file if it is missing, not HDF5, incomplete, or
// lacks the layout above.
class DemoReader {
 public:
  explicit DemoReader(const std::string& path);
  ~DemoReader();
  DemoReader(const DemoReader&) = delete;
  DemoReader& operator=(const DemoReader&) = delete;

  const DemoFileInfo& info() const { return info_; }
  // "demo_0", "demo_1", ... in index order.
  const std::vector<std::string>& demos() const { return demos_; }
  // All arrays of one demo; throws Error for an unknown name or a malformed demo.
  DemoEpisode Read(const std::string& demo) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  long long file_ = -1;
  DemoFileInfo info_;
  std::vector<std::string> demos_;
};

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_DEMOS_DEMO_FILE_H_
