// stand: PD hold of a keyframe (default `stand`) on every actuator; linkage
// joints hold the keyframe's screw length. Parameters: `keyframe` and the
// gains of pd_hold.h.
#include "controller.h"
#include "pd_hold.h"

namespace {

class Stand : public kubir::Controller {
 public:
  void Reset(const kubir::ControllerSetup& s) override {
    const std::string key = s.params->String("keyframe", "stand");
    hold_.Reset(s.m, *s.params, key);
  }
  void Step(const mjModel*, mjData* d, const kubir::StepContext&) override {
    hold_.Step(d);
  }

 private:
  kubir::ctl::PdHold hold_;
};

}  // namespace

KUBIR_REGISTER_CONTROLLER(Stand)
