#include "rotorwake/render/video_encoder.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

extern char** environ;

namespace rotorwake::render {
namespace {

// The last `count` lines of a file (ffmpeg's stderr), for error messages.
std::string Tail(const std::string& path, int count) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::string text;
  for (std::size_t i = lines.size() > static_cast<std::size_t>(count) ? lines.size() - count : 0;
       i < lines.size(); ++i) {
    text += lines[i] + "\n";
  }
  return text;
}

}  // namespace

std::string FindExecutable(const std::string& name) {
  if (name.find('/') != std::string::npos) {
    return access(name.c_str(), X_OK) == 0 ? name : std::string();
  }
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path == nullptr ? "/usr/bin:/bin" : path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

Status VideoEncoder::Open(const std::string& path, const VideoOptions& options,
                          std::unique_ptr<VideoEncoder>* encoder) {
  if (options.width_px % 2 != 0 || options.height_px % 2 != 0 || options.width_px <= 0 ||
      options.height_px <= 0) {
    return Status::Error("video frames must have even, positive width and height (yuv420p)");
  }
  const std::string ffmpeg = FindExecutable(options.ffmpeg);
  if (ffmpeg.empty()) {
    return Status::Unavailable("'" + options.ffmpeg +
                               "' not found on PATH: install ffmpeg to write MP4 video "
                               "(the PNG frames are kept)");
  }
  std::unique_ptr<VideoEncoder> result(new VideoEncoder());
  result->options_ = options;
  result->path_ = path;
  result->log_path_ = path + ".ffmpeg.log";
  // ffmpeg writes a hidden temporary file that Close() renames: an interrupted or failed encode
  // never leaves a short video under the final name.
  const std::filesystem::path final_path(path);
  std::string temp_name(1, '.');
  temp_name.append(final_path.filename().string()).append(".tmp.").append(std::to_string(getpid()));
  result->temp_path_ = (final_path.parent_path() / temp_name).string();
  // A socket rather than a pipe so writes can use MSG_NOSIGNAL: if ffmpeg dies, AddFrame gets
  // EPIPE instead of the whole process being killed by SIGPIPE.
  int sockets[2];
  if (socketpair(AF_UNIX, SOCK_STREAM, 0, sockets) != 0) {
    return Status::Error(std::string("socketpair: ") + std::strerror(errno));
  }
  const std::string size =
      std::to_string(options.width_px) + "x" + std::to_string(options.height_px);
  const std::string rate = std::to_string(options.frames_per_second);
  std::vector<std::string> args = {
      ffmpeg, "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgba", "-s", size, "-r",
      rate, "-i", "-", "-c:v", "libx264", "-pix_fmt", "yuv420p",
      // Tagged as what it is (BT.709, limited range), so players
      // do not guess the colours.
      "-colorspace", "bt709", "-color_primaries", "bt709", "-color_trc", "bt709", "-color_range",
      "tv", "-movflags", "+faststart", "-f", "mp4", result->temp_path_};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, sockets[1], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, sockets[0]);
  posix_spawn_file_actions_addclose(&actions, sockets[1]);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, result->log_path_.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int spawned =
      posix_spawn(&result->pid_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(sockets[1]);
  if (spawned != 0) {
    close(sockets[0]);
    result->pid_ = -1;
    return Status::Error("cannot start " + ffmpeg + ": " + std::strerror(spawned));
  }
  result->socket_ = sockets[0];
  *encoder = std::move(result);
  return Status::Ok();
}

Status VideoEncoder::AddFrame(const Image& frame) {
  if (socket_ < 0) return Status::Error("video stream already closed");
  if (frame.width != options_.width_px || frame.height != options_.height_px) {
    return Status::Error("frame size " + std::to_string(frame.width) + "x" +
                         std::to_string(frame.height) + " differs from the video's");
  }
  const std::uint8_t* bytes = frame.rgba.data();
  std::size_t left = frame.rgba.size();
  while (left > 0) {
    const ssize_t sent = send(socket_, bytes, left, MSG_NOSIGNAL);
    if (sent < 0 && errno == EINTR) continue;
    if (sent <= 0) {
      return Status::Error("ffmpeg stopped reading frames:\n" + Tail(log_path_, 5));
    }
    bytes += sent;
    left -= static_cast<std::size_t>(sent);
  }
  ++frames_;
  return Status::Ok();
}

Status VideoEncoder::Close() { return Finish(/*publish=*/true); }

Status VideoEncoder::Finish(bool publish) {
  if (socket_ >= 0) {
    close(socket_);
    socket_ = -1;
  }
  if (pid_ < 0) return Status::Ok();
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  std::error_code ignored;
  if (!publish) {
    std::filesystem::remove(temp_path_, ignored);
    std::filesystem::remove(log_path_, ignored);
    return Status::Ok();
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(temp_path_, ignored);
    return Status::Error("ffmpeg failed writing '" + path_ + "':\n" + Tail(log_path_, 8));
  }
  std::error_code renamed;
  std::filesystem::rename(temp_path_, path_, renamed);
  if (renamed) {
    std::filesystem::remove(temp_path_, ignored);
    return Status::Error("cannot rename '" + temp_path_ + "' to '" + path_ +
                         "': " + renamed.message());
  }
  std::filesystem::remove(log_path_, ignored);
  return Status::Ok();
}

// Never closed (an error or an interruption on the way): nothing is published.
VideoEncoder::~VideoEncoder() { (void)Finish(/*publish=*/false); }

}  // namespace rotorwake::render
