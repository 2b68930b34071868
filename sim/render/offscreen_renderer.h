#pragma once
// Window-less rendering of a MuJoCo model into RGB images (OSMesa + mjr_*).

#include <cstdint>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/render/camera_spec.h"
#include "sim/render/image.h"
#include "sim/render/offscreen_gl_context.h"
#include "sim/render/overlay.h"

namespace testbed::sim {

/// Renders frames of one model with MuJoCo's own renderer into a private
/// OSMesa context. All GL and scene memory is allocated in the constructor;
/// Render() allocates nothing beyond what MuJoCo does internally (and the
/// output image, only when its size changes).
///
/// Output is deterministic: the same model, data, camera and overlay give
/// byte-identical pixels, frame after frame and across renderer instances.
///
/// Threading: use a renderer from one thread at a time. Render makes the
/// renderer's own GL context current on the calling thread, so several
/// renderers can be interleaved on one thread, run concurrently on separate
/// threads, or be handed to another thread between frames (with external
/// synchronisation).
class OffscreenRenderer {
 public:
  /// Construction parameters.
  struct Options {
    int width = 640;   ///< image width, pixels, in [1, kMaxSize]
    int height = 480;  ///< image height, pixels, in [1, kMaxSize]
    /// Capacity of the abstract scene, geoms: the model's visible geoms and
    /// sites, MuJoCo's decorations (e.g. rangefinder rays) and the overlay must
    /// all fit. About 250 bytes each.
    int max_scene_geoms = 2000;
    /// Multisample anti-aliasing samples of the off-screen buffer, in
    /// [0, 16]; -1 keeps the model's <visual><quality offsamples> (default 4).
    int multisamples = -1;
    /// Shadow maps of the model's shadow-casting lights (mjvScene flag
    /// mjRND_SHADOW): about a third of a frame of the bundled scene.
    bool shadows = true;
    /// Mirror passes of reflective materials (mjRND_REFLECTION): the floor.
    bool reflections = true;
    /// Scale of the overlay text font in percent, one of MuJoCo's
    /// mjtFontScale values (50, 100, 150, 200, 250, 300); the font's
    /// textures are built once, with the render context.
    int font_scale = mjFONTSCALE_100;

    /// Largest accepted width or height, pixels: a sanity bound (llvmpipe
    /// allows 16384, but 8192 x 8192 with 4x multisampling already needs ~2 GB).
    static constexpr int kMaxSize = 8192;

    /// True if every field is in range; otherwise false and, if `why` is not
    /// null, a sentence naming the offending field and value.
    bool IsValid(std::string* why) const;
  };

  /// Creates the GL context, MuJoCo's render context and the scene for
  /// `model`, which must outlive the renderer. If the requested size exceeds
  /// the model's <visual><global offwidth/offheight>, the render context is
  /// built from an enlarged copy of the model (MuJoCo 2.2 cannot resize the
  /// buffer later), so frames are never cropped.
  /// Throws std::invalid_argument for invalid options or a null model,
  /// std::runtime_error if OSMesa or the off-screen buffer is unavailable, and
  /// MujocoError for errors MuJoCo reports.
  OffscreenRenderer(const mjModel* model, const Options& options);
  /// Frees MuJoCo's render context and scene, then the GL context.
  ~OffscreenRenderer();

  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;
  OffscreenRenderer(OffscreenRenderer&&) = delete;
  OffscreenRenderer& operator=(OffscreenRenderer&&) = delete;

  /// Renders `data` (of the constructor's model; kinematics and sensors must
  /// be current, i.e. after mj_forward or mj_step) seen from `camera`, with
  /// `overlay` on top, into `out` (resized to width x height, rows top-down).
  ///
  /// `overlay.text` is drawn last, over the rendered scene, in the renderer's
  /// font (Options::font_scale).
  ///
  /// `data` is only read. (mjv_updateScene takes a non-const mjData; in
  /// MuJoCo 2.2 its only write is the scene-full warning counter, and a full
  /// scene makes this call throw anyway.)
  ///
  /// Throws std::invalid_argument for a null argument, an unknown camera name
  /// (the message names it and lists the model's cameras), a non-positive free
  /// camera distance or a non-positive overlay width/radius;
  /// std::length_error if the scene capacity is exceeded (nothing is dropped
  /// silently); std::runtime_error on an OpenGL error.
  void Render(const mjData* data, const CameraSpec& camera, const Overlay& overlay, Image* out);

  /// The options the renderer was built with.
  const Options& options() const { return options_; }

 private:
  void SetCamera(const CameraSpec& camera);
  void AppendOverlay(const Overlay& overlay);
  void DrawText(const TextOverlay& text);

  const mjModel* model_;
  Options options_;
  OffscreenGlContext gl_;  // declared before context_ so it is destroyed after it
  mjvScene scene_;
  mjrContext context_;
  mjvOption vis_options_;
  mjvCamera camera_;
  mjrRect viewport_;
  std::vector<std::uint8_t> bottom_up_;  // mjr_readPixels output, rows bottom-up
};

}  // namespace testbed::sim
