// kubir model info | kubir model keyframe: what the model is, and a closed
// keyframe pose for it.
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/registry.h"
#include "runner/model_info.h"
#include "sim/handlers.h"
#include "sim/linkage.h"
#include "sim/model_data.h"
#include "sim/model_stats.h"
#include "sim/mujoco_handles.h"

namespace kubir::cli {

namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

void PrintTable(const nlohmann::json& j) {
  std::printf("model      %s (pose: %s)\n",
              j["model"].get<std::string>().c_str(),
              j["pose"].get<std::string>().c_str());
  std::printf(
      "dof        nq %d, nv %d, actuators %d, actuated robot joints %d\n",
      j["nq"].get<int>(), j["nv"].get<int>(), j["nu"].get<int>(),
      j["actuated_joints"].get<int>());
  std::printf("mass       %.3f kg\n", j["total_mass_kg"].get<double>());
  std::printf("height     %.4f m\n", j["height_m"].get<double>());
  std::printf("timestep   %g s\n\n", j["timestep"].get<double>());
  for (const auto& [group, list] : j["groups"].items()) {
    std::printf("%-5s (%zu):", group.c_str(), list.size());
    for (const auto& n : list) std::printf(" %s", n.get<std::string>().c_str());
    std::printf("\n");
  }
  std::printf(
      "\nfour-bar loops        q[deg]  beta[deg]  d[m]      d_analytic[m]  "
      "arm[m]    gap[m]\n");
  for (const auto& l : j["fourbar_loops"]) {
    std::printf("  %-20s %7.2f  %8.2f  %.6f  %.6f       %.5f  %.2e\n",
                l["joint"].get<std::string>().c_str(),
                l["angle_rad"].get<double>() * kRadToDeg,
                l["beta_rad"].get<double>() * kRadToDeg,
                l["screw_length_m"].get<double>(),
                l["screw_length_analytic_m"].get<double>(),
                l["moment_arm_m"].get<double>(), l["loop_gap_m"].get<double>());
  }
  std::printf("  largest loop gap %.3e m\n", j["max_loop_gap_m"].get<double>());
  std::printf(
      "\nactuators            joint                 gear       ctrl range [N "
      "m]    rated [N m]\n");
  for (const auto& a : j["actuators"]) {
    std::printf(
        "  %-18s %-20s %9.2f  [%7.4f, %7.4f]  %s\n",
        a["name"].get<std::string>().c_str(),
        a["joint"].get<std::string>().c_str(), a["gear"].get<double>(),
        a["ctrl_min"].get<double>(), a["ctrl_max"].get<double>(),
        a.contains("rated_motor_torque_Nm")
            ? std::to_string(a["rated_motor_torque_Nm"].get<double>()).c_str()
            : "-");
  }
}

// Sets a symmetric bent-knee pose (feet flat, trunk upright), closes every
// loop and puts the soles on the floor; prints a <key> element.
void PrintKeyframe(const mjModel* m, mjData* d, const std::string& name,
                   double knee_deg, double sink) {
  mj_resetData(m, d);
  const double k = knee_deg / kRadToDeg;
  for (const char* side : {"left", "right"}) {
    const std::string s(side);
    d->qpos[m->jnt_qposadr[RequireId(m, mjOBJ_JOINT, s + "_thigh")]] = -k / 2;
    d->qpos[m->jnt_qposadr[RequireId(m, mjOBJ_JOINT, s + "_knee")]] = k;
    d->qpos[m->jnt_qposadr[RequireId(m, mjOBJ_JOINT, s + "_ankle_pitch")]] =
        -k / 2;
  }
  const double gap = CloseLoops(m, d, FindLinkageLoops(m));
  double zmin, zmax;
  RobotZExtent(m, d, &zmin, &zmax);
  d->qpos[2] -= zmin + sink;
  mj_kinematics(m, d);
  std::printf("<!-- knee %g deg, largest loop gap %.2e m -->\n", knee_deg, gap);
  std::printf("<key name=\"%s\" qpos=\"", name.c_str());
  for (int i = 0; i < m->nq; ++i) {
    std::printf("%s%.17g", i ? " " : "", d->qpos[i]);
  }
  std::printf("\"/>\n");
}

void Register(CLI::App& app) {
  auto* model = app.add_subcommand("model", "Inspect the robot model");
  model->require_subcommand(1);

  struct InfoOptions {
    std::string path;
    std::string key = "stand";
    bool json = false;
  };
  auto opts = std::make_shared<InfoOptions>();
  auto* info = model->add_subcommand(
      "info", "DOF, joint groups, mass, height, four-bar loops, actuators");
  info->add_option("MODEL", opts->path, "MJCF file (default: model/scene.xml)");
  info->add_flag("--json", opts->json, "Print JSON instead of a table");
  info->add_option("--pose", opts->key,
                   "Keyframe to evaluate ('qpos0' for the reference pose)")
      ->capture_default_str();
  info->callback([opts] {
    const std::string path =
        opts->path.empty() ? DefaultModelPath() : opts->path;
    std::string warning;
    const nlohmann::json j = ModelInfo(path, opts->key, &warning);
    if (opts->json) {
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      PrintTable(j);
    }
    if (!warning.empty()) {
      throw Error("model file '" + path + "': MuJoCo warned: " + warning);
    }
  });

  struct KeyOptions {
    std::string path;
    std::string name = "stand";
    double knee_deg = 24;
    double sink = 0.0005;
  };
  auto kopts = std::make_shared<KeyOptions>();
  auto* key = model->add_subcommand(
      "keyframe", "Print a closed-loop bent-knee keyframe for scene.xml");
  key->add_option("MODEL", kopts->path, "MJCF file (default: model/scene.xml)");
  key->add_option("--name", kopts->name, "Keyframe name")
      ->capture_default_str();
  key->add_option("--knee", kopts->knee_deg, "Knee flexion [deg]")
      ->check(CLI::Range(0.0, 110.0))
      ->capture_default_str();
  key->add_option("--sink", kopts->sink, "Sole penetration into the floor [m]")
      ->check(CLI::Range(0.0, 0.01))
      ->capture_default_str();
  key->callback([kopts] {
    const std::string path =
        kopts->path.empty() ? DefaultModelPath() : kopts->path;
    ModelPtr m = LoadModel(path);
    DataPtr d = MakeData(m.get());
    PrintKeyframe(m.get(), d.get(), kopts->name, kopts->knee_deg, kopts->sink);
  });
}

}  // namespace

KUBIR_CLI_COMMAND(10, Register);

}  // namespace kubir::cli
