// The pattern generators by name (`gait.generator`), above the interface
// (pattern_generator.h) and the generators (gait.h, preview_gait.h). A new
// generator is its own file plus one line in generators.cc's table; tests
// may add theirs (AddGenerator) without shipping them. No MuJoCo.
#ifndef KUBIR_CONTROLLERS_WALK_GENERATORS_H_
#define KUBIR_CONTROLLERS_WALK_GENERATORS_H_

#include <memory>
#include <string>

#include "pattern_generator.h"

namespace kubir::walk {

// makes a generator of `p`
using GeneratorMaker =
    std::unique_ptr<PatternGenerator> (*)(const GeneratorParams& p);

// a shipped generator ("cubic", "preview") or one added; null with *error
// set otherwise
std::unique_ptr<PatternGenerator> MakeGenerator(const std::string& name,
                                                const GeneratorParams& p,
                                                std::string* error);

// one more generator by name (tests: a generator that is not shipped); an
// existing name is replaced. Not thread-safe: call before any walk starts.
void AddGenerator(const std::string& name, GeneratorMaker make);

}  // namespace kubir::walk

#endif  // KUBIR_CONTROLLERS_WALK_GENERATORS_H_
