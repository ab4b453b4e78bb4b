// Frames drawn on one thread, encoded on others (frames.cpp's export).
//
// One GL context draws every frame: a context costs llvmpipe about 150 ms of set-up and
// shader compilation, more than drawing the 40 frames of a run does, so a second one would
// only buy parallel drawing at the price of doing that work twice. What can run beside the
// drawing — PNG encoding, the files' writes, the contact sheet's downscaling — runs on the
// encoder threads. Images go round a fixed pool of buffers: the drawing thread takes a free
// one (waiting while every buffer is in flight), draws into it and hands it on with its
// frame number; an encoder runs the job on it and gives it back. No frame allocates, and
// the jobs' results do not depend on which thread ran them or when.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "fingergait/render/image.h"

namespace fingergait::figures::internal {

class FrameEncoders {
 public:
  using Job = std::function<void(int frame, const render::ImageRgba8& image)>;

  // `encoders` threads (0: every job runs on the drawing thread, in submit) and
  // encoders + 2 buffers. With encoders > 0 and image_bytes > 0, the encoder threads first
  // size the buffers to image_bytes (zero-filled), each its share, so that their pages are
  // first touched off the drawing thread while it sets its renderer up; acquire waits for a
  // sized buffer.
  FrameEncoders(int encoders, Job job, std::size_t image_bytes = 0);
  ~FrameEncoders();  // stops the encoders (jobs not started are dropped) and joins them
  FrameEncoders(const FrameEncoders&) = delete;
  FrameEncoders& operator=(const FrameEncoders&) = delete;

  // A free buffer to draw into. Rethrows the first error of a job.
  render::ImageRgba8& acquire();
  // Hands `image` (from acquire) on to be encoded as `frame`.
  void submit(int frame, render::ImageRgba8& image);
  // Waits until every job submitted has run; the drawing thread takes jobs too meanwhile.
  // Rethrows the first error of a job.
  void finish();

 private:
  struct Pending {
    int frame;
    render::ImageRgba8* image;
  };
  void encoder_loop(int index, int threads, std::size_t image_bytes);
  bool run_one(std::unique_lock<std::mutex>& lock);  // false when no job is queued
  void rethrow_locked();

  Job job_;
  std::vector<render::ImageRgba8> buffers_;
  std::vector<render::ImageRgba8*> free_;
  std::deque<Pending> queue_;
  int running_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::thread> threads_;
};

}  // namespace fingergait::figures::internal
