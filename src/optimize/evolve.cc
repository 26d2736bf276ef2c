// pagmo2 (Debian libpagmo-dev 2.18) behind evolve.h. In 2.18 the algorithms
// that take a batch fitness evaluator (`set_bfe`) and solve a
// single-objective problem are pso_gen (generational particle swarm) and
// gaco (extended ant colony); cmaes, xnes, sga and de evaluate one candidate
// at a time, which cannot make a generation one sweep without relying on
// their internals. Our bfe is the sweep: a user-defined pagmo bfe whose
// call runs the generation's candidates as one batch.
#include "optimize/evolve.h"

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>
#include <stdexcept>

#include "sim/error.h"

namespace kubir {

namespace {

// the box of the design variables; a candidate is only ever evaluated in a
// batch (BatchSweep), never alone
struct DesignBox {
  std::vector<double> lo, hi;
  pagmo::vector_double fitness(const pagmo::vector_double&) const {
    throw Error(
        "kubir optimize: internal: the algorithm asked for one candidate "
        "alone (every evaluation is a generation's sweep)");
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {lo, hi};
  }
  std::string get_name() const { return "kubir design"; }
};

// the batch evaluator: one call per generation
struct BatchSweep {
  const BatchEvaluate* evaluate = nullptr;
  int* generation = nullptr;
  pagmo::vector_double operator()(const pagmo::problem& p,
                                  const pagmo::vector_double& dvs) const {
    const size_t dim = p.get_nx();
    std::vector<std::vector<double>> xs;
    for (size_t i = 0; i + dim <= dvs.size(); i += dim)
      xs.emplace_back(dvs.begin() + static_cast<std::ptrdiff_t>(i),
                      dvs.begin() + static_cast<std::ptrdiff_t>(i + dim));
    std::vector<double> f = (*evaluate)((*generation)++, xs);
    if (f.size() != xs.size())
      throw Error("kubir optimize: internal: " + std::to_string(f.size()) +
                  " fitness values for " + std::to_string(xs.size()) +
                  " candidates");
    return f;
  }
  std::string get_name() const { return "kubir sweep"; }
};

double Option(const EvolveSpec& s, const char* key, double fallback) {
  const auto it = s.options.find(key);
  return it == s.options.end() ? fallback : it->second;
}

unsigned Whole(const EvolveSpec& s, const char* key, unsigned fallback) {
  return static_cast<unsigned>(Option(s, key, fallback));
}

}  // namespace

const std::vector<AlgorithmInfo>& Algorithms() {
  // pagmo's defaults are pagmo's (pso_gen.hpp, gaco.hpp)
  static const std::vector<AlgorithmInfo> algorithms = {
      {"pso_gen",
       "particle swarm, generational (pagmo::pso_gen): continuous; integer "
       "and choice variables rounded",
       {{"omega", "inertia weight or constriction factor (default 0.7298)"},
        {"eta1", "social component (default 2.05)"},
        {"eta2", "cognitive component (default 2.05)"},
        {"max_vel", "largest velocity, share of the range (default 0.5)"},
        {"variant", "velocity update 1-6 (default 5)"},
        {"neighb_type", "swarm topology 1-4 (default 2, ring)"},
        {"neighb_param", "neighbours in topology 4 (default 4)"}},
       2},
      {"gaco",
       "extended ant colony (pagmo::gaco): continuous; integer and choice "
       "variables rounded",
       {{"ker", "solutions kept (default: the population; at most it)"},
        {"q", "convergence speed (default 1)"},
        {"oracle", "oracle parameter (default 0)"},
        {"acc", "accuracy of the standard deviations (default 0.01)"},
        {"threshold", "generation from which q is 0.01 (default 1)"},
        {"n_gen_mark", "standard deviations' convergence speed (default 7)"},
        {"focus", "focus of the search (default 0)"}},
       2},
  };
  return algorithms;
}

const AlgorithmInfo* FindAlgorithm(const std::string& name) {
  for (const AlgorithmInfo& a : Algorithms())
    if (a.name == name) return &a;
  return nullptr;
}

void Evolve(const EvolveSpec& s, const BatchEvaluate& evaluate) {
  DesignBox box;
  for (const auto& [lo, hi] : s.bounds) {
    box.lo.push_back(lo);
    box.hi.push_back(hi);
  }
  int generation = 0;
  const pagmo::problem prob{box};
  const pagmo::bfe bfe{BatchSweep{&evaluate, &generation}};
  // generation 0: the initial population, drawn from the seed, one batch
  pagmo::population pop(prob, bfe, static_cast<pagmo::pop_size_t>(s.population),
                        s.seed);
  if (s.generations <= 0) return;
  const unsigned gens = static_cast<unsigned>(s.generations);
  pagmo::algorithm algo;
  if (s.algorithm == "pso_gen") {
    pagmo::pso_gen a(gens, Option(s, "omega", 0.7298), Option(s, "eta1", 2.05),
                     Option(s, "eta2", 2.05), Option(s, "max_vel", 0.5),
                     Whole(s, "variant", 5), Whole(s, "neighb_type", 2),
                     Whole(s, "neighb_param", 4), false, s.seed);
    a.set_bfe(bfe);
    algo = pagmo::algorithm{a};
  } else if (s.algorithm == "gaco") {
    pagmo::gaco a(gens, Whole(s, "ker", static_cast<unsigned>(s.population)),
                  Option(s, "q", 1.0), Option(s, "oracle", 0.0),
                  Option(s, "acc", 0.01), Whole(s, "threshold", 1),
                  Whole(s, "n_gen_mark", 7), 100000u, 100000u,
                  Option(s, "focus", 0.0), false, s.seed);
    a.set_bfe(bfe);
    algo = pagmo::algorithm{a};
  } else {
    throw Error("kubir optimize: unknown algorithm '" + s.algorithm + "'");
  }
  try {
    pop = algo.evolve(pop);
  } catch (const Error&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw Error(std::string("kubir optimize: pagmo refused the settings: ") +
                e.what());
  }
}

}  // namespace kubir
