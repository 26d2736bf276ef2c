// kubir analytic roll2link | kubir analytic fourbar JOINT: the thesis's
// closed-form models as CSV on stdout (SI units, radians).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <system_error>
#include <vector>

#include "analytic/fourbar.h"
#include "analytic/roll2link.h"
#include "cli/registry.h"
#include "sim/mujoco_handles.h"

namespace kubir::cli {

namespace {

constexpr char kFourbarPrefix[] = "fourbar/";

// shortest round-trip decimal form of a double
std::string Num(double v) {
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

void PrintRow(const std::vector<double>& values) {
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line += ',';
    line += Num(values[i]);
  }
  line += '\n';
  std::fputs(line.c_str(), stdout);
}

struct Roll2LinkOptions {
  std::string convention = "V";
  double theta2_final_deg = -10.0;
};

void RunRoll2Link(const Roll2LinkOptions& o) {
  const roll2link::Convention c = o.convention == "H"
                                      ? roll2link::Convention::kH
                                      : roll2link::Convention::kV;
  const auto rows = roll2link::Benchmark(roll2link::Params{}, c,
                                         o.theta2_final_deg * roll2link::kDeg);
  std::fputs("t,theta1,theta2,tau1,tau2,fz,y_zmp\n", stdout);
  for (const roll2link::BenchmarkRow& r : rows) {
    PrintRow({r.t, r.theta1, r.theta2, r.tau1, r.tau2, r.fz, r.y_zmp});
  }
}

struct FourbarOptions {
  std::string joint;
  std::string model;
  int points = 101;
};

// names J of every `fourbar/J` numeric in the model
std::vector<std::string> LinkageJoints(const mjModel* m) {
  std::vector<std::string> out;
  const std::string prefix = kFourbarPrefix;
  for (int i = 0; i < m->nnumeric; ++i) {
    const std::string name = m->names + m->name_numericadr[i];
    if (name.rfind(prefix, 0) == 0) out.push_back(name.substr(prefix.size()));
  }
  return out;
}

void RunFourbar(const FourbarOptions& o) {
  const std::string path = o.model.empty() ? DefaultModelPath() : o.model;
  const ModelPtr m = LoadModel(path);
  const std::string key = kFourbarPrefix + o.joint;
  const int id = mj_name2id(m.get(), mjOBJ_NUMERIC, key.c_str());
  if (id < 0) {
    std::string known;
    for (const std::string& j : LinkageJoints(m.get())) {
      known += (known.empty() ? "" : ", ") + j;
    }
    throw Error(path + ": joint '" + o.joint + "' has no custom numeric '" +
                key +
                "'; linkage joints: " + (known.empty() ? "(none)" : known));
  }
  // fourbar/J = a2 a3 a4 alpha beta0 sign, beta = beta0 + sign * q
  if (m->numeric_size[id] != 6) {
    throw Error(path + ": numeric '" + key + "' has " +
                std::to_string(m->numeric_size[id]) +
                " values; expected 6 (a2 a3 a4 alpha beta0 sign)");
  }
  const mjtNum* v = m->numeric_data + m->numeric_adr[id];
  const fourbar::Geometry g{v[0], v[1], v[2], v[3]};
  const double beta0 = v[4], sign = v[5];
  const int jnt = mj_name2id(m.get(), mjOBJ_JOINT, o.joint.c_str());
  if (jnt < 0) {
    throw Error(path + ": numeric '" + key + "' names no joint '" + o.joint +
                "'");
  }
  if (!m->jnt_limited[jnt]) {
    throw Error(path + ": joint '" + o.joint +
                "' has no range (limited=false)");
  }
  const double lo = m->jnt_range[2 * jnt], hi = m->jnt_range[2 * jnt + 1];
  std::fputs("q,beta,d,moment_arm\n", stdout);
  for (int k = 0; k < o.points; ++k) {
    const double q =
        k == o.points - 1 ? hi : lo + (hi - lo) * k / (o.points - 1);
    const double beta = beta0 + sign * q;
    PrintRow(
        {q, beta, fourbar::ScrewLength(g, beta), fourbar::MomentArm(g, beta)});
  }
}

void Register(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "analytic", "Closed-form thesis models (corrected equations) as CSV");
  cmd->require_subcommand(1);

  static Roll2LinkOptions roll;
  auto* r = cmd->add_subcommand(
      "roll2link",
      "Two-link roll benchmark (thesis §5.2, eq 5.14-5.19): 201 rows, 0..1 s");
  r->add_option("--convention", roll.convention,
                "Angle convention: H (thesis, from horizontal) or V (upright)")
      ->check(CLI::IsMember({"H", "V"}))
      ->capture_default_str();
  r->add_option("--theta2-final", roll.theta2_final_deg,
                "Final waist roll angle theta2 [deg] (theta1 goes 0 -> 10 deg)")
      ->check(CLI::Range(-180.0, 180.0))
      ->capture_default_str();
  r->callback([] { RunRoll2Link(roll); });

  static FourbarOptions fb;
  auto* f = cmd->add_subcommand(
      "fourbar",
      "Four-bar screw length and moment arm over a linkage joint's range "
      "(eq 3.8, dd/dbeta)");
  f->add_option("JOINT", fb.joint, "Linkage joint, e.g. left_knee")->required();
  f->add_option("--model", fb.model, "MJCF model (default: model/scene.xml)")
      ->check(CLI::ExistingFile);
  f->add_option("--points", fb.points, "Number of samples over the range")
      ->check(CLI::Range(2, 1000000))
      ->capture_default_str();
  f->callback([] { RunFourbar(fb); });
}

}  // namespace

KUBIR_CLI_COMMAND(40, Register);

}  // namespace kubir::cli
