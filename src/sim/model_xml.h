// The model that ran, as one self-contained MJCF text (a run folder's
// model.xml): MuJoCo's mj_saveLastXML of the last XML compiled, with the
// values of the given mjModel copied back into it. Call it right after the
// model is loaded and changed (terrain, model_overrides), before any other
// XML is compiled in the process. 2.2.2 copies the values back (masses,
// inertias, gears, ranges, armature, custom numerics: checked in
// tests/runner_terrain_test.cc) but prints numbers with 6 significant
// digits, so model.xml is the model to 5e-6 relative; model.mjb beside it
// is exact (docs/TERRAIN.md).
#ifndef KUBIR_SIM_MODEL_XML_H_
#define KUBIR_SIM_MODEL_XML_H_

#include <mujoco/mujoco.h>

#include <string>

namespace kubir {

// the last compiled XML with `m`'s values; throws kubir::Error when MuJoCo
// refuses (no XML was compiled, or `m` is not of it)
std::string SaveLastModelXml(const mjModel* m);

// `m` as MuJoCo's binary model file (mj_saveModel, a run folder's
// model.mjb): every number exact; mj_loadModel reads it
std::string ModelBinary(const mjModel* m);

}  // namespace kubir

#endif  // KUBIR_SIM_MODEL_XML_H_
