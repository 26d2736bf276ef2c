#include "generators.h"

#include <utility>
#include <vector>

#include "gait.h"
#include "preview_gait.h"

namespace kubir::walk {

namespace {

template <class G>
std::unique_ptr<PatternGenerator> Make(const GeneratorParams& p) {
  return std::make_unique<G>(p);
}

std::vector<std::pair<std::string, GeneratorMaker>>& Table() {
  // the shipped generators: one line each
  static std::vector<std::pair<std::string, GeneratorMaker>> table = {
      {"cubic", Make<CubicGait>},
      {"preview", Make<PreviewGait>},
  };
  return table;
}

}  // namespace

std::unique_ptr<PatternGenerator> MakeGenerator(const std::string& name,
                                                const GeneratorParams& p,
                                                std::string* error) {
  std::string names;
  for (const auto& [known, make] : Table()) {
    if (known == name) return make(p);
    names += (names.empty() ? "'" : "' or '") + known;
  }
  *error = "expected " + names + "', got '" + name + "'";
  return nullptr;
}

void AddGenerator(const std::string& name, GeneratorMaker make) {
  for (auto& entry : Table()) {
    if (entry.first == name) {
      entry.second = make;
      return;
    }
  }
  Table().emplace_back(name, make);
}

}  // namespace kubir::walk
