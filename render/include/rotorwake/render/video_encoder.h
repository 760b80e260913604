#pragma once
// MP4 video from rendered frames: raw RGBA frames piped to ffmpeg (libx264, yuv420p,
// +faststart). ffmpeg runs as a child process reading stdin; a missing ffmpeg is reported as
// Status::Unavailable with a clear message.
#include <sys/types.h>

#include <memory>
#include <string>

#include "rotorwake/render/png_image.h"
#include "rotorwake/status.h"

namespace rotorwake::render {

struct VideoOptions {
  int width_px = 1600;   // even (yuv420p)
  int height_px = 1200;  // even
  int frames_per_second = 24;
  std::string ffmpeg = "ffmpeg";  // looked up on PATH unless it contains '/'
};

class VideoEncoder {
 public:
  static Status Open(const std::string& path, const VideoOptions& options,
                     std::unique_ptr<VideoEncoder>* encoder);
  ~VideoEncoder();  // without Close: waits for ffmpeg and removes what it wrote
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // The frame must have the options' size.
  Status AddFrame(const Image& frame);
  // Ends the stream, waits for ffmpeg and publishes the video under its path (written under a
  // hidden temporary name until then); ffmpeg's exit status and last stderr lines on failure.
  Status Close();
  int frames() const { return frames_; }

 private:
  VideoEncoder() = default;
  // Ends the stream, waits for ffmpeg and renames its file to path_ (publish) or removes it.
  Status Finish(bool publish);
  VideoOptions options_;
  std::string path_;
  std::string temp_path_;  // what ffmpeg writes until Close() renames it to path_
  std::string log_path_;
  int socket_ = -1;
  pid_t pid_ = -1;
  int frames_ = 0;
};

// The ffmpeg executable found on PATH (or `name` itself if it contains '/' and is executable);
// empty when there is none.
std::string FindExecutable(const std::string& name);

}  // namespace rotorwake::render
