// Typed access to the model's <custom> numerics (docs/CONVENTIONS.md).
#ifndef KUBIR_SIM_MODEL_DATA_H_
#define KUBIR_SIM_MODEL_DATA_H_

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace kubir {

// data of the numeric `name`; empty if the model has none of that name
std::vector<double> Numeric(const mjModel* m, const std::string& name);

// data of `name`, which must have exactly `size` values; throws kubir::Error
std::vector<double> RequireNumeric(const mjModel* m, const std::string& name,
                                   int size);

// name of object `id` of `type`, "" when unnamed
std::string Name(const mjModel* m, mjtObj type, int id);

// id of a named object; throws kubir::Error naming the kind and the name
int RequireId(const mjModel* m, mjtObj type, const std::string& name);

}  // namespace kubir

#endif  // KUBIR_SIM_MODEL_DATA_H_
