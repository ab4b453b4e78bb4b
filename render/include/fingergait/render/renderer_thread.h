// A Renderer made, warmed and used on a thread of its own, so that its set-up overlaps
// other work. llvmpipe's first GL context in a process costs about 0.2 s of CPU — loading
// the library, the framebuffers, compiling the shaders at the first draw — which is as much
// as a figure's drawing and more than 40 frames' worth of it: a command that computes
// before it draws (`fingergait atlas` sweeps its cells first) can pay it meanwhile.
//
// The Renderer never leaves its thread (a GL context is current on one thread), so the
// drawing happens there too: draw() hands the scene over and waits for the image. The
// images are a plain Renderer's (same options, same scene: same bytes).
#pragma once

#include <memory>
#include <optional>

#include "fingergait/render/image.h"
#include "fingergait/render/renderer.h"
#include "fingergait/render/scene.h"

namespace fingergait::render {

// A warm-up scene of one opaque filled square: it compiles what opaque fills and outlines,
// a frame's and a C-space figure's only kind of shape, need.
Scene opaque_warm_up();

class RendererThread {
 public:
  // Starts the thread, which makes the Renderer and, given `warm_up`, draws it once (its
  // image discarded) so that the shaders a scene of its kind needs are compiled too.
  explicit RendererThread(const RendererOptions& options,
                          std::optional<Scene> warm_up = std::nullopt);
  ~RendererThread();  // waits for the thread (after its set-up, when no draw came)
  RendererThread(const RendererThread&) = delete;
  RendererThread& operator=(const RendererThread&) = delete;

  // The scene drawn on the renderer's thread (waiting for its set-up first). Rethrows what
  // the set-up or the drawing threw, as Renderer's constructor and draw would. Callers on
  // several threads take turns.
  ImageRgba8 draw(const Scene& scene);
  // The same into `image`, whose buffer is reused (Renderer::draw(scene, image)).
  void draw(const Scene& scene, ImageRgba8& image);

  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fingergait::render
