#include "pattern_generator.h"

#include "gait.h"
#include "preview_gait.h"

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

std::unique_ptr<PatternGenerator> MakeGenerator(const std::string& name,
                                                const GeneratorParams& p,
                                                std::string* error) {
  if (name == "cubic") return std::make_unique<CubicGait>(p);
  if (name == "preview") return std::make_unique<PreviewGait>(p);
  *error = "expected 'cubic' or 'preview', got '" + name + "'";
  return nullptr;
}

}  // namespace kubir::walk
