// Scoring a policy: n seeded episodes in an environment, acting
// deterministically.
#pragma once

#include <cstdint>
#include <string>

#include "env/env.hpp"
#include "env/policy.hpp"

namespace pidail {

struct EvalResult {
    int32_t episodes = 0;
    double mean_return = 0.0;
    double std_return = 0.0;     // population standard deviation (numpy's np.std)
    double stderr_return = 0.0;  // std / sqrt(episodes)
    double mean_length = 0.0;
};

// Episode i starts from env.reset(seed + i). The policy's spaces must match
// the env's (Error(shape)); the env needs a time limit (Error(invalid_argument)).
EvalResult evaluate(const Policy& policy, Env& env, int32_t episodes, uint64_t seed);

// A learner's evaluation schedule, checked before training: `eval` (may be
// null: no evaluation, nothing checked) must be an env of its own with the
// training env's spaces and a time limit, with episodes and every >= 1 and
// the episodes' seeds in range. `field` names the eval part in messages
// ("def.eval", "def.off_policy.eval").
void check_eval_schedule(const Env& train, const Env* eval, int32_t episodes, int64_t every, uint64_t seed,
                         const std::string& field);

}  // namespace pidail
