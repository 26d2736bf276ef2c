#include "sim/drive_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "sim/model_data.h"
#include "sim/model_overrides.h"
#include "sim/mujoco_handles.h"

namespace kubir {

namespace {

constexpr const char* kMotorPrefix = "motor/";

std::string Where(const std::string& origin, int line) {
  return origin + (line > 0 ? ":" + std::to_string(line) : std::string());
}

MotorSpec MotorFromNumeric(const std::string& name, const mjtNum* v) {
  MotorSpec s;
  s.name = name;
  s.kind = v[0] == 1 ? MotorKind::kServo : MotorKind::kDc;
  s.nominal_voltage = v[1];
  s.kM = v[2];
  s.kn = v[3];
  s.R25 = v[4];
  s.I0 = v[5];
  s.J = v[6];
  s.Rth1 = v[7];
  s.Rth2 = v[8];
  s.tau_w = v[9];
  s.tau_m = v[10];
  s.T_max = v[11];
  s.nominal_torque = v[12];
  s.max_speed = v[13];
  s.servo_torque = v[14];
  s.servo_speed = v[15];
  return s;
}

std::string Text(const mjModel* m, const std::string& name) {
  const int id = mj_name2id(m, mjOBJ_TEXT, name.c_str());
  if (id < 0) return "";
  return std::string(m->text_data + m->text_adr[id]);
}

// the constants `c` gives, in place of the motor's
void ApplyConstants(const MotorConstants& c, MotorSpec* m) {
  const std::pair<double, double*> fields[] = {
      {c.kM, &m->kM},
      {c.kn, &m->kn},
      {c.R25, &m->R25},
      {c.I0, &m->I0},
      {c.J, &m->J},
      {c.Rth1, &m->Rth1},
      {c.Rth2, &m->Rth2},
      {c.tau_w, &m->tau_w},
      {c.tau_m, &m->tau_m},
      {c.T_max, &m->T_max},
      {c.nominal_torque, &m->nominal_torque}};
  for (const auto& [v, to] : fields) {
    if (!std::isnan(v)) *to = v;
  }
}

// a figure for a message: 4 significant digits
std::string Figure(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

// `motor_constants.no_load_speed`, n0 [rpm] at the motor's nominal voltage
// U: the speed constant kn = n0 / (U - R I0) it gives (R and I0 as
// overridden); with `speed_constant` given too, only a check that the two
// agree (kNoLoadSpeedAgreement)
void ApplyNoLoadSpeed(const DriveOverride& o, const std::string& origin,
                      const std::string& actuator, MotorSpec* m) {
  const double n0 = o.constants.n0;
  const double U = m->nominal_voltage;
  const std::string at = Where(origin, o.no_load_speed_line) +
                         ": 'drive_overrides." + o.group +
                         ".motor_constants.no_load_speed': " + Figure(n0) +
                         " rpm for actuator '" + actuator + "'";
  if (!(U > m->R25 * m->I0))
    throw Error(at + ": the motor's nominal voltage " + Figure(U) +
                " V is not above R I0 = " + Figure(m->R25 * m->I0) +
                " V, so no speed constant gives it");
  if (std::isnan(o.constants.kn)) {
    m->kn = n0 / (U - m->R25 * m->I0);
    return;
  }
  const double n0_kn = NoLoadSpeedRpm(*m, U);
  if (!(std::fabs(n0_kn - n0) <= kNoLoadSpeedAgreement * n0))
    throw Error(at + " disagrees with speed_constant " + Figure(m->kn) +
                " rpm/V, whose no-load speed at the nominal " + Figure(U) +
                " V is kn (U - R I0) = " + Figure(n0_kn) + " rpm (more than " +
                Figure(100 * kNoLoadSpeedAgreement) +
                " % apart): give one of them");
}

}  // namespace

bool HasDriveData(const mjModel* m) {
  for (int a = 0; a < m->nu; ++a) {
    if (!Numeric(m, "drive/" + Name(m, mjOBJ_ACTUATOR, a)).empty()) return true;
  }
  return false;
}

bool DrivesModeled(const mjModel* m, const DriveConfig& c) {
  return c.given ? c.mode == DriveMode::kDcMotor : HasDriveData(m);
}

std::vector<char> ScrewLeadsSet(const mjModel* m, const ModelOverrides& o) {
  std::vector<char> set(m->nu, 0);
  for (const MotorOverride& mo : o.motors) {
    if (mo.screw_lead > 0)
      for (int a : GroupActuators(m, mo.group)) set[a] = 1;
  }
  return set;
}

std::string KnownMotors(const mjModel* m) {
  std::string s;
  const std::string p = kMotorPrefix;
  for (int i = 0; i < m->nnumeric; ++i) {
    const std::string n = Name(m, mjOBJ_NUMERIC, i);
    if (n.compare(0, p.size(), p) == 0)
      s += (s.empty() ? "" : ", ") + n.substr(p.size());
  }
  return s.empty() ? "none" : s;
}

bool FindMotor(const mjModel* m, const std::string& name, MotorSpec* out) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, (kMotorPrefix + name).c_str());
  if (id < 0 || m->numeric_size[id] != kMotorFields) return false;
  *out = MotorFromNumeric(name, m->numeric_data + m->numeric_adr[id]);
  return true;
}

