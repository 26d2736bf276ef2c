#include "runner/scenario.h"

#include <dirent.h>
#include <sys/stat.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <map>
#include <sstream>

#include "runner/yaml_document.h"
#include "sim/error.h"

namespace kubir {

namespace {

bool IsFile(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() &&
         s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string Join(const std::string& a, const std::string& b) {
  if (b.empty() || b[0] == '/' || a.empty()) return b;
  return a + "/" + b;
}

std::string FormatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Checks one YAML document against the schema; every message names the
// origin, the line and the dotted key path.
class Reader {
 public:
  explicit Reader(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void Fail(const YAML::Node& n, const std::string& path,
                         const std::string& what) const {
    Fail(n.Mark().line, path, what);
  }
  [[noreturn]] void Fail(int line0, const std::string& path,
                         const std::string& what) const {
    std::string where = origin_;
    if (line0 >= 0) where += ":" + std::to_string(line0 + 1);
    throw Error(where + ": '" + path + "': " + what);
  }

  // a map whose keys are all in `allowed`
  void Map(const YAML::Node& n, const std::string& path,
           std::initializer_list<const char*> allowed) const {
    if (!n.IsMap()) Fail(n, path, "expected a map of keys");
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string key = it->first.Scalar();
      bool ok = std::any_of(allowed.begin(), allowed.end(),
                            [&](const char* a) { return key == a; });
      if (!ok) {
        std::string list;
        for (const char* a : allowed)
          list += std::string(list.empty() ? "" : ", ") + a;
        Fail(it->first, Dotted(path, key),
             "unknown key (allowed here: " + list + ")");
      }
    }
  }

  std::string String(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(n, path, "expected a text value");
    return n.Scalar();
  }
  std::string Name(const YAML::Node& n, const std::string& path) const {
    std::string s = String(n, path);
    if (s.empty()) Fail(n, path, "must not be empty");
    return s;
  }

  double Number(const YAML::Node& n, const std::string& path, double lo,
                double hi, bool lo_open = false) const {
    if (!n.IsScalar()) Fail(n, path, "expected a number");
    const std::string& s = n.Scalar();
    double v = 0;
    if (!ParseDecimal(s, &v)) {
      Fail(n, path,
           "expected a finite number, got '" + s +
               "' (plain decimal notation only)");
    }
    if (v > hi || v < lo || (lo_open && v == lo)) {
      Fail(n, path,
           "value " + s + " is outside " + (lo_open ? "(" : "[") +
               FormatNumber(lo) + ", " + FormatNumber(hi) + "]");
    }
    return v;
  }

  std::uint64_t Unsigned(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(n, path, "expected a non-negative integer");
    const std::string& s = n.Scalar();
    char* end = nullptr;
    errno = 0;
    unsigned long long v = std::strtoull(s.c_str(), &end, 10);
    if (s.empty() || s[0] == '-' || s[0] == '+' || *end != '\0' ||
        errno == ERANGE) {
      Fail(n, path, "expected a non-negative integer, got '" + s + "'");
    }
    return v;
  }

  int Integer(const YAML::Node& n, const std::string& path, int lo,
              int hi) const {
    double v = Number(n, path, lo, hi);
    if (v != std::floor(v))
      Fail(n, path, "expected an integer, got '" + n.Scalar() + "'");
    return static_cast<int>(v);
  }

  bool Bool(const YAML::Node& n, const std::string& path) const {
    std::string s = String(n, path);
    if (s == "true") return true;
    if (s == "false") return false;
    Fail(n, path, "expected true or false, got '" + s + "'");
  }

  Eigen::Vector3d Vec3(const YAML::Node& n, const std::string& path,
                       double max_abs) const {
    if (!n.IsSequence() || n.size() != 3)
      Fail(n, path, "expected a list of 3 numbers");
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      v[i] =
          Number(n[i], path + "[" + std::to_string(i) + "]", -max_abs, max_abs);
    }
    return v;
  }

  // controller.params: nested maps become dotted keys, lists of scalars
  // lists, lists of maps dotted keys with the element's index
  void Flatten(const YAML::Node& n, const std::string& key, Params* out) const {
    const std::string path = Dotted("controller.params", key);
    if (n.IsMap()) {
      if (n.size() == 0 && !key.empty())
        Fail(n, path, "has no value (an empty map)");
      for (auto it = n.begin(); it != n.end(); ++it) {
        Flatten(it->second, Dotted(key, it->first.Scalar()), out);
      }
      return;
    }
    Params::Value v;
    v.line = n.Mark().line + 1;
    if (n.IsScalar()) {
      v.items.push_back(n.Scalar());
    } else if (n.IsSequence() && n.size() > 0 && n[0].IsMap()) {
      // a list of maps: element i's keys become key.<i>.<field>
      for (std::size_t i = 0; i < n.size(); ++i) {
        if (!n[i].IsMap())
          Fail(n[i], path, "a list of maps must hold only maps");
        Flatten(n[i], Dotted(key, std::to_string(i)), out);
      }
      return;
    } else if (n.IsSequence()) {
      v.is_list = true;
      for (const YAML::Node& e : n) {
        if (!e.IsScalar())
          Fail(e, path, "lists of parameters must hold plain values");
        v.items.push_back(e.Scalar());
      }
    } else {
      Fail(n, path, "has no value");
    }
    out->Set(key, std::move(v));
  }

  // no map anywhere below `n` names a key twice (yaml-cpp keeps both and
  // lookups find the first)
  void NoDuplicateKeys(const YAML::Node& n, const std::string& path) const {
    if (n.IsSequence()) {
      for (size_t i = 0; i < n.size(); ++i)
        NoDuplicateKeys(n[i], path + "[" + std::to_string(i) + "]");
    }
    if (!n.IsMap()) return;
    std::map<std::string, int> seen;  // key -> 0-based line
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string key =
          it->first.IsScalar() ? it->first.Scalar() : std::string("?");
      const auto [at, fresh] = seen.emplace(key, it->first.Mark().line);
      if (!fresh) {
        Fail(it->first, Dotted(path, key),
             "duplicate key (first at line " + std::to_string(at->second + 1) +
                 ")");
      }
      NoDuplicateKeys(it->second, Dotted(path, key));
    }
  }

