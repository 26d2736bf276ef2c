#include "report/thesis_page.h"

#include <mujoco/mujoco.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analytic/drive.h"
#include "compare/thesis_figures.h"
#include "compare/tolerances.h"
#include "log/log_reader.h"
#include "report/page.h"
#include "report/plot.h"
#include "sim/drive_model.h"
#include "sim/mujoco_handles.h"

namespace kubir::report {

namespace {

using thesis::Table;

// samples per swept joint range (Fig 4.4–4.6) and along the roll path
// (Fig 4.8–4.11)
constexpr int kPitchSamples = 41;
constexpr int kRollSamples = 29;

bool Exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

// ---------------------------------------------------------------- walk ----

// one support-leg or swing-leg motor in single support
double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double at = q * (v.size() - 1);
  const size_t i = static_cast<size_t>(at);
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (at - i) * (v[i + 1] - v[i]);
}

// rated motor torque and the motor -> joint gear of actuator `name`
void Rating(const mjModel* m, const std::string& name, double* rated,
            double* gear) {
  const int a = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
  const int r = mj_name2id(m, mjOBJ_NUMERIC, ("rated_torque/" + name).c_str());
  if (a < 0 || r < 0) {
    throw Error("thesis: the model has no actuator or rated_torque/" + name);
  }
  *rated = m->numeric_data[m->numeric_adr[r]];
  *gear = m->actuator_gear[6 * a];
}

// --------------------------------------------------------------- drives ----

// the leg motor groups whose speed and heat the page states (§4.1: the
// screws; §4.2: the rolls)
const char* const kDriveMotors[] = {"thigh", "knee", "ankle_pitch",
                                    "ankle_roll", "waist_roll"};

// a speed in whole rpm, from 10 000 to three significant figures, thousands
// set apart: 7595.0 -> "7 595", 38953 -> "39 000"
std::string Rpm(double v) {
  double r = std::round(v);
  if (std::fabs(v) >= 10000) {
    const double unit =
        std::pow(10.0, std::floor(std::log10(std::fabs(v))) - 2);
    r = std::round(v / unit) * unit;
  }
  const long long n = std::llround(r);
  const std::string d = std::to_string(n < 0 ? -n : n);
  std::string out = n < 0 ? "-" : "";
  for (size_t i = 0; i < d.size(); ++i) {
    if (i > 0 && (d.size() - i) % 3 == 0) out += ' ';
    out += d[i];
  }
  return out;
}

// the larger of the two (NaN when neither is a number)
double Larger(double a, double b) {
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return std::max(a, b);
}

// the figures of a dc_motor run's summary.json `drives.joints.<actuator>`
DriveDemand FromSummary(const nlohmann::json& j) {
  DriveDemand d;
  d.catalogue = j.at("motor").get<std::string>();
  d.no_load_rpm = j.at("no_load_speed_rpm").get<double>();
  d.supply_voltage = j.value("supply_voltage_v", NAN);
  d.rated = j.value("rated_torque_nm", NAN);
  d.peak_rpm = j.at("peak_speed_rpm").get<double>();
  d.p95_rpm = j.at("p95_speed_ratio").get<double>() * d.no_load_rpm;
  d.rms_rated = j.at("rms_torque_rated_ratio").get<double>();
  d.voltage_fraction = j.at("voltage_limit_fraction").get<double>();
  d.current_fraction = j.at("current_limit_fraction").get<double>();
  d.peak_winding_c = j.value("peak_winding_temp_c", NAN);
  d.winding_margin_k = j.value("winding_temp_margin_c", NAN);
  return d;
}

// the worse of a motor group's two sides, figure by figure
DriveDemand Worse(const DriveDemand& a, const DriveDemand& b) {
  DriveDemand d = a;
  d.peak_rpm = std::max(a.peak_rpm, b.peak_rpm);
  d.p95_rpm = std::max(a.p95_rpm, b.p95_rpm);
  d.rms_rated = std::max(a.rms_rated, b.rms_rated);
  d.voltage_fraction = Larger(a.voltage_fraction, b.voltage_fraction);
  d.current_fraction = Larger(a.current_fraction, b.current_fraction);
  d.peak_winding_c = Larger(a.peak_winding_c, b.peak_winding_c);
  // the smaller margin
  d.winding_margin_k = -Larger(-a.winding_margin_k, -b.winding_margin_k);
  return d;
}

// ---------------------------------------------------------------- page ----

std::string Sci(double v) { return Format(v, "%.2g"); }

// a plot of columns of one figure's CSV against x
Plot FigurePlot(const std::string& file, const std::string& title,
                const std::string& csv, const std::string& xcol,
                const std::string& xlabel, const std::string& ylabel,
                const std::vector<std::pair<std::string, std::string>>& curves,
                const std::string& extra = "") {
  Plot p{file, title, ylabel, {}, extra, xcol, xlabel};
  // printed dashed, corrected thick and pale, simulated thin on top
  for (const auto& [col, name] : curves) {
    std::string style = "lines lw 1.5 lc rgb '#d95f02'";
    if (col.find("printed") != std::string::npos)
      style = "lines lw 2 lc rgb '#7570b3' dt 2";
    if (name.rfind("corrected", 0) == 0 || name.rfind("analytic", 0) == 0)
      style = "lines lw 6 lc rgb '#9ecae1'";
    if (col.find("_fwd") != std::string::npos)
      style = "lines lw 1.5 lc rgb '#1b9e77' dt 4";
    if (col == "rated") style = "lines lw 1.5 lc rgb 'red' dt 3";
    p.series.push_back({col, name, csv, style});
  }
  return p;
}

std::string RatedLine(double rated) {
  return "set arrow 1 from graph 0, first " + Format(rated, "%.6g") +
         " to graph 1, first " + Format(rated, "%.6g") +
         " nohead lc rgb 'red' dt 3\nset arrow 2 from graph 0, first " +
         Format(-rated, "%.6g") + " to graph 1, first " +
         Format(-rated, "%.6g") + " nohead lc rgb 'red' dt 3";
}

std::string Verdict(bool holds) {
  return holds ? "<span class='ok'>holds</span>"
               : "<span class='bad'>does not hold</span>";
}

struct Figures {
  std::vector<thesis::PitchLoad> pitch;
  thesis::RollLoads roll;
  thesis::Roll2LinkFigure r2l[2];  // H, V
  thesis::CubicFigure cubic;
  double roll_rated[4] = {0, 0, 0, 0};  // joint-side ratings of tau1..4
};

void PitchSection(const Figures& f, const std::string& data,
                  std::vector<Plot>* plots, report::Page* page) {
  page->Raw(
      "<h2 id='fig4_4'>Fig 4.4–4.6 (§4.1): load of the ankle, knee and "
      "thigh pitch joints of the support leg</h2>");
  page->Paragraph(
      "<b>Equations:</b> eq 4.1–4.3 (screw force from the weight the joint "
      "carries, M<sub>i</sub> = 89, 86, 81 kgf) and eq 4.4 (motor torque "
      "τ = F l<sub>b</sub>/(2πη)·A). <b>Errata corrected:</b> the masses are "
      "kgf, so g is restored (docs/ERRATA.md E10); A = 1/5.8, not 5.8 (E10: "
      "0.0609789 N m per 1000 N); the screw's moment arm is ∂d/∂β "
      "(virtual work), not a<sub>4</sub> cos ψ of eq 3.18–3.19 (docs/ERRATA.md "
      "E8). Eq 4.1–4.3's levers and angles (L<sub>i2</sub>, "
      "θ<sub>i1</sub>, θ<sub>i3</sub>, N<sub>1</sub>, N<sub>2</sub>) are "
      "dimensions of Fig 4.1–4.3, which the text does not give; the "
      "<b>printed</b> curve reads them with the model's geometry: the thesis's "
      "weight lumped at the next joint up (ankle: at the knee, L<sub>11</sub> "
      "= shank; knee: at the hip, L<sub>21</sub> = thigh; thigh: at the "
      "carried COM, L<sub>32</sub> assumed), over the corrected arm ∂d/∂β. "
      "<b>Corrected:</b> the gravity torque Φ of the 7-link sagittal tree "
      "(eq 3.7, the model's masses) over ∂d/∂β. <b>Simulated:</b> static "
      "holds of the robot on its left foot (foot fixed flat, every other "
      "joint at 0, the joint swept over 5–95 % of its range), the screw force "
      "of the linkage model (closed-chain projection of MuJoCo's inverse "
      "dynamics, as compare_sagittal_test).");
  std::vector<std::vector<Cell>> rows;
  for (const thesis::PitchLoad& p : f.pitch) {
    const std::string csv = data + "/fig" + p.figure.substr(0, 1) + "_" +
                            p.figure.substr(2) + "_" + p.name + ".csv";
    const std::string stem =
        "fig" + p.figure.substr(0, 1) + "_" + p.figure.substr(2) + "_" + p.name;
    plots->push_back(FigurePlot(
        stem + "_force.png",
        "Fig " + p.figure + ": " + p.joint + " screw force (hold)", csv,
        "beta_deg", "beta [deg]", "screw force [N]",
        {{"f_printed", "printed eq 4." + std::to_string(p.figure.back() - '3') +
                           " (thesis weight " + Format(p.thesis_kgf, "%.0f") +
                           " kgf, one lever)"},
         {"f_corrected", "corrected (7-link tree / dd/dbeta)"},
         {"f_sim", "simulated hold (linkage model)"}}));
    plots->push_back(FigurePlot(
        stem + "_motor.png",
        "Fig " + p.figure + ": " + p.joint + " motor torque (eq 4.4)", csv,
        "beta_deg", "beta [deg]", "|motor torque| [N m]",
        {{"motor_printed", "printed"},
         {"motor_corrected", "corrected"},
         {"motor_sim", "simulated"},
         {"rated", "rated (Table 2.1)"}}));
    page->Heading(3, "Fig " + p.figure + ": " + p.joint);
    page->Image("thesis/" + stem + "_force.png");
    page->Image("thesis/" + stem + "_motor.png");
    const auto& t = p.table;
    const double b0 = t.rows.front()[t.Col("beta_deg")],
                 b1 = t.rows.back()[t.Col("beta_deg")];
    rows.push_back(
        {{"Fig " + p.figure + " " + report::Escape(p.joint)},
         {Format(std::min(b0, b1), "%.0f") + "–" +
          Format(std::max(b0, b1), "%.0f")},
         {Format(p.thesis_kgf, "%.0f") + " / " + Format(p.carried_kg, "%.1f")},
         {Format(p.peak_ratio_printed, "%.2f"),
          p.peak_ratio_printed > 1 ? "bad" : ""},
         {Format(p.peak_ratio_corrected, "%.2f"),
          p.peak_ratio_corrected > 1 ? "bad" : ""},
         {Format(p.peak_ratio_sim, "%.2f"), p.peak_ratio_sim > 1 ? "bad" : ""},
         {Sci(p.worst_rigid_rel)},
         {Format(p.worst_lumped_nm, "%.2f")},
         {Format(p.worst_linkage_nm, "%.1f")},
         {Format(p.worst_printed_nm, "%.1f")}});
  }
  page->Table({"figure", "β range [deg]", "M thesis [kgf] / model [kg]",
               "peak demand/rated printed", "corrected", "simulated",
               "rigid hold vs tree (rel)", "linkage hold vs lumped tree [N m]",
               "linkage hold vs tree [N m]", "printed vs simulated [N m]"},
              rows);
  page->Paragraph(
      "Largest differences, over the plotted samples, as joint-torque "
      "equivalents |ΔF|·∂d/∂β. Rigid variant vs tree: bound " +
      Sci(tolerance::kSagittalRigidRel) +
      " relative (compare_sagittal_test). Linkage model vs the tree with "
      "the housings and nuts frozen into their links: what is left is the "
      "swept loop's own housing and nut moving against its link, bound " +
      Format(tolerance::kLumpedLinkageTorque, "%.2f") +
      " N m. Linkage model vs the plain tree: the weight of the 6.3 kg of "
      "housings and nuts the tree (and the thesis) leave out, reported: "
      "compare_sagittal_test bounds it by " +
      Format(tolerance::kMissingLinkageTorque, "%.2f") +
      " N m for 0.15 m of lever, and the whole robot tilting about the ankle "
      "here gives the upper loops far longer levers. Printed vs simulated: "
      "reported, no bound.");
}

void RollSection(const Figures& f, const std::string& data,
                 std::vector<Plot>* plots, report::Page* page) {
  const thesis::RollLoads& r = f.roll;
  page->Raw(
      "<h2 id='fig4_8'>Fig 4.8–4.11 (§4.2): roll load of the support "
      "ankle, support waist, swing waist and swing ankle</h2>");
  page->Paragraph(
      "<b>Equation:</b> the §4.2 load torques τ<sub>1</sub>…τ<sub>4</sub> of "
      "the 4-link frontal chain (Fig 4.7). <b>Errata corrected:</b> g is "
      "missing (masses in kgf) and each mass gets one lever, where the "
      "horizontal distance of every outboard mass from the joint belongs "
      "(docs/ERRATA.md E12). <b>Printed:</b> g·Σ m<sub>i</sub> "
      "l<sub>i</sub> sin θ<sub>i</sub> (g restored). <b>Corrected:</b> the "
      "true quasi-static moment balance (roll_load::GravityLoad). "
      "<b>Simulated:</b> static holds (MuJoCo inverse dynamics) of a rig "
      "generated from the same chain (roll_load::DefaultChain(): assumed "
      "masses and levers, joints 2 and 3 coincident), as "
      "compare_roll_load_test. All angles move together: θ<sub>1</sub> = "
      "θ<sub>2</sub> = 7°·s, θ<sub>3</sub> = θ<sub>4</sub> = 9°·s, s = 0…1; "
      "the peaks are over the " +
      std::to_string(r.grid_poses) +
      "-pose grid of the whole ranges. Torques are the actuator's holding "
      "torque; dotted red: ± the joint's rating (rated motor torque × "
      "reduction, model/kubir.xml).");
  const char* names[4] = {"Fig 4.8: support ankle roll (tau1)",
                          "Fig 4.9: support waist roll (tau2)",
                          "Fig 4.10: swing waist roll (tau3)",
                          "Fig 4.11: swing ankle roll (tau4)"};
  const char* files[4] = {"fig4_8", "fig4_9", "fig4_10", "fig4_11"};
  std::vector<std::vector<Cell>> rows;
  for (int i = 0; i < 4; ++i) {
    const std::string k = std::to_string(i + 1);
    plots->push_back(FigurePlot(
        std::string(files[i]) + ".png", names[i], data + "/fig4_8_roll.csv",
        "theta" + k + "_deg", "theta" + k + " [deg]", "holding torque [N m]",
        {{"printed" + k, "printed (one lever per mass, g restored)"},
         {"true" + k, "corrected (true moment balance)"},
         {"sim" + k, "simulated hold"}},
        RatedLine(f.roll_rated[i])));
    page->Heading(3, names[i]);
    page->Image(std::string("thesis/") + files[i] + ".png");
    rows.push_back({{names[i]},
                    {Format(r.peak_printed[i], "%.1f")},
                    {Format(r.peak_true[i], "%.1f")},
                    {Format(f.roll_rated[i], "%.1f")},
                    {Format(r.peak_true[i] / f.roll_rated[i], "%.2f"),
                     r.peak_true[i] > f.roll_rated[i] ? "bad" : "ok"},
                    {Format(r.worst_printed[i], "%.1f")}});
  }
  page->Table({"joint", "peak printed [N m]", "peak true [N m]", "rating [N m]",
               "peak true / rating", "printed vs simulated [N m]"},
              rows);
  page->Paragraph("Simulated vs corrected: largest difference " +
                  Sci(r.worst_true_rel) + " of the largest torque (bound " +
                  Sci(tolerance::kRollLoadTrueRel) +
                  ", compare_roll_load_test). Printed vs simulated: "
                  "reported, no bound.");
}

void CubicSection(const Figures& f, const std::string& data,
                  std::vector<Plot>* plots, report::Page* page) {
  const thesis::CubicFigure& c = f.cubic;
  page->Raw(
      "<h2 id='fig5_3'>Fig 5.3–5.5: the cubic trajectory (eq 5.19)"
      "</h2>");
  page->Paragraph(
      "<b>Equation:</b> eq 5.18–5.19, θ(t) = θ<sub>0</sub> + "
      "3(θ<sub>f</sub>−θ<sub>0</sub>)t² − 2(θ<sub>f</sub>−θ<sub>0</sub>)t³, "
      "0 → 10° in 1 s. <b>Erratum corrected:</b> E7 of docs/ERRATA.md (the "
      "printed form "
      "holds for t<sub>f</sub> = 1 s only, and its θ<sub>0</sub>, "
      "θ<sub>1</sub> clash with the joint angles): the general form "
      "θ<sub>0</sub> + 3Δ(t/t<sub>f</sub>)² − 2Δ(t/t<sub>f</sub>)³. "
      "<b>Simulated:</b> θ<sub>1</sub> of the two-link benchmark run forward "
      "in MuJoCo (convention V), feed-forward eq 5.17 plus PD, as "
      "compare_roll2link_test.");
  const char* what[3] = {"pos", "vel", "acc"};
  const char* label[3] = {"Fig 5.3: position", "Fig 5.4: velocity",
                          "Fig 5.5: acceleration"};
  const char* unit[3] = {"position [deg]", "velocity [deg/s]",
                         "acceleration [deg/s^2]"};
  for (int i = 0; i < 3; ++i) {
    const std::string w = what[i];
    plots->push_back(
        FigurePlot("fig5_" + std::to_string(3 + i) + ".png", label[i],
                   data + "/fig5_3_cubic.csv", "t", "t [s]", unit[i],
                   {{w + "_printed", "printed eq 5.19 (t_f = 1 s)"},
                    {w, "corrected (general form, erratum E7)"},
                    {w + "_sim", "simulated (forward run, theta1)"}}));
    page->Heading(3, label[i]);
    page->Image("thesis/fig5_" + std::to_string(3 + i) + ".png");
  }
  page->Paragraph("Printed vs general form: largest difference " +
                  Sci(c.worst_printed) +
                  " (the same polynomial at t<sub>f</sub> = 1 s). Simulated "
                  "vs analytic (the forward run's tracking, reported): " +
                  Sci(c.worst_sim_pos) + "°, " + Sci(c.worst_sim_vel) +
                  "°/s, " + Sci(c.worst_sim_acc) + "°/s².");
}

void Roll2LinkSection(const Figures& f, const std::string& data,
                      std::vector<Plot>* plots, report::Page* page) {
  page->Raw(
      "<h2 id='fig5_6'>Fig 5.6–5.7: driving torques of the two-link "
      "roll benchmark</h2>");
  page->Paragraph(
      "<b>Equations:</b> eq 5.14–5.17 with Table 5.1 (θ<sub>1</sub> 0 → 10°, "
      "θ<sub>2</sub> 0 → −10° by eq 5.19 in 1 s). <b>Errata corrected:</b> "
      "eq 5.14–5.17 are right as printed in the thesis's convention H "
      "(angles from the horizontal); the upright robot's convention V needs "
      "the −sin gravity terms (docs/ERRATA.md E5); Table 5.1's inertias "
      "are read about the COM (E6). <b>Simulated:</b> model/bench/"
      "roll2link.xml (ankle 0.10 m above the ground): MuJoCo's inverse "
      "dynamics of the prescribed motion, and the actuator forces of a "
      "forward run tracking it.");
  std::vector<std::vector<Cell>> rows;
  for (const thesis::Roll2LinkFigure& r : f.r2l) {
    const std::string csv = data + "/fig5_6_roll2link_" + r.convention + ".csv";
    for (int j = 1; j <= 2; ++j) {
      const std::string k = std::to_string(j);
      const std::string file =
          "fig5_" + std::to_string(5 + j) + "_" + r.convention + ".png";
      const std::string title = "Fig 5." + std::to_string(5 + j) + ": " +
                                (j == 1 ? "ankle" : "waist") + " torque tau" +
                                k + ", convention " + r.convention;
      plots->push_back(FigurePlot(
          file, title, csv, "t", "t [s]", "torque [N m]",
          {{"tau" + k, "analytic eq 5.17"},
           {"tau" + k + "_id", "simulated, inverse dynamics"},
           {"tau" + k + "_fwd", "simulated, forward run (actuator force)"}}));
      page->Heading(3, title);
      page->Image("thesis/" + file);
    }
    rows.push_back({{"convention " + r.convention},
                    {Sci(r.worst_id_rel)},
                    {Sci(r.worst_fwd_rel)},
                    {Sci(r.worst_track)},
                    {Sci(r.worst_zmp)},
                    {Sci(r.worst_zmp_printed)}});
  }
  page->Raw("<h2 id='fig5_8'>Fig 5.8: ZMP of the two-link benchmark</h2>");
  page->Paragraph(
      "<b>Equation:</b> eq 5.7 on both links, y<sub>zmp</sub> = (τ<sub>1</sub>"
      " − h<sub>a</sub>Σmÿ)/F<sub>z</sub>. <b>Errata corrected:</b> E1 "
      "(+ΣT<sub>x</sub> in y<sub>zmp</sub>) and E4: eq 5.20 as printed "
      "leaves out link 2 and both rotational terms, drops squares and mixes "
      "the conventions; it is plotted as printed (ankle on the ground, "
      "y = +l sin θ). <b>Simulated:</b> the ZMP from the world's wrench on "
      "link 1 (cfrc_int) of the inverse dynamics above.");
  for (const thesis::Roll2LinkFigure& r : f.r2l) {
    const std::string file = "fig5_8_" + r.convention + ".png";
    const std::string title = "Fig 5.8: ZMP, convention " + r.convention;
    plots->push_back(FigurePlot(
        file, title, data + "/fig5_6_roll2link_" + r.convention + ".csv", "t",
        "t [s]", "y_zmp [m]",
        {{"zmp_printed", "printed eq 5.20"},
         {"zmp", "analytic eq 5.7 (corrected)"},
         {"zmp_sim", "simulated (reaction at the ankle)"}}));
    page->Heading(3, title);
    page->Image("thesis/" + file);
  }
  page->Table(
      {"Fig 5.6–5.8", "inverse dynamics vs eq 5.17 (rel)",
       "forward run vs eq 5.17 on its state (rel)", "tracking error [rad]",
       "ZMP simulated vs eq 5.7 [m]", "ZMP printed eq 5.20 vs simulated [m]"},
      rows);
  page->Paragraph("Bounds (compare_roll2link_test): inverse dynamics " +
                  Sci(tolerance::kRoll2LinkInverseRel) +
                  " relative, forward run " +
                  Sci(tolerance::kRoll2LinkForwardRel) + " relative, ZMP " +
                  Sci(tolerance::kRoll2LinkZmp) +
                  " m. The printed eq 5.20: reported, no bound.");
}

void ConclusionSection(const Figures& f, const WalkDemand& w,
                       report::Page* page) {
  page->Raw("<h2 id='conclusions'>The thesis's conclusions, checked</h2>");
  page->Paragraph(
      "Walk: " + report::Escape(w.scenario) + " in <code>" +
      report::Escape(w.dir) + "</code>, " + report::Escape(w.how) + "; " +
      Format(w.duration, "%.2f") + " s logged, " +
      Format(w.single_support_s, "%.2f") +
      " s of it in single support (exactly one foot in contact)" +
      (w.fell ? ", <span class='bad'>it fell</span>" : "") +
      ". Demand = |motor torque| / rated motor torque (screw motors: eq 4.4 "
      "from the screw force; roll motors: joint torque / reduction), over "
      "the single-support samples. Pass any run with --walk to see its "
      "demand.");
  std::vector<std::vector<Cell>> rows;
  for (const MotorDemand& m : w.motors) {
    const auto cell = [](double v) {
      return Cell{Format(v, "%.3f"), v > 1 ? "bad" : ""};
    };
    rows.push_back({{m.role + " " + m.motor},
                    {Format(m.rated, "%.3f")},
                    cell(m.peak),
                    cell(m.p95),
                    cell(m.median)});
  }
  page->Table({"motor (single support)", "rated [N m]", "peak demand/rated",
               "p95", "median"},
              rows);

  // §4.1: the knee motor slightly above its rating, the most loaded one
  const auto demand = [&](const std::string& role, const std::string& motor) {
    for (const MotorDemand& m : w.motors) {
      if (m.role == role && m.motor == motor) return m;
    }
    throw Error("thesis: no motor " + role + " " + motor);
  };
  const MotorDemand knee = demand("support", "knee");
  const double static_knee = f.pitch[1].peak_ratio_corrected;
  double static_other = 0, walk_other = 0;
  for (int i : {0, 2}) {
    static_other = std::max(static_other, f.pitch[i].peak_ratio_corrected);
  }
  double walk_other_p95 = 0;
  for (const char* j : {"thigh", "ankle_pitch"}) {
    walk_other = std::max(walk_other, demand("support", j).peak);
    walk_other_p95 = std::max(walk_other_p95, demand("support", j).p95);
  }
  // the claim has two parts: over the rating, and the most loaded of the
  // three screw motors
  const auto claim41 = [](double knee, double other) {
    return std::string("the knee ") +
           (knee > 1 ? "is over its rating" : "stays within its rating") +
           (knee > other ? " and is the most loaded screw motor"
                         : " but is not the most loaded screw motor");
  };
  const bool s41 = static_knee > 1 && static_knee > static_other;
  const bool w41 = knee.peak > 1 && knee.peak > walk_other;
  page->Heading(3,
                "§4.1: \"the knee motor's load is slightly above its "
                "rating\" (a bigger motor or a smaller frame is needed)");
  page->Paragraph(
      "The claim has two parts: the knee motor is over its rating, and it is "
      "the most loaded of the three screw motors (Fig 4.5 against Fig 4.4 and "
      "4.6). Static analysis (Fig 4.4–4.6, corrected, over 5–95 % of each "
      "joint's range): the knee's peak demand is " +
      Format(static_knee, "%.2f") +
      " of its rating, the ankle's and thigh's "
      "up to " +
      Format(static_other, "%.2f") + " (printed reading: knee " +
      Format(f.pitch[1].peak_ratio_printed, "%.2f") +
      "): " + claim41(static_knee, static_other) + ". The conclusion " +
      Verdict(s41) + " in the static analysis.");
  page->Paragraph(
      "Simulated walk: the support knee peaks at " + Format(knee.peak, "%.2f") +
      " (p95 " + Format(knee.p95, "%.2f") + ", median " +
      Format(knee.median, "%.2f") +
      "), the support thigh and ankle pitch at "
      "up to " +
      Format(walk_other, "%.2f") + ": " + claim41(knee.peak, walk_other) +
      ". The conclusion " + Verdict(w41) +
      " in the walk (judged on the peaks; by p95, which leaves out the "
      "briefest peaks: " +
      claim41(knee.p95, walk_other_p95) + ").");

  // §4.2: every roll load below its rating
  const char* roll_names[4] = {"support ankle roll", "support waist roll",
                               "swing waist roll", "swing ankle roll"};
  double static_roll = 0, walk_roll = 0;
  std::string static_at, walk_at;
  for (int i = 0; i < 4; ++i) {
    const double ratio = f.roll.peak_true[i] / f.roll_rated[i];
    if (ratio > static_roll) {
      static_roll = ratio;
      static_at = roll_names[i];
    }
  }
  for (const MotorDemand& m : w.motors) {
    if ((m.motor == "waist_roll" || m.motor == "ankle_roll") &&
        m.peak > walk_roll) {
      walk_roll = m.peak;
      walk_at = m.role + " " + m.motor;
    }
  }
  page->Heading(3, "§4.2: \"the roll loads stay below the ratings\"");
  page->Paragraph(
      "Static analysis (Fig 4.8–4.11, true moment balance over the thesis's "
      "ranges): the largest load is " +
      Format(static_roll, "%.2f") + " of its joint's rating, at the " +
      static_at + " (the printed form gives the support ankle " +
      Format(f.roll.peak_printed[0], "%.1f") + " N m against a rating of " +
      Format(f.roll_rated[0], "%.1f") + " N m). The conclusion " +
      Verdict(static_roll < 1) + " in the static analysis.");
  page->Paragraph(
      "Simulated walk: the largest roll-motor demand in single "
      "support is " +
      Format(walk_roll, "%.2f") + " of its rating, at the " + walk_at +
      " motor (see the table above for p95 and median). The "
      "conclusion " +
      Verdict(walk_roll < 1) + " in the walk.");
}

std::string Suffice(bool ok, const std::string& yes, const std::string& no) {
  return ok ? "<span class='ok'>" + yes + "</span>"
            : "<span class='bad'>" + no + "</span>";
}

// one motor group's verdict with speed and heat, from its figures
void DriveGroupVerdict(const std::vector<DriveDemand>& group, bool measured,
                       const std::string& what, report::Page* page) {
  const DriveDemand* fast = &group.front();
  const DriveDemand* hot = &group.front();
  bool speed_ok = true, heat_ok = true;
  for (const DriveDemand& d : group) {
    if (d.peak_rpm / d.no_load_rpm > fast->peak_rpm / fast->no_load_rpm)
      fast = &d;
    if (d.rms_rated > hot->rms_rated) hot = &d;
    // speed: ideal drives, the speed needed above the no-load speed; the
    // robot's drives, any step at the voltage line (the motor could not
    // follow)
    if (measured ? d.voltage_fraction > 0 : d.peak_rpm > d.no_load_rpm)
      speed_ok = false;
    if (d.rms_rated > 1 || d.winding_margin_k <= 0) heat_ok = false;
  }
  std::string speed = "Speed: the fastest is the " + fast->motor + " at " +
                      Format(fast->peak_rpm / fast->no_load_rpm, "%.2f") +
                      "× its no-load speed";
  if (measured)
    speed += ", at its voltage line " +
             Format(100 * fast->voltage_fraction, "%.1f") + " % of the time";
  speed += ": " + Suffice(speed_ok, "fast enough", "not fast enough") + ". ";
  std::string heat = "Heat: the largest RMS torque is the " + hot->motor +
                     "'s, " + Format(hot->rms_rated, "%.2f") + "× rated";
  if (measured && !std::isnan(hot->peak_winding_c))
    heat += " (its winding peaked at " + Format(hot->peak_winding_c, "%.1f") +
            " °C)";
  heat +=
      ": " + Suffice(heat_ok, "within", "over") + " the continuous rating. ";
  std::string limit = speed_ok && heat_ok     ? ""
                      : !speed_ok && !heat_ok ? ", limited by speed and heat"
                      : !speed_ok             ? ", limited by speed"
                                              : ", limited by heat";
  page->Paragraph(speed + heat + "With speed and heat the " + what + " " +
                  Suffice(speed_ok && heat_ok, "suffice", "do not suffice") +
                  limit + ".");
}

void DriveSection(const WalkDemand& w, report::Page* page) {
  const DriveDemands& dd = w.drives;
  page->Raw(
      "<h2 id='speed_heat'>The §4.1 and §4.2 verdicts with speed and heat"
      "</h2>");
  page->Paragraph(
      std::string("The thesis sizes its motors by torque alone (above). "
                  "Here the same walk, over the whole run and the worse of "
                  "the left and right drive for each figure: ") +
      (dd.measured
           ? "the run had the robot's drives (<code>drives: dc_motor</code>); "
             "the figures are its summary.json <code>drives</code> (speed "
             "at the motor, the share of steps at the voltage line and at "
             "the current limit, RMS shaft torque / rated, winding "
             "temperature)."
           : "the run had ideal drives (<code>drives: ideal</code>), which "
             "give any speed; the motor speed each would need is the logged "
             "velocity times its reduction (screws: feed / lead × gearhead; "
             "reducers: joint velocity × ratio), against its no-load speed "
             "at its supply voltage (R at 25 °C); the RMS torque is of the "
             "logged motor torque. A run with <code>drives: dc_motor</code> "
             "adds the voltage and current limits and the winding "
             "temperature."));
  std::vector<DriveDemand> screws, rolls;
  for (const DriveDemand& d : dd.motors) {
    (d.motor == "ankle_roll" || d.motor == "waist_roll" ? rolls : screws)
        .push_back(d);
  }
  const auto list = [&](const std::vector<DriveDemand>& g) {
    std::string s = "<ul>";
    for (const DriveDemand& d : g)
      s += "<li>" + report::Escape(DriveSentence(d, dd.measured)) + ".</li>";
    return s + "</ul>";
  };
  page->Heading(3, "§4.1 with speed and heat: the screw motors");
  page->Raw(list(screws));
  DriveGroupVerdict(screws, dd.measured, "screw motors", page);
  page->Heading(3, "§4.2 with speed and heat: the roll motors");
  page->Raw(list(rolls));
  DriveGroupVerdict(rolls, dd.measured, "roll motors", page);
}

}  // namespace

