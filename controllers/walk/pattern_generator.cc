#include "pattern_generator.h"

#include "params.h"

namespace kubir::walk {

const char* PhaseName(PhaseKind kind, Side stance) {
  switch (kind) {
    case PhaseKind::kStart:
      return "start";
    case PhaseKind::kDouble:
      return "double";
    case PhaseKind::kSingle:
      return stance == Side::kLeft ? "single_left" : "single_right";
    case PhaseKind::kStop:
      return "stop";
  }
  return "";
}

GeneratorParams ReadGeneratorParams(const Params& p,
                                    const std::string& generator) {
  GeneratorParams g;
  g.start_hold = p.Double("gait.start_hold", g.start_hold, 0, 10);
  g.start_time = p.Double("gait.start_time", g.start_time, 0.05, 10);
  g.stop_time = p.Double("gait.stop_time", g.stop_time, 0.05, 10);
  g.pelvis_drop = p.Double("gait.pelvis_drop", g.pelvis_drop, 0, 0.2);
  g.com_shift = p.Double("gait.com_shift", g.com_shift, 0, 1.5);
  g.swing_lift_frac =
      p.Double("gait.swing_lift_fraction", g.swing_lift_frac, 0, 0.45);
  g.ss_com_advance = p.Double("gait.ss_com_advance", g.ss_com_advance, 0, 1);
  g.ds_hermite2 = p.String("gait.com_profile", "hermite2") == "hermite2";
  if (!g.ds_hermite2 && p.String("gait.com_profile", "") != "cubic") {
    p.Fail("gait.com_profile", "expected 'hermite2' or 'cubic'");
  }
  if (generator == "preview") {
    g.preview_time = p.Double("gait.preview_time", g.preview_time, 0.01, 5);
    g.preview_q = p.Double("gait.preview_q", g.preview_q, 1e-12, 1e12);
    g.preview_r = p.Double("gait.preview_r", g.preview_r, 1e-12, 1e12);
  }
  return g;
}

}  // namespace kubir::walk
