// The model the renderer draws for a quality preset.
#ifndef KUBIR_RENDER_RENDER_MODEL_H_
#define KUBIR_RENDER_RENDER_MODEL_H_

#include <mujoco/mujoco.h>

#include "render/renderer.h"
#include "sim/mujoco_handles.h"

namespace kubir::render {

// A copy of m whose `fast` preset tessellates capsules / cylinders / spheres
// more coarsely (llvmpipe spends most of a 1280x720 frame on vertices, not
// pixels); `pretty` keeps m's visual settings.
ModelPtr RenderModel(const mjModel* m, Quality quality);

}  // namespace kubir::render

#endif  // KUBIR_RENDER_RENDER_MODEL_H_
