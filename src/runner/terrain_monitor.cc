#include "runner/terrain_monitor.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "sim/terrain_geoms.h"

namespace kubir {

namespace {

std::string GeomLabel(const mjModel* m, int g) {
  const char* n = mj_id2name(m, mjOBJ_GEOM, g);
  const char* b = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
  return std::string(n ? n : "geom " + std::to_string(g)) + " (body " +
         (b ? b : std::to_string(m->geom_bodyid[g])) + ")";
}

nlohmann::json PartJson(const TerrainPart& p) {
  nlohmann::json j = {{"type", TerrainKindName(p.kind)}};
  switch (p.kind) {
    case TerrainKind::kSlope:
      j.update({{"start", p.start},
                {"length", p.length},
                {"angle_deg", p.angle_deg},
                {"landing", p.landing},
                {"width", p.width},
                {"y", p.y}});
      break;
    case TerrainKind::kStairs:
      j.update({{"start", p.start},
                {"rise", p.rise},
                {"run", p.run},
                {"count", p.count},
                {"landing", p.landing},
                {"up", p.up},
                {"down", p.down},
                {"width", p.width},
                {"y", p.y}});
      break;
    case TerrainKind::kRough:
      j.update({{"start", p.start},
                {"length", p.length},
                {"width", p.width},
                {"tile", p.tile},
                {"height", p.height},
                {"level", p.level},
                {"y", p.y}});
      break;
    case TerrainKind::kPlatform:
      j.update({{"x", p.x},
                {"y", p.y},
                {"size_x", p.size_x},
                {"size_y", p.size_y},
                {"height", p.height}});
      break;
  }
  return j;
}

}  // namespace

TerrainMonitor::TerrainMonitor(const mjModel* m) {
  const char* sides[2] = {"left", "right"};
  ok_ = true;
  for (int s = 0; s < 2; ++s) {
    const std::string side = sides[s];
    foot_[s] = mj_name2id(m, mjOBJ_BODY, (side + "_foot").c_str());
    sole_geom_[s] = mj_name2id(m, mjOBJ_GEOM, (side + "_sole").c_str());
    sole_site_[s] = mj_name2id(m, mjOBJ_SITE, (side + "_sole").c_str());
    if (foot_[s] < 0 || sole_geom_[s] < 0 || sole_site_[s] < 0 ||
        m->geom_type[sole_geom_[s]] != mjGEOM_BOX)
      ok_ = false;
  }
  pelvis_ = mj_name2id(m, mjOBJ_BODY, "pelvis");
  if (pelvis_ < 0) pelvis_ = m->nbody > 1 ? 1 : 0;
}

void TerrainMonitor::Start(const mjModel* m, const mjData* d) {
  (void)m;
  if (!ok_) return;
  sole_z0_ = 0.5 * (d->site_xpos[3 * sole_site_[0] + 2] +
                    d->site_xpos[3 * sole_site_[1] + 2]);
  pelvis_z0_ = d->xpos[3 * pelvis_ + 2];
}

void TerrainMonitor::Sample(const mjModel* m, const mjData* d,
                            const BalanceState& bal, double t) {
  if (!ok_) return;
  // faults: a ground contact of a robot geom that is no sole, or of a sole
  // on a side face
  bool non_sole = false, stub = false;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const bool g1 = m->geom_bodyid[c.geom1] == 0;
    const bool g2 = m->geom_bodyid[c.geom2] == 0;
    if (g1 == g2) continue;  // not robot-ground
    const int robot = g1 ? c.geom2 : c.geom1;
    const int ground = g1 ? c.geom1 : c.geom2;
    const int s = robot == sole_geom_[0] ? 0 : robot == sole_geom_[1] ? 1 : -1;
    std::string what;
    if (s < 0) {
      non_sole = true;
      what = GeomLabel(m, robot) + " touches " + GeomLabel(m, ground);
    } else {
      // the contact point in the sole box's frame
      const mjtNum* R = d->geom_xmat + 9 * robot;
      const mjtNum* o = d->geom_xpos + 3 * robot;
      double zl = 0;
      for (int k = 0; k < 3; ++k) zl += R[3 * k + 2] * (c.pos[k] - o[k]);
      const double bottom = -m->geom_size[3 * robot + 2];
      if (zl <= bottom + kSoleFaceTolerance) continue;
      stub = true;
      what = GeomLabel(m, robot) + " touches " + GeomLabel(m, ground) +
             " with a side face (" + std::to_string(zl - bottom) +
             " m above its bottom)";
    }
    if (first_fault_.empty())
      first_fault_ = "t = " + std::to_string(t) + " s: " + what;
  }
  non_sole_samples_ += non_sole ? 1 : 0;
  stub_samples_ += stub ? 1 : 0;

  // slip: how far the loaded foot's sole point moves from where it was
  // when the load came on
  for (int s = 0; s < 2; ++s) {
    const Eigen::Vector2d p(d->site_xpos[3 * sole_site_[s]],
                            d->site_xpos[3 * sole_site_[s] + 1]);
    const bool loaded = bal.feet[s].force.z() > kStanceLoadForce;
    if (loaded && !loaded_[s]) {
      at_load_[s] = p;
      slip_now_[s] = 0;
    }
    if (loaded) slip_now_[s] = std::max(slip_now_[s], (p - at_load_[s]).norm());
    if (!loaded && loaded_[s]) slips_.push_back(slip_now_[s]);
    loaded_[s] = loaded;
  }
}

std::vector<double> TerrainMonitor::stance_slips() const {
  std::vector<double> all = slips_;
  for (int s = 0; s < 2; ++s)
    if (loaded_[s]) all.push_back(slip_now_[s]);
  return all;
}

double TerrainMonitor::max_slip() const {
  const std::vector<double> all = stance_slips();
  return all.empty() ? 0 : *std::max_element(all.begin(), all.end());
}

std::string TerrainMonitor::Json(const mjModel* m, const mjData* d,
                                 const Terrain& terrain) const {
  nlohmann::json parts = nlohmann::json::array();
  for (const TerrainPart& p : terrain.parts) parts.push_back(PartJson(p));
  nlohmann::json j = {{"parts", parts},
                      {"boxes", TerrainBoxesFromModel(m).size()}};
  if (!ok_) return j.dump();
  const double sole_z1 = 0.5 * (d->site_xpos[3 * sole_site_[0] + 2] +
                                d->site_xpos[3 * sole_site_[1] + 2]);
  const std::vector<double> all = stance_slips();
  j.update(
      {{"height_climbed_m", sole_z1 - sole_z0_},
       {"sole_z_start_m", sole_z0_},
       {"sole_z_end_m", sole_z1},
       {"pelvis_z_start_m", pelvis_z0_},
       {"pelvis_z_end_m", d->xpos[3 * pelvis_ + 2]},
       {"stances", all.size()},
       {"max_stance_slip_m", max_slip()},
       {"stance_slips_m", all},
       {"non_sole_contact_samples", non_sole_samples_},
       {"sole_side_contact_samples", stub_samples_},
       {"first_fault", first_fault_.empty() ? nlohmann::json(nullptr)
                                            : nlohmann::json(first_fault_)}});
  return j.dump();
}

}  // namespace kubir
