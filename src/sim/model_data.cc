#include "sim/model_data.h"

#include "sim/mujoco_handles.h"

namespace kubir {

std::vector<double> Numeric(const mjModel* m, const std::string& name) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name.c_str());
  if (id < 0) return {};
  const mjtNum* p = m->numeric_data + m->numeric_adr[id];
  return std::vector<double>(p, p + m->numeric_size[id]);
}

std::vector<double> RequireNumeric(const mjModel* m, const std::string& name,
                                   int size) {
  std::vector<double> v = Numeric(m, name);
  if (v.empty()) {
    throw Error("model: missing <custom><numeric name=\"" + name + "\">");
  }
  if (static_cast<int>(v.size()) != size) {
    throw Error("model: numeric '" + name + "' has " +
                std::to_string(v.size()) + " values, expected " +
                std::to_string(size));
  }
  return v;
}

std::string Name(const mjModel* m, mjtObj type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? std::string(n) : std::string();
}

int RequireId(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    static const char* kinds[] = {
        "unknown",  "body",     "xbody",   "joint",   "dof",      "geom",
        "site",     "camera",   "light",   "mesh",    "skin",     "hfield",
        "texture",  "material", "pair",    "exclude", "equality", "tendon",
        "actuator", "sensor",   "numeric", "text",    "tuple",    "key"};
    const char* kind =
        (type >= 0 && type < static_cast<int>(sizeof(kinds) / sizeof(kinds[0])))
            ? kinds[type]
            : "object";
    throw Error(std::string("model: no ") + kind + " named '" + name + "'");
  }
  return id;
}

}  // namespace kubir
