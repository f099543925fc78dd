// Deterministic parameter initialisation for the pi0.5 and correction modules.
#ifndef FORESIGHT_POLICY_PI05_INIT_H_
#define FORESIGHT_POLICY_PI05_INIT_H_

#include <torch/torch.h>

#include <cstdint>

namespace foresight::pi05 {

// Initialises every parameter of `root` by module type: Linear/Conv/Embedding weights
// N(0, std^2), biases 0, LayerNorm (1, 0), Gemma norm weight 0, adaRMS "dense" 0, any other
// directly registered parameter (e.g. learned queries) N(0, std^2). With faithful = false every
// parameter is instead drawn at random around its faithful value (norm weights +-0.1, biases and
// zero-initialised layers N(0, std^2)), so tests exercise every path. Each parameter uses its own
// generator seeded from (seed, full parameter name): the result does not depend on module order
// or on which other modules exist.
void InitModuleParameters(torch::nn::Module& root, std::uint64_t seed, double std, bool faithful);

}  // namespace foresight::pi05

#endif  // FORESIGHT_POLICY_PI05_INIT_H_