  static std::string Dotted(const std::string& a, const std::string& b) {
    return a.empty() ? b : a + "." + b;
  }

 private:
  std::string origin_;
};

// a model path: absolute, or relative to the scenario's folder, then the
// project source folder
std::string ResolveModel(const Reader& r, const YAML::Node& n,
                         const std::string& dir) {
  std::string p = r.Name(n, "model");
  if (p[0] == '/') {
    if (!IsFile(p)) r.Fail(n, "model", "file '" + p + "' not found");
    return p;
  }
  for (const std::string& base : {dir, SourceDir()}) {
    std::string c = Join(base, p);
    if (IsFile(c)) return c;
  }
  r.Fail(n, "model",
         "file '" + p + "' not found in '" + dir + "' nor in '" + SourceDir() +
             "'");
}

void ReadOutputs(const Reader& r, const YAML::Node& n, Scenario* s) {
  r.Map(n, "outputs", {"log_period", "model_mjb", "video"});
  if (n["model_mjb"])
    s->model_mjb = r.Bool(n["model_mjb"], "outputs.model_mjb");
  if (n["log_period"]) {
    s->log_period =
        r.Number(n["log_period"], "outputs.log_period", 0, 10, true);
  }
  if (const YAML::Node v = n["video"]) {
    r.Map(v, "outputs.video",
          {"file", "width", "height", "fps", "camera", "overlay"});
    VideoOptions& o = s->video;
    if (v["file"]) o.file = r.Name(v["file"], "outputs.video.file");
    if (v["width"])
      o.width = r.Integer(v["width"], "outputs.video.width", 16, 4096);
    if (v["height"])
      o.height = r.Integer(v["height"], "outputs.video.height", 16, 4096);
    if (v["fps"]) o.fps = r.Number(v["fps"], "outputs.video.fps", 1, 240);
    if (v["camera"]) o.camera = r.Name(v["camera"], "outputs.video.camera");
    if (v["overlay"]) o.overlay = r.Bool(v["overlay"], "outputs.video.overlay");
  }
}

void ReadDisturbances(const Reader& r, const YAML::Node& n, Scenario* s) {
  if (!n.IsSequence()) r.Fail(n, "disturbances", "expected a list of pushes");
  for (size_t i = 0; i < n.size(); ++i) {
    const YAML::Node e = n[i];
    const std::string path = "disturbances[" + std::to_string(i) + "]";
    r.Map(e, path,
          {"type", "body", "force", "impulse", "point", "torque", "start",
           "duration"});
    if (e["type"] && r.String(e["type"], path + ".type") != "push") {
      r.Fail(e["type"], path + ".type", "only 'push' is available");
    }
    if (e["force"] && e["impulse"]) {
      r.Fail(e["impulse"], path + ".impulse",
             "give either 'force' or 'impulse', not both");
    }
    if (!e["force"] && !e["impulse"])
      r.Fail(e, path + ".force", "missing (required, or 'impulse')");
    for (const char* req : {"body", "start", "duration"}) {
      if (!e[req]) r.Fail(e, path + "." + req, "missing (required)");
    }
    Push p;
    p.line = e.Mark().line + 1;
    p.body = r.Name(e["body"], path + ".body");
    // MuJoCo applies no force to the world body: such a push does nothing
    if (p.body == "world")
      r.Fail(e["body"], path + ".body",
             "'world' cannot be pushed (it does not move): name a body of "
             "the robot, e.g. pelvis or trunk");
    p.start = r.Number(e["start"], path + ".start", 0, 3600);
    p.duration = r.Number(e["duration"], path + ".duration", 0, 3600, true);
    constexpr double kMaxForce = kMaxPushForce;
    if (e["force"]) p.force = r.Vec3(e["force"], path + ".force", kMaxForce);
    if (e["impulse"]) {
      // 1000 N s: 11 m/s on 92 kg, far beyond any push a robot recovers
      const Eigen::Vector3d j = r.Vec3(e["impulse"], path + ".impulse", 1000);
      p.force = j / p.duration;
      if (p.force.cwiseAbs().maxCoeff() > kMaxForce) {
        r.Fail(e["impulse"], path + ".impulse",
               "gives a force above " + FormatNumber(kMaxForce) + " N over " +
                   FormatNumber(p.duration) + " s (a longer duration?)");
      }
    }
    // 2 m: no body of the robot is larger
    if (e["point"]) p.point = r.Vec3(e["point"], path + ".point", 2);
    if (e["torque"])
      p.torque = r.Vec3(e["torque"], path + ".torque", kMaxPushTorque);
    s->pushes.push_back(p);
  }
}

// one entry of a map of motor groups: where it stands and what it holds
struct GroupEntry {
  std::string group;  // checked: a group name
  int line = 0;       // the group key's line
  std::string path;   // "<name>.<group>", for messages
  YAML::Node values;  // a map of `keys` only, not empty
};

// a map of motor groups (model_overrides.motors, drive_overrides), not
// empty: `read` is called on each entry, whose group name and keys are
// checked here
template <typename ReadEntry>
void ReadGroupMap(const Reader& r, const YAML::Node& n, const std::string& name,
                  std::initializer_list<const char*> keys, ReadEntry read) {
  if (!n.IsMap() || n.size() == 0) {
    std::string list;
    for (const char* k : keys)
      list += std::string(list.empty() ? "" : ", ") + k;
    r.Fail(n, name, "expected a map of group: {" + list + "}");
  }
  for (auto it = n.begin(); it != n.end(); ++it) {
    GroupEntry e;
    e.group = it->first.Scalar();
    e.line = it->first.Mark().line + 1;
    e.path = name + "." + e.group;
    e.values = it->second;
    const bool name_ok =
        !e.group.empty() &&
        std::all_of(e.group.begin(), e.group.end(), [](char c) {
          return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
        });
    if (!name_ok)
      r.Fail(it->first, e.path,
             "expected a group name (all, leg, arm, head, screw, a joint kind "
             "such as knee, or an actuator such as left_knee)");
    r.Map(e.values, e.path, keys);
    if (e.values.size() == 0)
      r.Fail(e.values, e.path, "has no value (an empty map)");
    read(e);
  }
}

// an optional number of a group entry in [lo, hi]: into *v, and its line
// into *line (when given)
void ReadEntryNumber(const Reader& r, const GroupEntry& e, const char* key,
                     double lo, double hi, double* v, int* line = nullptr) {
  const YAML::Node n = e.values[key];
  if (!n) return;
  *v = r.Number(n, e.path + "." + key, lo, hi);
  if (line) *line = n.Mark().line + 1;
}

// `model_overrides`: the values are checked here, the groups against the
// model when it is loaded (ApplyModelOverrides)
void ReadModelOverrides(const Reader& r, const YAML::Node& n, Scenario* s) {
  r.Map(n, "model_overrides",
        {"motors", "body_mass_scale", "noslip_iterations"});
  if (const YAML::Node ns = n["noslip_iterations"]) {
    // MuJoCo's noslip pass (docs/TERRAIN.md); 0 turns it off, 1000 is far
    // past the 20 that remove the slope's creep
    s->overrides.noslip_iterations =
        r.Integer(ns, "model_overrides.noslip_iterations", 0, 1000);
  }
  if (const YAML::Node b = n["body_mass_scale"]) {
    // a tenth to ten times the mass: a design variant, not another robot
    s->overrides.body_mass_scale =
        r.Number(b, "model_overrides.body_mass_scale", 0.1, 10);
    s->overrides.body_mass_line = b.Mark().line + 1;
  }
  const YAML::Node ms = n["motors"];
  if (!ms) return;
  ReadGroupMap(
      r, ms, "model_overrides.motors",
      {"rating_scale", "ctrlrange_scale", "screw_lead"},
      [&](const GroupEntry& e) {
        MotorOverride mo;
        mo.group = e.group;
        mo.line = e.line;
        // 1/100 .. 100 times the motor: a design range, not a typo
        ReadEntryNumber(r, e, "rating_scale", 0.01, 100, &mo.rating_scale);
        ReadEntryNumber(r, e, "ctrlrange_scale", 0.01, 100,
                        &mo.ctrlrange_scale);
        // 0.2 .. 50 mm: the leads ball screws are made with
        ReadEntryNumber(r, e, "screw_lead", 0.0002, 0.05, &mo.screw_lead);
        s->overrides.motors.push_back(mo);
      });
}

// `drive_overrides.<group>.motor_constants`: each constant checked against
// the range of small DC motors (maxon's RE 8 to RE 65 and beyond); the
// no-load speed's line into *n0_line
void ReadMotorConstants(const Reader& r, const YAML::Node& n,
                        const std::string& path, MotorConstants* c,
                        int* n0_line) {
  struct Key {
    const char* name;
    double lo, hi;
    double* to;
  };
  const Key keys[] = {
      {"torque_constant", 1e-4, 10, &c->kM},                   // [N m / A]
      {"speed_constant", 1, 1e5, &c->kn},                      // [rpm / V]
      {"no_load_speed", 100, 1e5, &c->n0},                     // [rpm]
      {"resistance", 1e-3, 1e3, &c->R25},                      // at 25 C [ohm]
      {"no_load_current", 0, 10, &c->I0},                      // [A]
      {"rotor_inertia", 1e-9, 1e-2, &c->J},                    // [kg m^2]
      {"thermal_resistance_winding", 0.01, 100, &c->Rth1},     // [K/W]
      {"thermal_resistance_housing", 0.01, 100, &c->Rth2},     // [K/W]
      {"thermal_time_constant_winding", 0.1, 1e5, &c->tau_w},  // [s]
      {"thermal_time_constant_housing", 0.1, 1e5, &c->tau_m},  // [s]
      {"max_winding_temperature", 40, 400, &c->T_max},         // [C]
      {"nominal_torque", 1e-4, 100, &c->nominal_torque},       // [N m]
  };
  r.Map(n, path,
        {"torque_constant", "speed_constant", "no_load_speed", "resistance",
         "no_load_current", "rotor_inertia", "thermal_resistance_winding",
         "thermal_resistance_housing", "thermal_time_constant_winding",
         "thermal_time_constant_housing", "max_winding_temperature",
         "nominal_torque"});
  if (n.size() == 0) r.Fail(n, path, "has no value (an empty map)");
  for (const Key& k : keys) {
    if (const YAML::Node v = n[k.name])
      *k.to = r.Number(v, path + "." + k.name, k.lo, k.hi);
  }
  if (const YAML::Node v = n["no_load_speed"]) *n0_line = v.Mark().line + 1;
}

// `sensors`: control rate, and per sensor noise, bias and latency
void ReadSensors(const Reader& r, const YAML::Node& n, Scenario* s) {
  SensorConfig& c = s->sensors;
  r.Map(n, "sensors",
        {"control_rate", "force_torque", "imu", "encoders", "currents"});
  c.given = true;
  if (n["control_rate"]) {
    // 1 Hz .. 100 kHz; whether it divides the physics rate is checked with
    // the model's timestep (the runner)
    c.control_rate =
        r.Number(n["control_rate"], "sensors.control_rate", 1, 1e5);
    c.control_rate_line = n["control_rate"].Mark().line + 1;
  }
  struct Field {
    const char* name;
    SensorChannel* ch;
    double max_noise, max_bias;  // beyond any sensor's real range
  };
  const auto group = [&](const char* key, std::initializer_list<Field> fields,
                         int* latency) {
    const YAML::Node g = n[key];
    if (!g) return;
    const std::string path = std::string("sensors.") + key;
    if (!g.IsMap()) r.Fail(g, path, "expected a map of keys");
    for (auto it = g.begin(); it != g.end(); ++it) {
      const std::string k = it->first.Scalar();
      const std::string kp = path + "." + k;
      if (k == "latency_steps") {
        *latency = r.Integer(it->second, kp, 1, kMaxSensorLatency);
        continue;
      }
      bool known = false;
      for (const Field& f : fields) {
        const std::string base = f.name;
        if (k == base + "_noise") {
          f.ch->noise = r.Number(it->second, kp, 0, f.max_noise);
        } else if (k == base + "_bias") {
          f.ch->bias = r.Number(it->second, kp, -f.max_bias, f.max_bias);
        } else {
          continue;
        }
        known = true;
      }
      if (!known) {
        std::string list;
        for (const Field& f : fields)
          list += std::string(f.name) + "_noise, " + f.name + "_bias, ";
        r.Fail(it->first, kp,
               "unknown key (allowed here: " + list + "latency_steps)");
      }
    }
  };
  // the ranges: a sensor's full scale (a 92 kg robot's F/T: ~2 kN), far
  // beyond any noise worth simulating
  group("force_torque",
        {{"force", &c.force, 1000, 1000}, {"torque", &c.torque, 100, 100}},
        &c.ft_latency);
  group("imu",
        {{"gyro", &c.gyro, 10, 10},
         {"accel", &c.accel, 100, 100},
         {"orientation", &c.orientation, 0.5, 0.5}},
        &c.imu_latency);
  group(
      "encoders",
      {{"position", &c.position, 0.5, 0.5}, {"velocity", &c.velocity, 10, 10}},
      &c.encoder_latency);
  group("currents", {{"current", &c.current, 100, 100}}, &c.current_latency);
}

// `drives` (dc_motor | ideal) and `drive_overrides`: the values are
// checked here, groups and motor names against the model when it is loaded
// (SetUpDrives)
void ReadDrives(const Reader& r, const YAML::Node& root, Scenario* s) {
  if (const YAML::Node n = root["drives"]) {
    const std::string v = r.String(n, "drives");
    if (v == "dc_motor")
      s->drives.mode = DriveMode::kDcMotor;
    else if (v == "ideal")
      s->drives.mode = DriveMode::kIdeal;
    else
      r.Fail(n, "drives", "'" + v + "': expected dc_motor or ideal");
    s->drives.given = true;
    s->drives.line = n.Mark().line + 1;
  }
  const YAML::Node ms = root["drive_overrides"];
  if (!ms) return;
  if (s->drives.given && s->drives.mode == DriveMode::kIdeal)
    r.Fail(ms, "drive_overrides",
           "the ideal drives have no motor, amplifier or reduction to "
           "change: use `drives: dc_motor`");
  ReadGroupMap(
      r, ms, "drive_overrides",
      {"motor", "supply_voltage", "current_limit", "gearhead", "screw_lead",
       "motor_constants", "efficiency", "reducer_max_input_speed"},
      [&](const GroupEntry& e) {
        DriveOverride o;
        o.group = e.group;
        o.line = e.line;
        if (const YAML::Node c = e.values["motor_constants"]) {
          ReadMotorConstants(r, c, e.path + ".motor_constants", &o.constants,
                             &o.no_load_speed_line);
          o.constants_line = c.Mark().line + 1;
        }
        // 0.05 .. 1: a reduction that wastes most of its power is a typo
        ReadEntryNumber(r, e, "efficiency", 0.05, 1, &o.efficiency);
        // 10 .. 100 000 rpm: the input speeds reducers are rated for
        ReadEntryNumber(r, e, "reducer_max_input_speed", 10, 100000,
                        &o.reducer_max_input_speed, &o.reducer_line);
        if (const YAML::Node m = e.values["motor"]) {
          o.motor = r.Name(m, e.path + ".motor");
          o.motor_line = m.Mark().line + 1;
        }
        // 1 .. 100 V: the supplies small DC drives run on
        ReadEntryNumber(r, e, "supply_voltage", 1, 100, &o.supply_voltage);
        // 0.1 .. 200 A: an amplifier for a 10-250 W motor
        ReadEntryNumber(r, e, "current_limit", 0.1, 200, &o.current_limit);
        // 1 .. 1000: one gearhead stage to several
        ReadEntryNumber(r, e, "gearhead", 1, 1000, &o.gearhead,
                        &o.gearhead_line);
        // 0.2 .. 50 mm: the leads ball screws are made with
        ReadEntryNumber(r, e, "screw_lead", 0.0002, 0.05, &o.screw_lead,
                        &o.screw_lead_line);
        s->drives.overrides.push_back(o);
      });
}

// `terrain`: `flat`, or a list of parts (sim/terrain.h); each part's
// values are checked here, with the part's index in the key path
void ReadTerrain(const Reader& r, const YAML::Node& n, Scenario* s) {
  if (n.IsScalar()) {
    if (n.Scalar() != "flat")
      r.Fail(n, "terrain",
             "'" + n.Scalar() +
                 "': expected 'flat' or a list of parts (slope, stairs, "
                 "rough, platform)");
    return;
  }
  if (!n.IsSequence() || n.size() == 0)
    r.Fail(n, "terrain", "expected 'flat' or a non-empty list of parts");
  // 64 parts, 20000 boxes: a course, not a city (each box is a geom that
  // every contact pass tests)
  constexpr size_t kMaxParts = 64;
  if (n.size() > kMaxParts) r.Fail(n, "terrain", "more than 64 parts");
  size_t boxes = 0;
  for (size_t i = 0; i < n.size(); ++i) {
    const YAML::Node e = n[i];
    const std::string path = "terrain[" + std::to_string(i) + "]";
    if (!e.IsMap()) r.Fail(e, path, "expected a map with a 'type'");
    if (!e["type"]) r.Fail(e, path + ".type", "missing (required)");
    const std::string type = r.Name(e["type"], path + ".type");
    TerrainPart p;
    p.line = e.Mark().line + 1;
    auto num = [&](const char* key, double lo, double hi, double* v,
                   bool lo_open = false) {
      if (e[key]) *v = r.Number(e[key], path + "." + key, lo, hi, lo_open);
    };
    // positions within 100 m of the start, sizes up to 100 m: a course
    if (type == "slope") {
      p.kind = TerrainKind::kSlope;
      r.Map(e, path,
            {"type", "start", "length", "angle_deg", "landing", "width", "y"});
      if (!e["angle_deg"]) r.Fail(e, path + ".angle_deg", "missing (required)");
      // 45 degrees: steeper is a wall for a walking robot
      p.angle_deg = r.Number(e["angle_deg"], path + ".angle_deg", -45, 45);
      if (p.angle_deg == 0)
        r.Fail(e["angle_deg"], path + ".angle_deg",
               "0 is no slope (leave the part out)");
      num("start", -100, 100, &p.start);
      num("length", 0, 100, &p.length, true);
      num("landing", 0, 100, &p.landing, true);
    } else if (type == "stairs") {
      p.kind = TerrainKind::kStairs;
      r.Map(e, path,
            {"type", "start", "rise", "run", "count", "landing", "up", "down",
             "width", "y"});
      num("start", -100, 100, &p.start);
      // 0.5 m: a step higher than KUBIR's shank is no stair
      num("rise", 0, 0.5, &p.rise, true);
      num("run", 0, 10, &p.run, true);
      if (e["count"]) p.count = r.Integer(e["count"], path + ".count", 1, 100);
      num("landing", 0, 100, &p.landing, true);
      if (e["up"]) p.up = r.Bool(e["up"], path + ".up");
      if (e["down"]) p.down = r.Bool(e["down"], path + ".down");
      if (!p.up && p.down)
        r.Fail(e["down"], path + ".down",
               "a descending stair ('up: false') has no second descent");
    } else if (type == "rough") {
      p.kind = TerrainKind::kRough;
      r.Map(
          e, path,
          {"type", "start", "length", "width", "tile", "height", "level", "y"});
      num("start", -100, 100, &p.start);
      num("length", 0, 100, &p.length, true);
      // 1 cm .. 10 m tiles; heights up to 0.3 m
      num("tile", 0.01, 10, &p.tile);
      num("height", 0, 0.3, &p.height);
      p.level = p.height;
      if (e["level"]) {
        p.level = r.Number(e["level"], path + ".level", 0, 1);
        if (p.level < p.height)
          r.Fail(e["level"], path + ".level",
                 "value " + e["level"].Scalar() +
                     " is below 'height' (a tile would lie under the floor)");
      }
    } else if (type == "platform") {
      p.kind = TerrainKind::kPlatform;
      r.Map(e, path, {"type", "x", "y", "size_x", "size_y", "height"});
      if (!e["height"]) r.Fail(e, path + ".height", "missing (required)");
      num("x", -100, 100, &p.x);
      num("size_x", 0, 100, &p.size_x, true);
      num("size_y", 0, 100, &p.size_y, true);
      p.height = r.Number(e["height"], path + ".height", 0, 2, true);
    } else {
      r.Fail(e["type"], path + ".type",
             "'" + type + "': expected slope, stairs, rough or platform");
    }
    if (p.kind != TerrainKind::kPlatform) num("width", 0, 100, &p.width, true);
    num("y", -100, 100, &p.y);
    if (p.kind == TerrainKind::kRough) {
      boxes += static_cast<size_t>(std::ceil(p.length / p.tile - 1e-9) *
                                   std::ceil(p.width / p.tile - 1e-9));
    } else {
      boxes += p.kind == TerrainKind::kStairs ? 2 * p.count : 2;
    }
    constexpr size_t kMaxBoxes = 20000;
    if (boxes > kMaxBoxes)
      r.Fail(e, path, "the terrain would have more than 20000 boxes");
    s->terrain.parts.push_back(p);
  }
}

}  // namespace

