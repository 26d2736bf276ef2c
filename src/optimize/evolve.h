// The optimiser's loop, without pagmo in sight: pagmo2's population-based
// algorithms driven by a batch evaluator, so that each generation's
// candidates are evaluated together (one sweep). Only evolve.cc includes
// pagmo's headers (they cost some 20 s of compile per translation unit).
#ifndef KUBIR_OPTIMIZE_EVOLVE_H_
#define KUBIR_OPTIMIZE_EVOLVE_H_

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace kubir {

// an algorithm's settings (optimize file `algorithm`)
struct EvolveSpec {
  std::string algorithm;  // "pso_gen" or "gaco"
  int population = 0;     // candidates per generation
  int generations = 0;    // generations after the initial one
  unsigned seed = 0;
  std::map<std::string, double> options;          // algorithm-specific, checked
  std::vector<std::pair<double, double>> bounds;  // per decision variable
};

// The algorithms offered and each one's options (name, what it is).
struct AlgorithmInfo {
  std::string name, what;
  std::vector<std::pair<std::string, std::string>> options;
  // the smallest population it accepts
  int min_population = 1;
};
const std::vector<AlgorithmInfo>& Algorithms();
const AlgorithmInfo* FindAlgorithm(const std::string& name);

// One generation's candidates (decision vectors, in the algorithm's order)
// -> one fitness each, minimised. `generation` counts from 0 (the initial
// population).
using BatchEvaluate = std::function<std::vector<double>(
    int generation, const std::vector<std::vector<double>>& candidates)>;

// Runs the algorithm: the initial population (generation 0) and then
// `generations` more, each as one call of `evaluate`. Deterministic for a
// given seed and fitness values. Exceptions of `evaluate` pass through.
void Evolve(const EvolveSpec& spec, const BatchEvaluate& evaluate);

}  // namespace kubir

#endif  // KUBIR_OPTIMIZE_EVOLVE_H_
