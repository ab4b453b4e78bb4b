#include "fingergait/render/renderer_thread.h"

#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>

namespace fingergait::render {

// The thread waits for one request at a time: a scene to draw, or the end.
struct RendererThread::Impl {
  RendererOptions options;
  std::mutex callers;  // one draw request at a time
  std::mutex mutex;
  std::condition_variable changed;
  const Scene* scene = nullptr;  // the request, until its image is ready
  ImageRgba8* target = nullptr;  // where the request's image goes
  bool done = false;             // the image (or error) of the request is ready
  bool stopping = false;
  std::exception_ptr error;  // of the set-up (every draw rethrows it) or of the last draw
  std::thread thread;

  void loop(const std::optional<Scene>& warm_up) {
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
        ImageRgba8* out = target;
        lock.unlock();
        std::exception_ptr failure;
        try {
          renderer->draw(*s, *out);
        } catch (...) {
          failure = std::current_exception();
        }
        lock.lock();
        error = failure;
      }
      done = true;
      changed.notify_all();
    }
  }
};

Scene opaque_warm_up() {
  Scene s;
  s.view = View{0.0, 1.0, 0.0, 1.0};
  s.items.push_back(
      FilledPolygon{{Vec2(0.25, 0.25), Vec2(0.75, 0.25), Vec2(0.75, 0.75), Vec2(0.25, 0.75)},
                    Color{0.5f, 0.5f, 0.5f, 1.0f}});
  return s;
}

RendererThread::RendererThread(const RendererOptions& options, std::optional<Scene> warm_up)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->thread =
      std::thread([impl = impl_.get(), warm = std::move(warm_up)] { impl->loop(warm); });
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
  ImageRgba8 image;
  draw(scene, image);
  return image;
}

void RendererThread::draw(const Scene& scene, ImageRgba8& image) {
  Impl& s = *impl_;
  const std::lock_guard turn(s.callers);
  std::unique_lock lock(s.mutex);
  s.scene = &scene;
  s.target = &image;
  s.done = false;
  s.changed.notify_all();
  s.changed.wait(lock, [&] { return s.done; });
  s.scene = nullptr;
  s.target = nullptr;
  if (s.error) std::rethrow_exception(std::exchange(s.error, nullptr));
}

int RendererThread::width() const { return impl_->options.width; }
int RendererThread::height() const { return impl_->options.height; }

}  // namespace fingergait::render
