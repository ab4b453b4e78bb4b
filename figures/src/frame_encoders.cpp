#include "frame_encoders.h"

#include <utility>

#include "fingergait/core/error.h"

namespace fingergait::figures::internal {

FrameEncoders::FrameEncoders(int encoders, Job job, std::size_t image_bytes)
    : job_(std::move(job)), buffers_(static_cast<std::size_t>(encoders > 0 ? encoders + 2 : 1)) {
  FINGERGAIT_DEMAND(encoders >= 0);
  if (encoders == 0) image_bytes = 0;
  if (image_bytes == 0)
    for (render::ImageRgba8& b : buffers_) free_.push_back(&b);
  threads_.reserve(static_cast<std::size_t>(encoders));
  for (int i = 0; i < encoders; ++i)
    threads_.emplace_back(
        [this, i, encoders, image_bytes] { encoder_loop(i, encoders, image_bytes); });
}

FrameEncoders::~FrameEncoders() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    queue_.clear();
  }
  changed_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void FrameEncoders::rethrow_locked() {
  if (error_) std::rethrow_exception(error_);
}

render::ImageRgba8& FrameEncoders::acquire() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return !free_.empty() || error_; });
  rethrow_locked();
  render::ImageRgba8* b = free_.back();
  free_.pop_back();
  return *b;
}

void FrameEncoders::submit(int frame, render::ImageRgba8& image) {
  if (threads_.empty()) {
    job_(frame, image);
    const std::lock_guard lock(mutex_);
    free_.push_back(&image);
    return;
  }
  {
    const std::lock_guard lock(mutex_);
    rethrow_locked();
    queue_.push_back(Pending{frame, &image});
  }
  changed_.notify_all();
}

// Runs the first queued job with the lock released; the lock is held again on return.
bool FrameEncoders::run_one(std::unique_lock<std::mutex>& lock) {
  if (queue_.empty() || error_) return false;
  const Pending p = queue_.front();
  queue_.pop_front();
  ++running_;
  lock.unlock();
  std::exception_ptr failure;
  try {
    job_(p.frame, *p.image);
  } catch (...) {
    failure = std::current_exception();
  }
  lock.lock();
  --running_;
  if (failure && !error_) error_ = failure;
  free_.push_back(p.image);
  changed_.notify_all();
  return true;
}

void FrameEncoders::encoder_loop(int index, int threads, std::size_t image_bytes) {
  // This thread's share of the buffers sized (buffers index, index + threads, ...); a
  // buffer is this thread's alone until it is put on the free list.
  if (image_bytes > 0) {
    const auto step = static_cast<std::size_t>(threads);
    for (std::size_t b = static_cast<std::size_t>(index); b < buffers_.size(); b += step) {
      try {
        buffers_[b].pixels.resize(image_bytes);
      } catch (...) {  // std::bad_alloc: the drawing thread sizes it instead
      }
      {
        const std::lock_guard lock(mutex_);
        free_.push_back(&buffers_[b]);
      }
      changed_.notify_all();
    }
  }
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || (!queue_.empty() && !error_); });
    if (stopping_) return;
    run_one(lock);
  }
}

void FrameEncoders::finish() {
  std::unique_lock lock(mutex_);
  while (run_one(lock)) {
  }
  changed_.wait(lock, [&] { return running_ == 0; });
  rethrow_locked();
}

}  // namespace fingergait::figures::internal
