#include "render/renderer.h"

#include <algorithm>
#include <cstring>

#include "sim/mujoco_handles.h"
#include "sim/terrain_geoms.h"

namespace kubir::render {

namespace {

constexpr int kPrettySamples = 4;        // multisampling of the pretty preset
constexpr int kPrettyShadowSize = 4096;  // shadow map side [texels]
constexpr int kSceneGeomMargin = 500;    // decor geoms (contacts, frames...)
constexpr int kTextBufferSize = 256;

// font size readable at the output resolution
int FontScale(int height) {
  if (height < 600) return mjFONTSCALE_100;
  if (height < 1000) return mjFONTSCALE_150;
  return mjFONTSCALE_200;
}

void ApplyQualityFlags(Quality q, mjvScene* scn) {
  const mjtByte on = q == Quality::kPretty ? 1 : 0;
  scn->flags[mjRND_SHADOW] = on;
  scn->flags[mjRND_REFLECTION] = on;
  scn->flags[mjRND_SKYBOX] = on;
  scn->flags[mjRND_HAZE] = on;
  scn->flags[mjRND_FOG] = 0;
  scn->flags[mjRND_WIREFRAME] = 0;
  scn->flags[mjRND_SEGMENT] = 0;
  scn->flags[mjRND_IDCOLOR] = 0;
}

}  // namespace

Quality ParseQuality(const std::string& name) {
  if (name == "fast") return Quality::kFast;
  if (name == "pretty") return Quality::kPretty;
  throw Error("render: unknown quality '" + name +
              "'; valid qualities: fast, pretty");
}

const char* QualityName(Quality q) {
  return q == Quality::kPretty ? "pretty" : "fast";
}

Renderer::Renderer(const mjModel* m, int width, int height, Quality quality)
    : m_(m), width_(width), height_(height), quality_(quality) {
  if (!m) throw Error("render: no model");
  gl_ = std::make_unique<GlContext>(width, height);

  // private model copy: offscreen buffer size and quality for the context
  ModelPtr mc(mj_copyModel(nullptr, m));
  if (!mc) throw Error("render: cannot copy the model");
  mc->vis.global.offwidth = std::max(mc->vis.global.offwidth, width);
  mc->vis.global.offheight = std::max(mc->vis.global.offheight, height);
  if (quality == Quality::kPretty) {
    mc->vis.quality.offsamples = kPrettySamples;
    mc->vis.quality.shadowsize =
        std::max(mc->vis.quality.shadowsize, kPrettyShadowSize);
  } else {
    mc->vis.quality.offsamples = 0;
  }

  mjr_defaultContext(&con_);
  mjr_makeContext(mc.get(), &con_, FontScale(height));
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN || con_.offWidth < width ||
      con_.offHeight < height) {
    mjr_freeContext(&con_);
    throw Error("render: MuJoCo could not create a " + std::to_string(width) +
                "x" + std::to_string(height) + " offscreen framebuffer");
  }

  mjv_defaultScene(&scn_);
  mjv_makeScene(
      m, &scn_,
      m->ngeom + m->nsite + m->njnt + kSceneGeomMargin + MaxOverlayGeoms());
  ApplyQualityFlags(quality, &scn_);
  mjv_defaultOption(&opt_);
  std::fill(std::begin(opt_.sitegroup), std::end(opt_.sitegroup), 0);
  mjv_defaultPerturb(&pert_);
  cam_ = ResolveCamera(m, CameraSpec::Track());
  style_.terrain = TerrainBoxesFromModel(m);

  const size_t n = static_cast<size_t>(width) * height * 3;
  raw_.resize(n);
  pixels_.reserve(n);
}

Renderer::~Renderer() {
  gl_->MakeCurrent();
  mjv_freeScene(&scn_);
  mjr_freeContext(&con_);
}

void Renderer::SetCamera(const CameraSpec& spec) {
  cam_ = ResolveCamera(m_, spec);
}

const unsigned char* Renderer::Render(mjData* d, const OverlayState* overlay) {
  gl_->MakeCurrent();

  // abstract scene: model geoms, then overlay geoms
  cam_.Update(d);
  mjv_updateScene(m_, d, &opt_, &pert_, &cam_.cam, mjCAT_ALL, &scn_);
  dropped_ = 0;
  if (overlay) dropped_ = AddOverlayGeoms(*overlay, flags_, style_, &scn_);

  // draw into the offscreen buffer, text last
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  mjr_render(viewport, &scn_, &con_);
  if (overlay && flags_.text) {
    char labels[kTextBufferSize];
    char values[kTextBufferSize];
    FormatOverlayText(*overlay, labels, values, kTextBufferSize);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, labels, values, &con_);
  }

  if (draw2d_) draw2d_(viewport, &con_);

  // read back and flip to top row first
  mjr_readPixels(raw_.data(), nullptr, viewport, &con_);
  pixels_.resize(raw_.size());
  const size_t row = static_cast<size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y) {
    std::memcpy(pixels_.data() + row * y, raw_.data() + row * (height_ - 1 - y),
                row);
  }
  return pixels_.data();
}

bool Renderer::Project(const mjtNum pos[3], double* col, double* row) const {
  const mjvGLCamera c = mjv_averageCamera(&scn_.camera[0], &scn_.camera[1]);
  // camera frame: right = forward x up
  double f[3] = {c.forward[0], c.forward[1], c.forward[2]};
  double u[3] = {c.up[0], c.up[1], c.up[2]};
  double r[3];
  mju_cross(r, f, u);
  double v[3] = {pos[0] - c.pos[0], pos[1] - c.pos[1], pos[2] - c.pos[2]};
  const double z = mju_dot3(v, f);
  if (z <= 0) return false;
  // perspective onto the near plane, frustum widened to the aspect ratio
  const double xn = mju_dot3(v, r) * c.frustum_near / z;
  const double yn = mju_dot3(v, u) * c.frustum_near / z;
  const double half_w =
      0.5 * width_ / height_ * (c.frustum_top - c.frustum_bottom);
  const double left = c.frustum_center - half_w;
  *col = (xn - left) / (2 * half_w) * width_;
  *row = (c.frustum_top - yn) / (c.frustum_top - c.frustum_bottom) * height_;
  return true;
}

}  // namespace kubir::render
