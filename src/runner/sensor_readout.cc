#include "runner/sensor_readout.h"

#include <algorithm>
#include <string>

namespace kubir {

namespace {

// the model's sensor `name` of `type` with `dim` values: its sensordata
// address, or -1
int SensorAdr(const mjModel* m, const std::string& name, mjtSensor type,
              int dim) {
  const int id = mj_name2id(m, mjOBJ_SENSOR, name.c_str());
  if (id < 0 || m->sensor_type[id] != type || m->sensor_dim[id] != dim)
    return -1;
  return m->sensor_adr[id];
}

int SensorSite(const mjModel* m, const std::string& name) {
  const int id = mj_name2id(m, mjOBJ_SENSOR, name.c_str());
  return id < 0 || m->sensor_objtype[id] != mjOBJ_SITE ? -1
                                                       : m->sensor_objid[id];
}

// world vector v in the frame of rotation r (row-major, frame to world)
void ToFrame(const mjtNum* r, const mjtNum* v, double* out) {
  mju_mulMatTVec(out, r, v, 3, 3);
}

// seeds of the four sensor groups' generators: the scenario's seed mixed
// with a constant per group (any fixed, distinct values)
constexpr std::uint64_t kSeedMix[4] = {
    0x9e3779b97f4a7c15ULL, 0xc2b2ae3d27d4eb4fULL, 0x165667b19e3779f9ULL,
    0x27d4eb2f165667c5ULL};

}  // namespace

SensorReadout::SensorReadout(const mjModel* m, const mjData* d,
                             const SensorConfig& config)
    : cfg_(config), nu_(m->nu) {
  for (const SensorChannel* c :
       {&cfg_.force, &cfg_.torque, &cfg_.gyro, &cfg_.accel, &cfg_.orientation,
        &cfg_.position, &cfg_.velocity, &cfg_.current}) {
    noisy_ = noisy_ || !c->Zero();
  }
  const char* sides[2] = {"left", "right"};
  for (int s = 0; s < 2; ++s) {
    FtLayout& f = ft_[s];
    const std::string pre = std::string(sides[s]) + "_ankle_";
    f.force_adr = SensorAdr(m, pre + "force", mjSENS_FORCE, 3);
    f.torque_adr = SensorAdr(m, pre + "torque", mjSENS_TORQUE, 3);
    f.site = SensorSite(m, pre + "force");
    if (f.site < 0 || f.site != SensorSite(m, pre + "torque") ||
        f.force_adr < 0 || f.torque_adr < 0) {
      f = FtLayout();
      continue;
    }
    // the part below: the site's body's subtree, rigid (KUBIR's foot is one
    // body), its COM in the site frame from the initial state
    const int body = m->site_bodyid[f.site];
    const mjtNum* sp = d->site_xpos + 3 * f.site;
    const mjtNum* sr = d->site_xmat + 9 * f.site;
    f.mass_below = m->body_subtreemass[body];
    mjtNum rel[3];
    mju_sub3(rel, d->subtree_com + 3 * body, sp);
    ToFrame(sr, rel, f.com_below);
    // the sole plane: the `<side>_sole` site's depth along the site's -z
    // the foot's accelerometer, on the same body
    const std::string acc = std::string(sides[s]) + "_foot_accel";
    const int acc_site = SensorSite(m, acc);
    f.accel_adr = SensorAdr(m, acc, mjSENS_ACCELEROMETER, 3);
    if (acc_site < 0 || m->site_bodyid[acc_site] != body) f.accel_adr = -1;
    if (f.accel_adr >= 0) {
      mju_mulMatTMat(f.accel_rot, sr, d->site_xmat + 9 * acc_site, 3, 3, 3);
    }
    const int sole =
        mj_name2id(m, mjOBJ_SITE, (std::string(sides[s]) + "_sole").c_str());
    if (sole >= 0) {
      mju_sub3(rel, d->site_xpos + 3 * sole, sp);
      double local[3];
      ToFrame(sr, rel, local);
      f.sole_height = -local[2];
    }
  }
  gyro_adr_ = SensorAdr(m, "imu_gyro", mjSENS_GYRO, 3);
  accel_adr_ = SensorAdr(m, "imu_accel", mjSENS_ACCELEROMETER, 3);
  quat_adr_ = SensorAdr(m, "imu_quat", mjSENS_FRAMEQUAT, 4);
  imu_site_ = SensorSite(m, "imu_gyro");
  if (gyro_adr_ < 0 || accel_adr_ < 0 || quat_adr_ < 0 || imu_site_ < 0)
    gyro_adr_ = accel_adr_ = quat_adr_ = imu_site_ = -1;
  pos_adr_.assign(nu_, -1);
  vel_adr_.assign(nu_, -1);
  for (int a = 0; a < nu_; ++a) {
    const char* n = mj_id2name(m, mjOBJ_ACTUATOR, a);
    if (!n) continue;
    const int p = SensorAdr(m, std::string(n) + "_pos", mjSENS_JOINTPOS, 1);
    const int v = SensorAdr(m, std::string(n) + "_vel", mjSENS_JOINTVEL, 1);
    if (p >= 0 && v >= 0) {
      pos_adr_[a] = p;
      vel_adr_[a] = v;
    }
  }
  pelvis_ = mj_name2id(m, mjOBJ_BODY, "pelvis");
  if (pelvis_ >= 0 && m->body_jntnum[pelvis_] > 0 &&
      m->jnt_type[m->body_jntadr[pelvis_]] == mjJNT_FREE) {
    pelvis_qpos_ = m->jnt_qposadr[m->body_jntadr[pelvis_]];
    pelvis_qvel_ = m->jnt_dofadr[m->body_jntadr[pelvis_]];
  }
  current_off_ = joint_off_ + 2 * nu_;
  width_ = static_cast<size_t>(current_off_ + nu_);
  ring_.assign(kSlots * width_, 0.0);
}

void SensorReadout::Size(SensorReadings* out) const {
  JointReadings& j = out->joints;
  j.present.assign(nu_, 0);
  for (int a = 0; a < nu_; ++a) j.present[a] = pos_adr_[a] >= 0;
  j.q.assign(nu_, 0.0);
  j.qd.assign(nu_, 0.0);
  j.current.assign(nu_, 0.0);
}

void SensorReadout::Start(const mjData* d,
                          const std::vector<ActuatorDrive>& drives,
                          std::uint64_t seed) {
  rng_ft_.seed(seed ^ kSeedMix[0]);
  rng_imu_.seed(seed ^ kSeedMix[1]);
  rng_enc_.seed(seed ^ kSeedMix[2]);
  rng_cur_.seed(seed ^ kSeedMix[3]);
  currents_ = !drives.empty();
  // every older reading is the one of the initial state (the sensors on,
  // before the first step)
  for (recorded_ = 0; recorded_ < kSlots; ++recorded_) {
    double* slot = Slot(recorded_);
    Write(d->time, d, drives, slot);
    AddNoise(slot);
  }
}

void SensorReadout::Record(double t, const mjData* d,
                           const std::vector<ActuatorDrive>& drives) {
  double* slot = Slot(recorded_++);
  Write(t, d, drives, slot);
  AddNoise(slot);
}

// the raw readings of d into a slot (the time: the state they belong to)
void SensorReadout::Write(double t, const mjData* d,
                          const std::vector<ActuatorDrive>& drives,
                          double* slot) {
  slot[0] = t;
  for (int s = 0; s < 2; ++s) {
    double* f = slot + ft_off_ + 9 * s;
    if (ft_[s].site < 0) continue;
    std::copy_n(d->sensordata + ft_[s].force_adr, 3, f);
    std::copy_n(d->sensordata + ft_[s].torque_adr, 3, f + 3);
    // the accelerometer's reading in the F/T site's frame
    if (ft_[s].accel_adr >= 0)
      mju_mulMatVec(f + 6, ft_[s].accel_rot, d->sensordata + ft_[s].accel_adr,
                    3, 3);
  }
  if (imu_site_ >= 0) {
    double* u = slot + imu_off_;
    std::copy_n(d->sensordata + gyro_adr_, 3, u);
    std::copy_n(d->sensordata + accel_adr_, 3, u + 3);
    std::copy_n(d->sensordata + quat_adr_, 4, u + 6);
  }
  for (int a = 0; a < nu_; ++a) {
    if (pos_adr_[a] < 0) continue;
    slot[joint_off_ + a] = d->sensordata[pos_adr_[a]];
    slot[joint_off_ + nu_ + a] = d->sensordata[vel_adr_[a]];
  }
  for (size_t a = 0; a < drives.size() && static_cast<int>(a) < nu_; ++a)
    slot[current_off_ + a] = drives[a].drive.state().current;
}

// the scenario's noise and bias; a channel with neither is left exactly
// as read (no draw, no addition)
void SensorReadout::AddNoise(double* slot) {
  if (!noisy_) return;  // every channel exactly as read
  const auto add = [](const SensorChannel& c, std::mt19937_64* rng, double* v,
                      int n) {
    if (c.Zero()) return;
    std::normal_distribution<double> g(0.0, 1.0);
    for (int i = 0; i < n; ++i) {
      v[i] += c.bias;
      if (c.noise > 0) v[i] += c.noise * g(*rng);
    }
  };
  for (int s = 0; s < 2; ++s) {
    if (ft_[s].site < 0) continue;
    add(cfg_.force, &rng_ft_, slot + ft_off_ + 9 * s, 3);
    add(cfg_.torque, &rng_ft_, slot + ft_off_ + 9 * s + 3, 3);
  }
  if (imu_site_ >= 0) {
    add(cfg_.gyro, &rng_imu_, slot + imu_off_, 3);
    add(cfg_.accel, &rng_imu_, slot + imu_off_ + 3, 3);
    if (!cfg_.orientation.Zero()) {
      // a small rotation about the site's own axes
      double rot[3] = {0, 0, 0};
      add(cfg_.orientation, &rng_imu_, rot, 3);
      mju_quatIntegrate(slot + imu_off_ + 6, rot, 1.0);
    }
  }
  for (int a = 0; a < nu_; ++a) {
    if (pos_adr_[a] < 0) continue;
    add(cfg_.position, &rng_enc_, slot + joint_off_ + a, 1);
    add(cfg_.velocity, &rng_enc_, slot + joint_off_ + nu_ + a, 1);
  }
  if (currents_) add(cfg_.current, &rng_cur_, slot + current_off_, nu_);
}

// the reading `latency` steps old: the last recorded is latency 1
const double* SensorReadout::Latest(int latency) const {
  return Slot(recorded_ - latency);
}

void SensorReadout::Fill(const mjData* d, SensorReadings* out) const {
  const double* ft = Latest(cfg_.ft_latency);
  for (int s = 0; s < 2; ++s) {
    ForceTorqueReading& r = out->foot[s];
    const FtLayout& f = ft_[s];
    r.present = f.site >= 0;
    if (!r.present) continue;
    r.stamp = ft[0];
    const double* v = ft + ft_off_ + 9 * s;
    r.force = Eigen::Vector3d(v[0], v[1], v[2]);
    r.torque = Eigen::Vector3d(v[3], v[4], v[5]);
    r.accel_present = f.accel_adr >= 0;
    r.accel = Eigen::Vector3d(v[6], v[7], v[8]);
    const mjtNum* p = d->site_xpos + 3 * f.site;
    const mjtNum* x = d->site_xmat + 9 * f.site;
    r.pos = Eigen::Vector3d(p[0], p[1], p[2]);
    for (int i = 0; i < 9; ++i) r.rot(i / 3, i % 3) = x[i];
    r.mass_below = f.mass_below;
    r.com_below =
        Eigen::Vector3d(f.com_below[0], f.com_below[1], f.com_below[2]);
    r.sole_height = f.sole_height;
  }
  ImuReading& imu = out->imu;
  imu.present = imu_site_ >= 0;
  if (imu.present) {
    const double* u = Latest(cfg_.imu_latency);
    imu.stamp = u[0];
    u += imu_off_;
    imu.gyro = Eigen::Vector3d(u[0], u[1], u[2]);
    imu.accel = Eigen::Vector3d(u[3], u[4], u[5]);
    imu.quat = Eigen::Vector4d(u[6], u[7], u[8], u[9]);
  }
  JointReadings& j = out->joints;  // sized by Size
  const double* e = Latest(cfg_.encoder_latency);
  j.stamp = e[0];
  for (int a = 0; a < nu_; ++a) {
    j.q[a] = e[joint_off_ + a];
    j.qd[a] = e[joint_off_ + nu_ + a];
  }
  j.currents_modeled = currents_;
  const double* c = Latest(cfg_.current_latency);
  j.current_stamp = c[0];
  std::copy_n(c + current_off_, nu_, j.current.begin());
  // the ideal estimator: the present state
  BaseEstimate& b = out->base;
  b.com =
      Eigen::Vector3d(d->subtree_com[0], d->subtree_com[1], d->subtree_com[2]);
  if (pelvis_qpos_ >= 0) {
    const mjtNum* q = d->qpos + pelvis_qpos_;
    const mjtNum* v = d->qvel + pelvis_qvel_;
    b.pos = Eigen::Vector3d(q[0], q[1], q[2]);
    b.quat = Eigen::Vector4d(q[3], q[4], q[5], q[6]);
    b.lin_vel = Eigen::Vector3d(v[0], v[1], v[2]);
    b.ang_vel = Eigen::Vector3d(v[3], v[4], v[5]);
  }
}

}  // namespace kubir