// throws naming --walk if `dir` is not a finished run
void CheckWalkRun(const std::string& dir) {
  if (!Exists(dir + "/log.csv") || !Exists(dir + "/summary.json")) {
    throw Error("thesis: --walk '" + dir +
                "' is not a finished run (needs log.csv and summary.json)");
  }
  // the demand is set beside the thesis's ratings (Table 2.1/2.2): a run
  // whose model_overrides changed them would mix its own and the thesis's
  const nlohmann::json sum = nlohmann::json::parse(
      std::ifstream(dir + "/summary.json"), nullptr, false);
  if (sum.is_object() && sum.contains("model_overrides"))
    throw Error("thesis: --walk '" + dir +
                "': the run's model was changed by model_overrides "
                "(summary.json lists them), so its motor ratings are not the "
                "thesis's Table 2.1/2.2 the page compares against; give a "
                "walk run without model_overrides");
}

// motor demand per motor in single support: the support leg's five leg
// motors, the swing leg's two roll motors (the four of §4.2's chain)
std::string ShortWalkHow(const ShortWalk& walk) {
  return "run here: the first " + Format(walk.duration, "%.1f") + " s of " +
         walk.scenario + " (pass --walk RUN_DIR to use a full run)";
}

WalkDemand AnalyseWalk(const std::string& dir, const std::string& how) {
  WalkDemand w;
  w.dir = dir;
  w.how = how;
  CheckWalkRun(dir);
  try {
    nlohmann::json sum;
    std::ifstream(dir + "/summary.json") >> sum;
    w.fell = sum.value("fell", false);
    w.scenario = sum.value("scenario", std::string("?"));
  } catch (const std::exception& e) {
    throw Error("thesis: '" + dir + "/summary.json': " + e.what());
  }
  const LogTable log = ReadLog(dir + "/log.csv");
  ModelPtr model = LoadModel(DefaultModelPath());
  const mjModel* m = model.get();
  struct Want {
    const char *motor, *role;
    bool linkage;
  };
  const Want want[] = {
      {"thigh", "support", true},       {"knee", "support", true},
      {"ankle_pitch", "support", true}, {"ankle_roll", "support", false},
      {"waist_roll", "support", false}, {"waist_roll", "swing", false},
      {"ankle_roll", "swing", false}};
  const auto col = [&](const std::string& c) { return log.Require(c); };
  const int ct = col("time"), cl = col("left_contact"),
            cr = col("right_contact");
  for (const Want& x : want) {
    MotorDemand md;
    md.motor = x.motor;
    md.role = x.role;
    double gear = 1;
    Rating(m, std::string("left_") + x.motor, &md.rated, &gear);
    for (size_t k = 0; k < log.rows(); ++k) {
      const double* r = log.row(k);
      const bool left = r[cl] > 0.5, right = r[cr] > 0.5;
      if (left == right) continue;  // double support or flight
      const std::string support = left ? "left" : "right";
      const std::string side = std::string(x.role) == "support"
                                   ? support
                                   : (left ? "right" : "left");
      const std::string n = side + "_" + x.motor;
      // linkage motors: logged directly; direct drives: joint torque / gear
      const double ratio =
          x.linkage ? r[col(n + "_rated_ratio")]
                    : std::fabs(r[col(n + "_tau")]) / gear / md.rated;
      md.ratio.push_back(ratio);
    }
    md.peak = md.ratio.empty()
                  ? NAN
                  : *std::max_element(md.ratio.begin(), md.ratio.end());
    md.p95 = Quantile(md.ratio, 0.95);
    md.median = Quantile(md.ratio, 0.5);
    w.motors.push_back(md);
  }
  for (size_t k = 0; k < log.rows(); ++k) {
    const double* r = log.row(k);
    if ((r[cl] > 0.5) != (r[cr] > 0.5)) ++w.single_samples;
  }
  if (log.rows() > 0) w.duration = log.row(log.rows() - 1)[ct];
  if (log.rows() > 1) {
    w.single_support_s = w.single_samples * (log.row(1)[ct] - log.row(0)[ct]);
  }
  if (w.single_samples == 0) {
    throw Error("thesis: --walk '" + dir +
                "': the run has no single support (left_contact and "
                "right_contact never differ)");
  }
  w.drives = AnalyseDrives(dir);
  return w;
}