std::vector<ActuatorDrive> SetUpDrives(
    mjModel* m, const DriveConfig& c, const std::string& origin,
    const std::vector<char>& screw_lead_set) {
  if (!HasDriveData(m))
    throw Error(Where(origin, c.line) +
                ": 'drives': dc_motor needs the model's drive data (numeric "
                "drive/<actuator>, scripts/gen_model.py); this model has "
                "none: use `drives: ideal`");
  // which entry names each actuator (each at most once)
  std::vector<int> owner(m->nu, -1);
  for (size_t e = 0; e < c.overrides.size(); ++e) {
    const DriveOverride& o = c.overrides[e];
    const std::string at =
        Where(origin, o.line) + ": 'drive_overrides." + o.group + "': ";
    const std::vector<int> acts = GroupActuators(m, o.group);
    if (acts.empty())
      throw Error(at + "the model has no actuator group '" + o.group +
                  "' (groups: " + KnownGroups(m) + ")");
    for (int a : acts) {
      if (owner[a] >= 0)
        throw Error(at + "actuator '" + Name(m, mjOBJ_ACTUATOR, a) +
                    "' is also in group '" + c.overrides[owner[a]].group +
                    "' (line " + std::to_string(c.overrides[owner[a]].line) +
                    "): name each actuator in one group only");
      owner[a] = static_cast<int>(e);
    }
  }

  std::vector<ActuatorDrive> out;
  for (int a = 0; a < m->nu; ++a) {
    ActuatorDrive ad;
    ad.actuator = a;
    ad.name = Name(m, mjOBJ_ACTUATOR, a);
    const std::vector<double> v = Numeric(m, "drive/" + ad.name);
    if (static_cast<int>(v.size()) != kDriveFields)
      throw Error("model: actuator '" + ad.name +
                  "' has no drive data (numeric drive/" + ad.name + " with " +
                  std::to_string(kDriveFields) + " values)");
    if (m->actuator_trntype[a] != mjTRN_JOINT)
      throw Error("model: actuator '" + ad.name + "' does not drive a joint");
    ad.dof = m->jnt_dofadr[m->actuator_trnid[2 * a]];
    DriveSpec s;
    s.supply_voltage = v[0];
    s.current_limit = v[1];
    s.ambient = v[2];
    s.efficiency = v[3];
    s.model_efficiency = v[4];
    ad.gearhead = v[5];
    ad.screw_lead = v[6];
    const double j_model = v[7];
    ad.stage_torque_factor = v[8];
    ad.stage_torque_rating = v[9];
    ad.feed_force_intermittent = v[10];
    ad.axial_load_dynamic = v[11];
    ad.max_input_speed = v[12] * kRpmToRadS;
    ad.reducer_max_input_speed = v[13] * kRpmToRadS;
    ad.motor = Text(m, "drive_motor/" + ad.name);
    if (!FindMotor(m, ad.motor, &s.motor))
      throw Error("model: actuator '" + ad.name + "': drive motor '" +
                  ad.motor +
                  "' is not in the catalogue (motors: " + KnownMotors(m) + ")");
    double k = 1;  // the change of the reduction an override makes
    if (owner[a] >= 0) {
      const DriveOverride& o = c.overrides[owner[a]];
      if (!o.motor.empty()) {
        MotorSpec chosen;
        if (!FindMotor(m, o.motor, &chosen))
          throw Error(Where(origin, o.motor_line) + ": 'drive_overrides." +
                      o.group + ".motor': unknown motor '" + o.motor +
                      "' (the catalogue, model/motors.csv: " + KnownMotors(m) +
                      ")");
        if ((chosen.kind == MotorKind::kServo) !=
            (s.motor.kind == MotorKind::kServo))
          throw Error(Where(origin, o.motor_line) + ": 'drive_overrides." +
                      o.group + ".motor': '" + o.motor + "' for actuator '" +
                      ad.name + "', whose drive is " +
                      (s.motor.kind == MotorKind::kServo ? "an RC servo"
                                                         : "a DC motor"));
        s.motor = chosen;
        ad.motor = o.motor;
      }
      if (o.constants.Any()) {
        if (s.motor.kind == MotorKind::kServo)
          throw Error(Where(origin, o.constants_line) + ": 'drive_overrides." +
                      o.group + ".motor_constants': actuator '" + ad.name +
                      "' has an RC servo, no DC motor constants");
        ApplyConstants(o.constants, &s.motor);
        if (!std::isnan(o.constants.n0))
          ApplyNoLoadSpeed(o, origin, ad.name, &s.motor);
      }
      if (o.efficiency > 0) s.efficiency = o.efficiency;
      if (o.reducer_max_input_speed > 0) {
        // the model names the actuators with such a reducer by a limit of
        // its own (the screws have none; the elbow is its gearhead alone)
        if (!(ad.reducer_max_input_speed > 0))
          throw Error(Where(origin, o.reducer_line) + ": 'drive_overrides." +
                      o.group + ".reducer_max_input_speed': " +
                      Figure(o.reducer_max_input_speed) +
                      " rpm for actuator '" + ad.name +
                      "', which has no RV or Harmonic Drive reducer");
        ad.reducer_max_input_speed = o.reducer_max_input_speed * kRpmToRadS;
      }
      if (o.supply_voltage > 0) s.supply_voltage = o.supply_voltage;
      if (o.current_limit > 0) s.current_limit = o.current_limit;
      if (o.gearhead > 0) {
        if (!(ad.gearhead > 0))
          throw Error(Where(origin, o.gearhead_line) + ": 'drive_overrides." +
                      o.group + ".gearhead': " + Figure(o.gearhead) +
                      " for actuator '" + ad.name +
                      "', which has no gearhead stage to change");
        k *= o.gearhead / ad.gearhead;
        ad.gearhead = o.gearhead;
      }
      if (o.screw_lead > 0) {
        if (!(ad.screw_lead > 0))
          throw Error(Where(origin, o.screw_lead_line) + ": 'drive_overrides." +
                      o.group + ".screw_lead': " + Figure(o.screw_lead) +
                      " m for actuator '" + ad.name +
                      "', which has no ball screw");
        if (screw_lead_set[a])
          throw Error(Where(origin, o.screw_lead_line) + ": 'drive_overrides." +
                      o.group +
                      ".screw_lead': model_overrides already sets the lead "
                      "of actuator '" +
                      ad.name + "': set it in one place");
        k *= ad.screw_lead / o.screw_lead;
        ad.screw_lead = o.screw_lead;
      }
    }
    const std::string bad = CheckDriveSpec(s);
    if (!bad.empty()) {
      const int line = owner[a] >= 0 ? c.overrides[owner[a]].line : 0;
      throw Error(Where(origin, line) + ": drive of actuator '" + ad.name +
                  "' (motor " + ad.motor + "): " + bad);
    }
    // the reduction: gear and the reflected inertia scale with it
    m->actuator_gear[6 * a] *= k;
    m->dof_armature[ad.dof] *= k * k;
    ad.gear = m->actuator_gear[6 * a];
    ad.ratio = ad.gear / s.model_efficiency;
    // the catalogue rotor in place of the generator's assumed one
    m->dof_armature[ad.dof] += (s.motor.J - j_model) * ad.ratio * ad.ratio;
    ad.drive = Drive(s);
    if (s.motor.kind == MotorKind::kDc) {
      ad.rated_torque = s.motor.nominal_torque;
      const double lim =
          s.motor.kM * s.current_limit / (s.efficiency * s.model_efficiency);
      m->actuator_ctrllimited[a] = 1;
      m->actuator_ctrlrange[2 * a] = -lim;
      m->actuator_ctrlrange[2 * a + 1] = lim;
    } else {
      ad.rated_torque = s.motor.servo_torque;
    }
    ad.no_load_speed = ad.drive.LimitsAt(0).no_load_speed;
    ad.speed_bins.assign(kSpeedBins, 0);
    out.push_back(std::move(ad));
  }
  DataPtr scratch = MakeData(m);
  mj_setConst(m, scratch.get());
  return out;
}

