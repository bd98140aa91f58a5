#include "env/policy.hpp"

#include <vector>

#include "core/error.hpp"
#include "env/env.hpp"

namespace pidail {

int32_t Policy::act_discrete(const float* obs) const {
    float index = 0.0f;
    act(obs, &index);
    return static_cast<int32_t>(index);
}

void Policy::act_batch(const float* obs, int64_t rows, float* actions) const {
    const int64_t in = obs_dim_;
    const int64_t out = action_.size();
    for (int64_t i = 0; i < rows; ++i) act(obs + i * in, actions + i * out);
}

void check_policy_fits(const Policy& p, const Env& env) {
    const Space& a = env.action_space();
    const Space& b = p.action_space();
    if (p.obs_dim() != env.obs_dim()) {
        fail(ErrorKind::shape, "the policy takes observations of ", p.obs_dim(), " values but the environment's have ",
             env.obs_dim());
    }
    if (a.kind != b.kind || a.size() != b.size() || (a.kind == SpaceKind::discrete && a.n != b.n)) {
        fail(ErrorKind::shape, "the policy acts in ", b.describe(), " but the environment's actions are ",
             a.describe());
    }
    check_time_limit(env, "the environment");
}

void check_time_limit(const Env& env, const std::string& what) {
    if (env.max_episode_steps() <= 0) {
        fail(ErrorKind::invalid_argument, what, " has no time limit (max_episode_steps 0), so an episode ",
             "might never end; give it one");
    }
}

}  // namespace pidail