DriveDemands AnalyseDrives(const std::string& dir) {
  CheckWalkRun(dir);
  nlohmann::json drives;
  try {
    nlohmann::json sum;
    std::ifstream(dir + "/summary.json") >> sum;
    // a run from before issue 25 has no `drives`: its drives were ideal
    drives = sum.value("drives", nlohmann::json({{"model", "ideal"}}));
  } catch (const std::exception& e) {
    throw Error("thesis: '" + dir + "/summary.json': " + e.what());
  }
  DriveDemands out;
  out.measured = drives.value("model", std::string("ideal")) == "dc_motor";
  // the model's drives, as a dc_motor run sets them up without overrides:
  // ratio, dof, no-load speed, rated torque
  ModelPtr model = LoadModel(DefaultModelPath());
  const std::vector<ActuatorDrive> ads =
      SetUpDrives(model.get(), DriveConfig{}, DefaultModelPath(),
                  std::vector<char>(model->nu, 0));
  const auto find = [&](const std::string& name) -> const ActuatorDrive& {
    for (const ActuatorDrive& a : ads) {
      if (a.name == name) return a;
    }
    throw Error("thesis: the model has no drive for actuator '" + name + "'");
  };
  LogTable log;
  if (!out.measured) log = ReadLog(dir + "/log.csv");
  for (const char* motor : kDriveMotors) {
    DriveDemand side[2];
    for (int s = 0; s < 2; ++s) {
      const std::string name = std::string(s == 0 ? "left_" : "right_") + motor;
      const ActuatorDrive& a = find(name);
      DriveDemand& d = side[s];
      if (out.measured) {
        try {
          d = FromSummary(drives.at("joints").at(name));
        } catch (const std::exception& e) {
          throw Error("thesis: '" + dir + "/summary.json': drives.joints." +
                      name + ": " + e.what());
        }
        if (std::isnan(d.supply_voltage))
          d.supply_voltage = a.drive.spec().supply_voltage;
        if (std::isnan(d.rated)) d.rated = a.rated_torque;
      } else {
        d.catalogue = a.motor;
        d.supply_voltage = a.drive.spec().supply_voltage;
        d.no_load_rpm = a.no_load_speed / kRpmToRadS;
        d.rated = a.rated_torque;
        // motor speed = drive ratio x the dof's velocity (screw: 2 pi x
        // gearhead / lead x feed; reducer: ratio x joint velocity); the
        // shaft torque: the actuator's force (linkage: logged; direct:
        // joint torque / gear)
        const int cv = log.Require("qvel_" + std::to_string(a.dof));
        const int mt = log.Find(name + "_motor_tau");
        const int jt = mt >= 0 ? -1 : log.Require(name + "_tau");
        std::vector<double> rpm;
        double sum2 = 0;
        for (size_t k = 0; k < log.rows(); ++k) {
          const double* r = log.row(k);
          rpm.push_back(std::fabs(a.ratio * r[cv]) / kRpmToRadS);
          const double tau = mt >= 0 ? r[mt] : r[jt] / a.gear;
          sum2 += tau * tau;
        }
        if (rpm.empty())
          throw Error("thesis: --walk '" + dir + "': log.csv has no rows");
        d.peak_rpm = *std::max_element(rpm.begin(), rpm.end());
        d.p95_rpm = Quantile(rpm, 0.95);
        d.rms_rated = std::sqrt(sum2 / rpm.size()) / a.rated_torque;
      }
    }
    DriveDemand d = Worse(side[0], side[1]);
    d.motor = motor;
    out.motors.push_back(d);
  }
  return out;
}

