// Video output: raw RGB frames streamed to an ffmpeg child process through a pipe, which
// encodes H.264 (yuv420p, playable everywhere) for .mp4 or a palette GIF for .gif. A writer
// thread feeds the pipe from a small queue, so that the caller draws the next frame while
// ffmpeg takes this one; the frames reach ffmpeg in order, byte for byte.
#pragma once

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <string>
#include <thread>

#include "bhydro_render/image.h"

namespace bhydro::render {

class VideoWriter {
 public:
  // Starts ffmpeg for `path` (.mp4 or .gif). Throws bhydro::Error for another extension, an
  // odd size for H.264, or when ffmpeg cannot be started.
  VideoWriter(const std::string& path, int width, int height, double fps);
  ~VideoWriter();  // finishes the file if finish() was not called (errors are then ignored)
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Queues the frame (waits while kQueuedFrames are queued). Throws bhydro::Error for a frame of
  // another size, or when ffmpeg stopped taking frames (found then or at an earlier frame).
  void write(const Image& frame);
  void write(Image&& frame);
  // Writes what is queued, closes the pipe and waits for ffmpeg; throws bhydro::Error with its
  // log if it failed.
  void finish();
  static constexpr std::size_t kQueuedFrames = 3;
  int frames() const { return frames_; }

  // True for the extensions this writer takes.
  static bool handles(const std::string& path);

 private:
  std::string path_;
  std::string log_path_;
  int width_, height_;
  void feed();        // the writer thread
  void stopWriter();  // ends and joins the writer thread; the queue is written first
  FILE* pipe_ = nullptr;
  int frames_ = 0;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Image> queue_;
  bool closing_ = false;
  bool failed_ = false;  // fwrite() to ffmpeg failed
  std::thread writer_;
};

}  // namespace bhydro::render
