#include "sim/render/offscreen_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

#include "mujoco_adapter/mujoco_handles.h"

namespace testbed::sim {
namespace {

constexpr int kDefaultFramebufferSize = 16;  // pixels, see the constructor

// Checks the options before any member that depends on them is built.
const OffscreenRenderer::Options& Validated(const mjModel* model,
                                            const OffscreenRenderer::Options& options) {
  if (model == nullptr) throw std::invalid_argument("OffscreenRenderer: model is null");
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("OffscreenRenderer: " + why);
  return options;
}

std::string CameraNames(const mjModel* m) {
  if (m->ncam == 0) return "(the model defines no cameras)";
  std::string names;
  for (int i = 0; i < m->ncam; ++i) {
    const char* name = mj_id2name(m, mjOBJ_CAMERA, i);
    if (!names.empty()) names += ", ";
    names += (name != nullptr && name[0] != '\0') ? "\"" + std::string(name) + "\""
                                                  : "#" + std::to_string(i) + " (unnamed)";
  }
  return names;
}

// Claims the next free scene slot as a decoration with MuJoCo's geom defaults.
mjvGeom* NewDecorGeom(mjvScene* scene, const std::array<float, 4>& rgba) {
  mjvGeom* g = scene->geoms + scene->ngeom;
  *g = mjvGeom{};  // every field defined, so frames stay byte-reproducible
  mjv_initGeom(g, mjGEOM_NONE, nullptr, nullptr, nullptr, rgba.data());
  g->category = mjCAT_DECOR;
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->segid = -1;
  ++scene->ngeom;
  return g;
}

}  // namespace

bool OffscreenRenderer::Options::IsValid(std::string* why) const {
  auto fail = [why](const std::string& message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (width < 1 || width > kMaxSize) {
    return fail("width must be in [1, " + std::to_string(kMaxSize) + "] px, got " +
                std::to_string(width));
  }
  if (height < 1 || height > kMaxSize) {
    return fail("height must be in [1, " + std::to_string(kMaxSize) + "] px, got " +
                std::to_string(height));
  }
  if (max_scene_geoms < 1) {
    return fail("max_scene_geoms must be >= 1, got " + std::to_string(max_scene_geoms));
  }
  if (multisamples < -1 || multisamples > 16) {
    return fail("multisamples must be -1 (model default) or in [0, 16], got " +
                std::to_string(multisamples));
  }
  if (font_scale < mjFONTSCALE_50 || font_scale > mjFONTSCALE_300 || font_scale % 50 != 0) {
    return fail("font_scale must be one of 50, 100, 150, 200, 250, 300 (percent), got " +
                std::to_string(font_scale));
  }
  return true;
}

OffscreenRenderer::OffscreenRenderer(const mjModel* model, const Options& options)
    : model_(model),
      options_(Validated(model, options)),
      // MuJoCo draws into its own FBO, so the context's default framebuffer is
      // never read: keep it tiny instead of 4 bytes per output pixel.
      gl_(kDefaultFramebufferSize, kDefaultFramebufferSize),
      viewport_{0, 0, options.width, options.height},
      bottom_up_(3 * static_cast<std::size_t>(options.width) *
                 static_cast<std::size_t>(options.height)) {
  InstallMujocoErrorHandlers();  // MuJoCo errors must throw, not exit()
  mjv_defaultScene(&scene_);
  mjr_defaultContext(&context_);
  mjv_defaultOption(&vis_options_);
  mjv_defaultCamera(&camera_);
  try {
    mjv_makeScene(model_, &scene_, options_.max_scene_geoms);
    scene_.flags[mjRND_SHADOW] = options_.shadows ? 1 : 0;
    scene_.flags[mjRND_REFLECTION] = options_.reflections ? 1 : 0;

    // MuJoCo 2.2 sizes the off-screen buffer from the model at mjr_makeContext
    // time and has no way to resize it afterwards: build the context from a
    // copy with a large enough buffer instead of cropping frames.
    const mjVisual& vis = model_->vis;
    const bool enlarge =
        options_.width > vis.global.offwidth || options_.height > vis.global.offheight;
    const bool resample =
        options_.multisamples >= 0 && options_.multisamples != vis.quality.offsamples;
    MjModelPtr adjusted;
    if (enlarge || resample) {
      adjusted.reset(mj_copyModel(nullptr, model_));
      adjusted->vis.global.offwidth = std::max(options_.width, vis.global.offwidth);
      adjusted->vis.global.offheight = std::max(options_.height, vis.global.offheight);
      if (options_.multisamples >= 0) adjusted->vis.quality.offsamples = options_.multisamples;
    }
    mjr_makeContext(adjusted ? adjusted.get() : model_, &context_, options_.font_scale);

    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
    // mjr_setBuffer silently falls back to the window buffer if there is no FBO.
    if (context_.currentBuffer != mjFB_OFFSCREEN) {
      throw std::runtime_error("OffscreenRenderer: MuJoCo has no off-screen framebuffer");
    }
    if (context_.offWidth < options_.width || context_.offHeight < options_.height) {
      throw std::runtime_error(
          "OffscreenRenderer: off-screen buffer is " + std::to_string(context_.offWidth) + "x" +
          std::to_string(context_.offHeight) + ", smaller than the requested " +
          std::to_string(options_.width) + "x" + std::to_string(options_.height));
    }
  } catch (...) {
    // The destructor does not run for a throwing constructor.
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw;
  }
}

OffscreenRenderer::~OffscreenRenderer() {
  try {
    gl_.MakeCurrent();  // mjr_freeContext deletes GL objects of the current context
  } catch (...) {
    // Nothing sensible left to do; still release the CPU-side memory below.
  }
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void OffscreenRenderer::SetCamera(const CameraSpec& camera) {
  if (const auto* named = std::get_if<NamedCamera>(&camera)) {
    const int id = mj_name2id(model_, mjOBJ_CAMERA, named->name.c_str());
    if (id < 0) {
      throw std::invalid_argument("OffscreenRenderer: unknown camera \"" + named->name +
                                  "\"; the model's cameras are: " + CameraNames(model_));
    }
    camera_.type = mjCAMERA_FIXED;
    camera_.fixedcamid = id;
    return;
  }
  const auto& free = std::get<FreeCamera>(camera);
  if (!(free.distance > 0.0) || !std::isfinite(free.distance)) {
    throw std::invalid_argument("OffscreenRenderer: free camera distance must be > 0 m, got " +
                                std::to_string(free.distance));
  }
  camera_.type = mjCAMERA_FREE;
  camera_.fixedcamid = -1;
  std::copy(free.lookat.begin(), free.lookat.end(), camera_.lookat);
  camera_.distance = free.distance;
  camera_.azimuth = free.azimuth_deg;
  camera_.elevation = free.elevation_deg;
}

void OffscreenRenderer::AppendOverlay(const Overlay& overlay) {
  // mjGEOM_LINE is drawn glLineWidth(size[0] * con->lineWidth) pixels wide,
  // and con->lineWidth is the model's <visual><global linewidth>.
  const double pixel_scale = 1.0 / static_cast<double>(context_.lineWidth);
  for (const Polyline& line : overlay.polylines) {
    for (std::size_t i = 1; i < line.points.size(); ++i) {
      const auto& a = line.points[i - 1];
      const auto& b = line.points[i];
      mjvGeom* g = NewDecorGeom(&scene_, line.rgba);
      if (line.width_unit == LineWidthUnit::kPixels) {
        mjv_makeConnector(g, mjGEOM_LINE, line.width * pixel_scale, a[0], a[1], a[2], b[0], b[1],
                          b[2]);
      } else {
        // A capsule connector's width is its radius.
        mjv_makeConnector(g, mjGEOM_CAPSULE, 0.5 * line.width, a[0], a[1], a[2], b[0], b[1], b[2]);
      }
    }
  }
  for (const Marker& marker : overlay.markers) {
    mjvGeom* g = NewDecorGeom(&scene_, marker.rgba);
    const mjtNum size[3] = {marker.radius, marker.radius, marker.radius};
    mjv_initGeom(g, mjGEOM_SPHERE, size, marker.pos.data(), nullptr, marker.rgba.data());
  }
}

void OffscreenRenderer::DrawText(const TextOverlay& text) {
  const std::pair<const std::string*, int> corners[] = {{&text.top_left, mjGRID_TOPLEFT},
                                                        {&text.top_right, mjGRID_TOPRIGHT},
                                                        {&text.bottom_left, mjGRID_BOTTOMLEFT},
                                                        {&text.bottom_right, mjGRID_BOTTOMRIGHT}};
  for (const auto& [lines, grid] : corners) {
    if (!lines->empty())
      mjr_overlay(mjFONT_NORMAL, grid, viewport_, lines->c_str(), nullptr, &context_);
  }
}

void OffscreenRenderer::Render(const mjData* data, const CameraSpec& camera, const Overlay& overlay,
                               Image* out) {
  if (data == nullptr) throw std::invalid_argument("OffscreenRenderer::Render: data is null");
  if (out == nullptr) throw std::invalid_argument("OffscreenRenderer::Render: out is null");
  for (const Polyline& line : overlay.polylines) {
    if (!(line.width > 0.0)) {
      throw std::invalid_argument("OffscreenRenderer::Render: polyline width must be > 0, got " +
                                  std::to_string(line.width));
    }
  }
  for (const Marker& marker : overlay.markers) {
    if (!(marker.radius > 0.0)) {
      throw std::invalid_argument("OffscreenRenderer::Render: marker radius must be > 0 m, got " +
                                  std::to_string(marker.radius));
    }
  }
  SetCamera(camera);
  gl_.MakeCurrent();

  vis_options_.flags[mjVIS_RANGEFINDER] = overlay.show_rangefinder_rays ? 1 : 0;
  // See the header: mjv_updateScene only reads `data` unless the scene is full.
  mjv_updateScene(model_, const_cast<mjData*>(data), &vis_options_, nullptr, &camera_, mjCAT_ALL,
                  &scene_);
  // A full scene means MuJoCo may have dropped model geoms (it only warns).
  if (scene_.ngeom >= scene_.maxgeom) {
    throw std::length_error("OffscreenRenderer::Render: the model's own geoms fill the scene (" +
                            std::to_string(scene_.maxgeom) +
                            " geoms); raise Options::max_scene_geoms");
  }
  const std::size_t extra = overlay.GeomCount();
  if (extra > static_cast<std::size_t>(scene_.maxgeom - scene_.ngeom)) {
    throw std::length_error("OffscreenRenderer::Render: overlay needs " + std::to_string(extra) +
                            " geoms but only " + std::to_string(scene_.maxgeom - scene_.ngeom) +
                            " of " + std::to_string(scene_.maxgeom) +
                            " are free; raise Options::max_scene_geoms");
  }
  AppendOverlay(overlay);

  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjr_render(viewport_, &scene_, &context_);
  DrawText(overlay.text);
  mjr_readPixels(bottom_up_.data(), nullptr, viewport_, &context_);
  if (const int error = mjr_getError(); error != 0) {
    char code[16];
    std::snprintf(code, sizeof(code), "0x%04x", static_cast<unsigned>(error));
    throw std::runtime_error(std::string("OffscreenRenderer::Render: OpenGL error ") + code);
  }

  // OpenGL's origin is the bottom-left corner; Image rows are top-down.
  const int w = options_.width;
  const int h = options_.height;
  const std::size_t row = 3 * static_cast<std::size_t>(w);
  out->width = w;
  out->height = h;
  out->rgb.resize(row * static_cast<std::size_t>(h));
  for (int y = 0; y < h; ++y) {
    std::memcpy(out->rgb.data() + row * static_cast<std::size_t>(y),
                bottom_up_.data() + row * static_cast<std::size_t>(h - 1 - y), row);
  }
}

}  // namespace testbed::sim