std::string DriveSentence(const DriveDemand& d, bool measured) {
  const double ratio = d.peak_rpm / d.no_load_rpm;
  std::string s = "the " + d.motor + " motor (" + d.catalogue + ") " +
                  (measured ? "reached " : "would need ") + Rpm(d.peak_rpm) +
                  " rpm (p95 " + Rpm(d.p95_rpm) + " rpm), " +
                  Format(ratio, "%.2f") + "× its " + Rpm(d.no_load_rpm) +
                  " rpm at " + Format(d.supply_voltage, "%.3g") + " V";
  if (measured) {
    s += ", at its voltage line " + Format(100 * d.voltage_fraction, "%.1f") +
         " % of the time and at its current limit " +
         Format(100 * d.current_fraction, "%.1f") + " %";
  }
  s += "; its RMS torque is " + Format(d.rms_rated, "%.2f") + "× its rated " +
       Format(d.rated, "%.3g") + " N·m";
  if (measured && !std::isnan(d.peak_winding_c)) {
    s += "; its winding peaked at " + Format(d.peak_winding_c, "%.1f") +
         " °C, " + Format(d.winding_margin_k, "%.0f") + " K below its " +
         Format(d.peak_winding_c + d.winding_margin_k, "%.0f") + " °C limit";
  }
  return s;
}

