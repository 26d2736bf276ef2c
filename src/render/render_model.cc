#include "render/render_model.h"

#include <algorithm>

namespace kubir::render {

namespace {

// fast preset tessellation (MuJoCo's defaults 28 / 16): measured on this
// 2-core llvmpipe machine, 1280x720 frames ~20 % faster (docs/VIDEO.md);
// coarser gains nothing more and shows facets
constexpr int kFastSlices = 12;
constexpr int kFastStacks = 6;

}  // namespace

ModelPtr RenderModel(const mjModel* m, Quality quality) {
  ModelPtr c(mj_copyModel(nullptr, m));
  if (!c) throw Error("video: cannot copy the model");
  if (quality == Quality::kFast) {
    c->vis.quality.numslices = std::min(c->vis.quality.numslices, kFastSlices);
    c->vis.quality.numstacks = std::min(c->vis.quality.numstacks, kFastStacks);
  }
  return c;
}

}  // namespace kubir::render
