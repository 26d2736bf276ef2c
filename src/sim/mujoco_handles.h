// Owning handles for MuJoCo objects and checked model loading (errors:
// kubir::Error, sim/error.h).
#ifndef KUBIR_SIM_MUJOCO_HANDLES_H_
#define KUBIR_SIM_MUJOCO_HANDLES_H_

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "sim/error.h"  // kubir::Error, thrown here

namespace kubir {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Loads an MJCF file; throws kubir::Error naming the file and MuJoCo's
// message when the file is missing or does not compile.
ModelPtr LoadModel(const std::string& path);

// Compiles MJCF given as a string (tests, generated variants). `origin` names
// the source in error messages; relative includes resolve against `dir`.
ModelPtr LoadModelFromString(const std::string& xml, const std::string& origin,
                             const std::string& dir = "");

// Allocates mjData for m; throws on failure.
DataPtr MakeData(const mjModel* m);

// Project paths: the source tree (model/, scenarios/) and the plugin folder
// the build writes; both fixed at configure time.
std::string SourceDir();
std::string DefaultModelPath();  // <source>/model/scene.xml
std::string BuiltinPluginDir();

}  // namespace kubir

#endif  // KUBIR_SIM_MUJOCO_HANDLES_H_
