// What the model is, as `kubir model info --json` prints it and the Python
// module's kubir.model_info() returns it: DOF, actuated joints by group,
// mass, height, four-bar loops, actuators.
#ifndef KUBIR_RUNNER_MODEL_INFO_H_
#define KUBIR_RUNNER_MODEL_INFO_H_

#include <nlohmann/json.hpp>
#include <string>

namespace kubir {

// Loads the MJCF file `path` and evaluates it in keyframe `pose` ("qpos0":
// the reference pose; "stand" on a model without keyframes is qpos0 too).
// Throws kubir::Error on a file that does not load or an unknown keyframe;
// a MuJoCo warning of the evaluated pose goes to `warning` (empty: none).
nlohmann::json ModelInfo(const std::string& path, const std::string& pose,
                         std::string* warning);

}  // namespace kubir

#endif  // KUBIR_RUNNER_MODEL_INFO_H_
