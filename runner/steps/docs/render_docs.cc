// What `testbed describe render` prints; ParseRenderSettings is checked
// against it.
#include "runner/steps/step_docs.h"

namespace testbed::runner {

const KeyTable& RenderKeys() {
  static const KeyTable keys{
      "render",
      {{"camera", "string | map", "", "auto", "",
        "a named MJCF camera of the model (testbed describe cameras MODEL lists them); auto, the "
        "free camera auto-framed; or a map placing the free camera"},
       {"camera.lookat_m", "vector[3]", "m", "(auto-framed)", "",
        "the point the free camera looks at, world frame; auto: the centre of the box around the "
        "robots (each as the cylinder it sweeps about its base), the instruments and what the "
        "step draws, at the first frame"},
       {"camera.distance_m", "number", "m", "(auto-framed)", "> 0",
        "the free camera's distance from lookat_m; auto: the nearest at which that box fills "
        "the frame (5 % margin)"},
       {"camera.azimuth_deg", "number", "deg", "135", "in [-360, 360]",
        "the free camera's azimuth about the world z axis"},
       {"camera.elevation_deg", "number", "deg", "-20", "in [-90, 90]",
        "the free camera's elevation (negative: looking down)"},
       {"width_px", "integer", "px", "640", "in [16, 3840]", "frame width"},
       {"height_px", "integer", "px", "480", "in [16, 2160]", "frame height"},
       {"fps", "number", "1/s", "30", "in [1, 1000]",
        "frames per second of simulated time (the first at the step's start)"},
       {"frames", "integer", "", "0", "in [0, 100000]",
        "the most frames to write; 0: as many as the step lasts. A count the step cannot reach "
        "at fps (more than floor(duration · fps) + 1) gives a warning, and the frames there are"},
       {"show_rangefinders", "bool", "", "false", "",
        "draw the rangefinder (ToF) beams of the model"},
       {"quality", "enum{report|fast}", "", "report", "",
        "report: the model's shadows, floor reflection and anti-aliasing; fast: none of them "
        "(about 7x faster frames of scene.xml)"}}};
  return keys;
}

}  // namespace testbed::runner