std::string PathStem(const std::string& path) {
  size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  size_t dot = base.find_last_of('.');
  return dot == std::string::npos ? base : base.substr(0, dot);
}

std::string PathFolder(const std::string& path) {
  size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string Scenario::Dir() const { return dir.empty() ? SourceDir() : dir; }

Scenario ParseScenario(const std::string& text, const std::string& origin,
                       const std::string& dir) {
  Reader r(origin);
  const YAML::Node root = LoadYamlDocument(text, origin, "a scenario file");
  if (!root.IsMap()) r.Fail(root, "(top level)", "expected a map of keys");
  r.NoDuplicateKeys(root, "");
  r.Map(root, "",
        {"name", "description", "model", "timestep", "duration", "initial",
         "seed", "controller", "disturbances", "terrain", "outputs", "fall",
         "model_overrides", "drives", "drive_overrides", "sensors"});

  Scenario s;
  s.path = origin;
  s.dir = dir;
  s.name = root["name"] ? r.Name(root["name"], "name") : PathStem(origin);
  if (root["description"])
    s.description = r.String(root["description"], "description");
  s.model =
      root["model"] ? ResolveModel(r, root["model"], dir) : DefaultModelPath();
  // 10 us .. 10 ms: the linkage loops need dt well under 10 ms
  if (root["timestep"])
    s.timestep = r.Number(root["timestep"], "timestep", 1e-5, 0.01);
  if (root["duration"]) {
    s.duration =
        r.Number(root["duration"], "duration", 0, kMaxRunDuration, true);
  }
  if (const YAML::Node n = root["initial"]) {
    r.Map(n, "initial", {"keyframe", "qpos_noise"});
    if (n["keyframe"]) s.keyframe = r.Name(n["keyframe"], "initial.keyframe");
    // 0.1 rad: a perturbation, not a different pose
    if (n["qpos_noise"])
      s.qpos_noise = r.Number(n["qpos_noise"], "initial.qpos_noise", 0, 0.1);
  }
  if (root["seed"]) s.seed = r.Unsigned(root["seed"], "seed");

  const YAML::Node c = root["controller"];
  if (!c) r.Fail(-1, "controller", "missing (required)");
  r.Map(c, "controller", {"name", "params"});
  if (!c["name"]) r.Fail(c, "controller.name", "missing (required)");
  s.controller = r.Name(c["name"], "controller.name");
  s.params = Params(origin);
  if (const YAML::Node p = c["params"]) {
    if (!p.IsMap())
      r.Fail(p, "controller.params", "expected a map of parameters");
    r.Flatten(p, "", &s.params);
  }

  if (root["disturbances"]) ReadDisturbances(r, root["disturbances"], &s);
  if (root["terrain"]) ReadTerrain(r, root["terrain"], &s);
  if (root["outputs"]) ReadOutputs(r, root["outputs"], &s);
  if (const YAML::Node f = root["fall"]) {
    r.Map(f, "fall", {"pelvis_min_height", "stop"});
    if (f["pelvis_min_height"]) {
      s.fall_height =
          r.Number(f["pelvis_min_height"], "fall.pelvis_min_height", 0, 2);
    }
    if (f["stop"]) s.stop_on_fall = r.Bool(f["stop"], "fall.stop");
  }
  if (root["model_overrides"])
    ReadModelOverrides(r, root["model_overrides"], &s);
  ReadDrives(r, root, &s);
  if (root["sensors"]) ReadSensors(r, root["sensors"], &s);
  if (s.log_period > s.duration) {
    const YAML::Node o = root["outputs"];
    r.Fail(o && o["log_period"] ? o["log_period"].Mark().line : -1,
           "outputs.log_period",
           "longer than the duration " + FormatNumber(s.duration) + " s");
  }
  return s;
}

Scenario LoadScenario(const std::string& path) {
  std::ifstream in(path);
  if (!in || !IsFile(path))
    throw Error("scenario file '" + path + "': not found or not readable");
  std::stringstream text;
  text << in.rdbuf();
  return ParseScenario(text.str(), path, PathFolder(path));
}

std::vector<std::string> ListScenarios() {
  std::vector<std::string> out;
  const std::string dir = SourceDir() + "/scenarios";
  if (DIR* dp = opendir(dir.c_str())) {
    while (dirent* e = readdir(dp)) {
      std::string n = e->d_name;
      if (n.size() > 5 && n.compare(n.size() - 5, 5, ".yaml") == 0) {
        out.push_back(n.substr(0, n.size() - 5));
      }
    }
    closedir(dp);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string ResolveScenarioPath(const std::string& name_or_path) {
  const bool has_slash = name_or_path.find('/') != std::string::npos;
  const bool has_ext =
      EndsWith(name_or_path, ".yaml") || EndsWith(name_or_path, ".yml");
  // a bare name ("stand") is a scenario of the project; anything with a
  // folder or an extension is a file, then (no folder) a project scenario
  if (has_slash || has_ext) {
    if (IsFile(name_or_path)) return name_or_path;
  }
  if (!has_slash) {
    std::string stem = name_or_path;
    if (EndsWith(stem, ".yaml")) stem.resize(stem.size() - 5);
    std::string p = SourceDir() + "/scenarios/" + stem + ".yaml";
    if (IsFile(p)) return p;
  }
  std::string known;
  for (const std::string& n : ListScenarios()) {
    known += (known.empty() ? "" : ", ") + n;
  }
  throw Error("scenario '" + name_or_path + "': no such file" +
              (has_slash ? std::string()
                         : " nor " + SourceDir() + "/scenarios/" +
                               name_or_path + (has_ext ? "" : ".yaml")) +
              " (known scenarios: " + (known.empty() ? "none" : known) + ")");
}

std::string DefaultScenarioName() { return "walk_forward"; }

}  // namespace kubir