void StepDrives(mjData* d, std::vector<ActuatorDrive>* drives, double dt) {
  const double t = d->time;
  for (ActuatorDrive& a : *drives) {
    const double w = a.ratio * d->qvel[a.dof];
    double& u = d->ctrl[a.actuator];
    u = a.drive.Step(u, w, dt);
    const DriveState& s = a.drive.state();
    ++a.steps;
    if (s.limit == DriveLimit::kVoltage) {
      ++a.at_voltage;
      if (a.first_voltage < 0) a.first_voltage = t;
    } else if (s.limit == DriveLimit::kCurrent) {
      ++a.at_current;
      if (a.first_current < 0) a.first_current = t;
    }
    const double aw = std::fabs(w);
    a.peak_speed = std::max(a.peak_speed, aw);
    const double bin = std::floor(aw / a.no_load_speed / kSpeedBin);
    ++a.speed_bins[bin < kSpeedBins ? static_cast<size_t>(bin)
                                    : kSpeedBins - 1];
    a.sum_torque2 += s.torque * s.torque;
    a.peak_temperature = std::max(a.peak_temperature, s.T_w);
    a.energy += std::max(s.power, 0.0) * dt;
    a.net_energy += s.power * dt;
    if (a.screw_lead > 0) {
      const double f = std::fabs(u * a.gear);  // the screw's axial force
      a.over_feed += f > a.feed_force_intermittent;
      a.over_axial += f > a.axial_load_dynamic;
    }
    if (a.stage_torque_rating > 0)
      a.over_stage +=
          std::fabs(s.torque) * a.stage_torque_factor > a.stage_torque_rating;
    if (a.max_input_speed > 0) a.over_input += aw > a.max_input_speed;
    if (a.reducer_max_input_speed > 0)
      a.over_reducer_input +=
          aw > a.reducer_max_input_speed * (a.gearhead > 0 ? a.gearhead : 1);
  }
}

double SpeedP95(const ActuatorDrive& a) {
  if (a.steps == 0) return 0;
  const std::int64_t rank = (95 * a.steps + 99) / 100;
  std::int64_t seen = 0;
  for (int b = 0; b < kSpeedBins; ++b) {
    seen += a.speed_bins[b];
    if (seen >= rank) return (b + 1) * kSpeedBin;
  }
  return kSpeedBins * kSpeedBin;
}

}  // namespace kubir
