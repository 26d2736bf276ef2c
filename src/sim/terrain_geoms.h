// The terrain's boxes as the compiled model has them: every box geom whose
// name begins with `terrain_` (sim/terrain.h writes them). Header-only
// (MuJoCo and analytic/terrain_surface.h), so a controller plugin that links
// no KUBIR library reads the same ground the runner built.
#ifndef KUBIR_SIM_TERRAIN_GEOMS_H_
#define KUBIR_SIM_TERRAIN_GEOMS_H_

#include <mujoco/mujoco.h>

#include <cstring>
#include <vector>

#include "analytic/terrain_surface.h"

namespace kubir {

inline constexpr const char* kTerrainGeomPrefix = "terrain_";

// a terrain geom: a box named terrain_...
inline bool IsTerrainGeom(const mjModel* m, int g) {
  const char* n = mj_id2name(m, mjOBJ_GEOM, g);
  return n && std::strncmp(n, kTerrainGeomPrefix,
                           std::strlen(kTerrainGeomPrefix)) == 0;
}

// the model's terrain boxes in the world frame (their body's pose at
// qpos0: terrain geoms sit on the world body, so that is their pose)
inline std::vector<TerrainBox> TerrainBoxesFromModel(const mjModel* m) {
  std::vector<TerrainBox> out;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!IsTerrainGeom(m, g) || m->geom_type[g] != mjGEOM_BOX ||
        m->geom_bodyid[g] != 0)
      continue;
    TerrainBox b;
    mjtNum mat[9];
    mju_quat2Mat(mat, m->geom_quat + 4 * g);
    for (int r = 0; r < 3; ++r) {
      b.center[r] = m->geom_pos[3 * g + r];
      b.half[r] = m->geom_size[3 * g + r];
      for (int c = 0; c < 3; ++c) b.rot(r, c) = mat[3 * r + c];
    }
    out.push_back(b);
  }
  return out;
}

}  // namespace kubir

#endif  // KUBIR_SIM_TERRAIN_GEOMS_H_
