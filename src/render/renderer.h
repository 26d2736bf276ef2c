// Offscreen renderer: draws an mjData with MuJoCo's renderer into an RGB
// buffer (rows top first), with optional overlays.
#ifndef KUBIR_RENDER_RENDERER_H_
#define KUBIR_RENDER_RENDERER_H_

#include <mujoco/mujoco.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/gl_context.h"
#include "render/overlay.h"

namespace kubir::render {

// fast: no shadows, reflections, skybox, haze or multisampling (for long
// runs); pretty: shadows, reflections, skybox, 4x multisampling.
enum class Quality { kFast, kPretty };

// "fast" / "pretty"; throws kubir::Error otherwise.
Quality ParseQuality(const std::string& name);
const char* QualityName(Quality q);

class Renderer {
 public:
  // m must outlive the renderer. If the model's offscreen buffer
  // (<visual><global offwidth offheight>) is smaller than width x height, it
  // is enlarged on a private copy used only to create the GL context.
  // Creates its own OSMesa context; throws kubir::Error on failure.
  Renderer(const mjModel* m, int width, int height,
           Quality quality = Quality::kFast);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Camera for the next frames (default: track). Throws kubir::Error listing
  // the valid names for an unknown model camera.
  void SetCamera(const CameraSpec& spec);
  void SetOverlayFlags(const OverlayFlags& flags) { flags_ = flags; }
  OverlayStyle& overlay_style() { return style_; }
  // MuJoCo visual options (geom / site groups...). Sites are hidden by default.
  mjvOption& options() { return opt_; }

  // Renders d: positions must be current (mj_forward, or mj_kinematics +
  // mj_comPos + mj_camlight in a replay). overlay may be null (no overlays).
  // Returns width*height*3 bytes, RGB, top row first, valid until the next
  // call. Not const on d only because mjv_updateScene takes mjData*.
  const unsigned char* Render(mjData* d, const OverlayState* overlay = nullptr);

  // The live viewer's handles (src/viewer): the camera of the next frames
  // (mouse moves), the perturbation drawn with the scene (a selected body,
  // a drag), the scene of the last frame (mjv_select), and a 2D drawing
  // step after the scene and the text, before the pixels are read (plots
  // with mjr_figure, panels): called with the viewport and the context.
  ResolvedCamera& camera() { return cam_; }
  mjvPerturb& perturb() { return pert_; }
  const mjvScene& scene() const { return scn_; }
  using Draw2d = std::function<void(const mjrRect& viewport, mjrContext* con)>;
  void SetDraw2d(Draw2d draw) { draw2d_ = std::move(draw); }

  // Last frame (empty before the first Render).
  const std::vector<unsigned char>& pixels() const { return pixels_; }

  // Projects a world point with the camera of the last frame; returns false
  // if it is behind the camera. col/row in pixels from the top-left corner.
  bool Project(const mjtNum pos[3], double* col, double* row) const;

  // Overlay geoms that did not fit the scene in the last frame.
  int dropped_geoms() const { return dropped_; }

  int width() const { return width_; }
  int height() const { return height_; }
  Quality quality() const { return quality_; }
  const mjModel* model() const { return m_; }

 private:
  const mjModel* m_;
  int width_;
  int height_;
  Quality quality_;
  std::unique_ptr<GlContext> gl_;
  mjrContext con_;
  mjvScene scn_;
  mjvOption opt_;
  mjvPerturb pert_;
  ResolvedCamera cam_;
  OverlayFlags flags_;
  OverlayStyle style_;
  int dropped_ = 0;
  Draw2d draw2d_;
  std::vector<unsigned char> raw_;     // bottom row first, from GL
  std::vector<unsigned char> pixels_;  // top row first
};

}  // namespace kubir::render

#endif  // KUBIR_RENDER_RENDERER_H_
