// Where rendered episode frames go: an MP4 (ffmpeg through a pipe, 20 fps) or a PNG filmstrip
// (every k-th frame and the last in a grid), chosen by the output's extension. The filmstrip
// is what a report or a terminal without a video player can show.
#ifndef FORESIGHT_SIM_DEMOS_FRAME_SINK_H_
#define FORESIGHT_SIM_DEMOS_FRAME_SINK_H_

#include <cstdio>
#include <string>
#include <vector>

#include "core/types.h"

namespace foresight::sim {

// A frame: a two-line label band on top (line1 white, line2 amber; long lines are cut), then
// the agentview and eye-in-hand images side by side.
ImageU8 ComposeFrame(const Observation& obs, const std::string& line1, const std::string& line2);

// Frames of one size in a grid of `cols` columns, left to right, top to bottom, 2 px apart on a
// dark background. All frames must share the first one's size and channels.
ImageU8 FrameGrid(const std::vector<ImageU8>& frames, int cols);

class FrameSink {
 public:
  // `path` ends in .mp4 (every frame) or .png (frames 0, every, 2 * every, ... and the last,
  // `cols` to a row); anything else is an error naming the path.
  explicit FrameSink(std::string path, int every = 20, int cols = 6);
  ~FrameSink();
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  void Add(const ImageU8& frame);
  bool video() const { return !png_; }
  // Writes the file (the PNG, or the rest of the video); returns the frames written.
  int Finish();

 private:
  std::string path_;
  bool png_ = false;
  int every_ = 20, cols_ = 6;
  int added_ = 0;
  FILE* pipe_ = nullptr;
  std::vector<ImageU8> kept_;  // PNG: the frames on the sheet so far
  ImageU8 last_;               // PNG: the latest frame, kept so the sheet ends on it
  bool last_kept_ = false;
};

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_DEMOS_FRAME_SINK_H_
