#include "fingergait/render/renderer_thread.h"

#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>

namespace fingergait::render {

// The thread waits for one request at a time: a scene to draw, or the end.
struct RendererThread::Impl {
  std::mutex mutex;
  std::condition_variable changed;
  const Scene* scene = nullptr;  // the request, until its image is ready
  bool done = false;             // the image (or error) of the request is ready
  bool stopping = false;
  ImageRgba8 image;
  std::exception_ptr error;  // of the set-up (every draw rethrows it) or of the last draw
  std::thread thread;

  void loop(const RendererOptions& options, const std::optional<Scene>& warm_up) {
    std::optional<Renderer> renderer;
    std::exception_ptr setup_error;
    try {
      renderer.emplace(options);
      if (warm_up) static_cast<void>(renderer->draw(*warm_up));
    } catch (...) {
      setup_error = std::current_exception();
    }
    std::unique_lock lock(mutex);
    for (;;) {
      changed.wait(lock, [&] { return stopping || (scene != nullptr && !done); });
      if (stopping) return;
      error = setup_error;
      if (!setup_error) {
        const Scene* s = scene;
        lock.unlock();
        ImageRgba8 drawn;
        std::exception_ptr failure;
        try {
          renderer->draw(*s, drawn);
        } catch (...) {
          failure = std::current_exception();
        }
        lock.lock();
        image = std::move(drawn);
        error = failure;
      }
      done = true;
      changed.notify_all();
    }
  }
};

RendererThread::RendererThread(const RendererOptions& options, std::optional<Scene> warm_up)
    : impl_(std::make_unique<Impl>()) {
  impl_->thread = std::thread(
      [impl = impl_.get(), options, warm = std::move(warm_up)] { impl->loop(options, warm); });
}

RendererThread::~RendererThread() {
  {
    const std::lock_guard lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->changed.notify_all();
  impl_->thread.join();
}

ImageRgba8 RendererThread::draw(const Scene& scene) {
  Impl& s = *impl_;
  std::unique_lock lock(s.mutex);
  s.scene = &scene;
  s.done = false;
  s.changed.notify_all();
  s.changed.wait(lock, [&] { return s.done; });
  s.scene = nullptr;
  if (s.error) std::rethrow_exception(std::exchange(s.error, nullptr));
  return std::move(s.image);
}

}  // namespace fingergait::render