void PrepareThesisOut(const std::string& out) {
  // no gnuplot fails before any work
  CheckGnuplot("thesis");
  std::vector<std::string> dirs;
  for (size_t at = out.find('/', 1); at != std::string::npos;
       at = out.find('/', at + 1)) {
    dirs.push_back(out.substr(0, at));
  }
  dirs.push_back(out);
  dirs.push_back(out + "/thesis");
  for (const std::string& dir : dirs) {
    if (mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) {
      throw Error("thesis: --out '" + out + "': cannot create '" + dir +
                  "': " + std::strerror(errno));
    }
    struct stat st;
    if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
      throw Error("thesis: --out '" + out + "': '" + dir + "' is not a folder");
    }
  }
  // no page of an earlier run left to pass for this one
  std::remove((out + "/thesis.html").c_str());
}

void WriteThesisPage(const std::string& out, const WalkDemand& w) {
  const std::string data = out + "/thesis";

  // the figures' data, the walk
  Figures f;
  f.pitch = thesis::PitchLoads(kPitchSamples);
  f.roll = thesis::RollLoadFigures(kRollSamples);
  f.r2l[0] = thesis::Roll2LinkFigures("H");
  f.r2l[1] = thesis::Roll2LinkFigures("V");
  f.cubic = thesis::CubicFigures(f.r2l[1]);
  {
    ModelPtr m = LoadModel(DefaultModelPath());
    double rated = 0, gear = 0;
    const char* joint[4] = {"left_ankle_roll", "left_waist_roll",
                            "right_waist_roll", "right_ankle_roll"};
    for (int i = 0; i < 4; ++i) {
      Rating(m.get(), joint[i], &rated, &gear);
      f.roll_rated[i] = rated * gear;
    }
  }

  // the data files
  for (const thesis::PitchLoad& p : f.pitch) {
    p.table.WriteCsv(data + "/fig" + p.figure.substr(0, 1) + "_" +
                     p.figure.substr(2) + "_" + p.name + ".csv");
  }
  f.roll.table.WriteCsv(data + "/fig4_8_roll.csv");
  for (const thesis::Roll2LinkFigure& r : f.r2l) {
    r.table.WriteCsv(data + "/fig5_6_roll2link_" + r.convention + ".csv");
  }
  f.cubic.table.WriteCsv(data + "/fig5_3_cubic.csv");

  // the page, section by section, collecting the plots
  report::Page page("KUBIR-Sim: the thesis's figures",
                    "The thesis's figures and conclusions, reproduced");
  page.Paragraph(
      "M.-K. Kim, <i>Design and Dynamic Analysis of Biped Walking Robot with "
      "25 D.O.F</i> (2005), chapters 4 and 5, beside KUBIR-Sim. Each section "
      "names the equation, the erratum corrected (docs/ERRATA.md), and "
      "shows the printed form, the corrected one (src/analytic) and the "
      "simulation (MuJoCo), with the largest difference measured. Sections: "
      "<a href='#fig4_4'>Fig 4.4–4.6</a>, <a href='#fig4_8'>Fig 4.8–4.11</a>,"
      " <a href='#fig5_3'>Fig 5.3–5.5</a>, <a href='#fig5_6'>Fig 5.6–5.7</a>,"
      " <a href='#fig5_8'>Fig 5.8</a>, <a href='#conclusions'>the "
      "conclusions</a> and <a href='#speed_heat'>with speed and heat</a>. The "
      "plotted data are the CSV files in "
      "<code>thesis/</code>.");
  std::vector<Plot> plots;
  ConclusionSection(f, w, &page);
  DriveSection(w, &page);
  PitchSection(f, data, &plots, &page);
  RollSection(f, data, &plots, &page);
  CubicSection(f, data, &plots, &page);
  Roll2LinkSection(f, data, &plots, &page);
  report::RunGnuplot(data + "/plots.gp",
                     report::GnuplotPreamble() + "set key below\n" +
                         report::GnuplotPlots("", data, plots),
                     data + "/gnuplot.log", "thesis");
  const std::string html = out + "/thesis.html";
  page.Write(html, "Made by <code>kubir thesis</code>.", "thesis");
  std::fprintf(stderr, "kubir thesis: wrote %s (%zu plots)\n", html.c_str(),
               plots.size());
}

}  // namespace kubir::report
