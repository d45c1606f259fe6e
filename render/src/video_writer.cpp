#include "bhydro_render/video_writer.h"

#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include "bhydro/error.h"

namespace bhydro::render {
namespace {

std::string extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// Single-quoted for the shell.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool VideoWriter::handles(const std::string& path) {
  const std::string e = extension(path);
  return e == ".mp4" || e == ".gif";
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
  const std::string ext = extension(path);
  if (!handles(path)) throw Error("video '" + path + "': the extension must be .mp4 or .gif");
  if (ext == ".mp4" && (width % 2 || height % 2))
    throw Error("video '" + path + "': H.264 with yuv420p needs an even width and height");
  if (!(fps > 0.0)) throw Error("video '" + path + "': fps must be positive");
  std::ostringstream cmd;
  cmd << "ffmpeg -nostdin -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " << width << "x" << height
      << " -framerate " << fps << " -i - ";
  if (ext == ".mp4")
    // ultrafast: ffmpeg is a process of its own on the cores that draw. For the harbour at
    // 1280 x 720 it takes 37 % less CPU than superfast (10 against 17 ms a frame) at the same
    // fidelity (PSNR 38.9 dB against the raw frames, both at crf 21), files 2.2 times larger
    // (about 5.6 Mbit/s; docs/performance-render.md).
    cmd << "-c:v libx264 -preset ultrafast -crf 21 -pix_fmt yuv420p -movflags +faststart ";
  else  // one palette for the clip, dithered: small files, no banding in the sky
    cmd << "-filter_complex \"split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=bayer:bayer_scale=4\" "
           "-loop 0 ";
  log_path_ = path + ".ffmpeg.log";
  cmd << quoted(path) << " 2> " << quoted(log_path_);
  // A broken pipe (ffmpeg died) must become an error here, not kill the program.
  std::signal(SIGPIPE, SIG_IGN);
  pipe_ = popen(cmd.str().c_str(), "w");
  if (!pipe_) throw Error("cannot start ffmpeg for '" + path + "'");
  writer_ = std::thread([this] { feed(); });
}

VideoWriter::~VideoWriter() {
  stopWriter();
  if (pipe_) pclose(pipe_);
}

void VideoWriter::feed() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
    if (queue_.empty()) return;  // closing, all written
    Image frame = std::move(queue_.front());
    queue_.pop_front();
    changed_.notify_all();
    if (failed_) continue;  // drop the rest: write() reports the failure
    lock.unlock();
    const bool ok = std::fwrite(frame.rgb.data(), 1, frame.rgb.size(), pipe_) == frame.rgb.size();
    lock.lock();
    if (!ok) {
      failed_ = true;
      changed_.notify_all();
    }
  }
}

void VideoWriter::stopWriter() {
  if (!writer_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  writer_.join();
}

void VideoWriter::write(const Image& frame) { write(Image(frame)); }

void VideoWriter::write(Image&& frame) {
  if (!pipe_) throw Error("video '" + path_ + "': already finished");
  if (frame.width != width_ || frame.height != height_)
    throw Error("video '" + path_ + "': frame size differs from the clip's");
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < kQueuedFrames || failed_; });
  if (failed_) throw Error("video '" + path_ + "': ffmpeg stopped taking frames (see " + log_path_ + ")");
  queue_.push_back(std::move(frame));
  ++frames_;
  changed_.notify_all();
}

void VideoWriter::finish() {
  if (!pipe_) return;
  stopWriter();
  const bool lost = failed_;
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  std::ifstream log(log_path_);
  std::stringstream text;
  text << log.rdbuf();
  log.close();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || lost)
    throw Error("ffmpeg failed to write '" + path_ + "': " + text.str());
  std::error_code ec;
  std::filesystem::remove(log_path_, ec);
}

}  // namespace bhydro::render
