#pragma once
// RAII owner of one OSMesa (software, window-less) OpenGL context.

#include <cstdint>
#include <vector>

#include <GL/osmesa.h>

namespace testbed::sim {

/// One OSMesa RGBA context (24-bit depth, 8-bit stencil, compatibility profile
/// as MuJoCo 2.2's fixed-function renderer needs) bound to its own
/// width x height client-memory framebuffer. MuJoCo draws into its own
/// off-screen FBO, so this framebuffer only has to exist.
///
/// A GL context is current on at most one thread at a time: use one context
/// per renderer and call MakeCurrent() before issuing GL (or mjr_*) calls on
/// a thread, which is cheap when the context already is current there.
class OffscreenGlContext {
 public:
  /// Creates the context and makes it current on the calling thread.
  /// Throws std::invalid_argument for a non-positive size and
  /// std::runtime_error if OSMesa cannot create or bind the context.
  OffscreenGlContext(int width, int height);
  /// Unbinds the context if it is current on this thread, then destroys it.
  ~OffscreenGlContext();

  OffscreenGlContext(const OffscreenGlContext&) = delete;
  OffscreenGlContext& operator=(const OffscreenGlContext&) = delete;
  OffscreenGlContext(OffscreenGlContext&&) = delete;
  OffscreenGlContext& operator=(OffscreenGlContext&&) = delete;

  /// Makes this context current on the calling thread; a no-op if it already
  /// is. Throws std::runtime_error if OSMesa refuses.
  void MakeCurrent();
  /// True if this context is current on the calling thread.
  bool IsCurrent() const;

  /// Width of the default framebuffer, pixels.
  int width() const { return width_; }
  /// Height of the default framebuffer, pixels.
  int height() const { return height_; }

 private:
  int width_;
  int height_;
  std::vector<std::uint8_t> buffer_;  // RGBA8 backing store of the default framebuffer
  OSMesaContext context_ = nullptr;
};

}  // namespace testbed::sim
