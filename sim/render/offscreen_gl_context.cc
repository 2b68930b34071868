#include "sim/render/offscreen_gl_context.h"

#include <stdexcept>
#include <string>

#include <GL/gl.h>

namespace testbed::sim {

OffscreenGlContext::OffscreenGlContext(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("OffscreenGlContext: size must be positive, got " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
  buffer_.resize(4 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  // 24-bit depth + 8-bit stencil is what MuJoCo's renderer expects; no
  // accumulation buffer; no sharing with other contexts.
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (context_ == nullptr) {
    throw std::runtime_error(
        "OSMesaCreateContextExt(OSMESA_RGBA, depth 24, stencil 8) failed: is "
        "libOSMesa (Mesa's software renderer) installed and working?");
  }
  try {
    MakeCurrent();
  } catch (...) {
    OSMesaDestroyContext(context_);
    throw;
  }
}

OffscreenGlContext::~OffscreenGlContext() {
  if (IsCurrent()) {
    // Unbind first so the thread is not left with a dangling current context.
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  }
  OSMesaDestroyContext(context_);
}

bool OffscreenGlContext::IsCurrent() const { return OSMesaGetCurrentContext() == context_; }

void OffscreenGlContext::MakeCurrent() {
  if (IsCurrent()) return;
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" +
                             std::to_string(height_) + " RGBA buffer");
  }
}

}  // namespace testbed::sim
