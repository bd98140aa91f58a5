#include "learn/evaluate.hpp"

#include <cmath>
#include <vector>

#include "core/error.hpp"

namespace pidail {

EvalResult evaluate(const Policy& policy, Env& env, int32_t episodes, uint64_t seed) {
    if (episodes < 1) fail(ErrorKind::invalid_argument, "episodes is ", episodes, "; expected >= 1");
    check_policy_fits(policy, env);
    check_seed_range(seed, static_cast<uint64_t>(episodes), "episodes");
    std::vector<float> obs(static_cast<size_t>(env.obs_dim()));
    std::vector<float> action(static_cast<size_t>(env.action_space().size()));
    std::vector<double> returns;
    double steps = 0.0;
    for (int32_t e = 0; e < episodes; ++e) {
        env.reset(seed + static_cast<uint64_t>(e), obs.data());
        double total = 0.0;
        while (!env.episode_over()) {
            policy.act(obs.data(), action.data());
            total += env.step(action.data(), action.size(), obs.data()).reward;
            steps += 1.0;
        }
        returns.push_back(total);
    }
    EvalResult r;
    r.episodes = episodes;
    for (const double v : returns) r.mean_return += v;
    r.mean_return /= episodes;
    for (const double v : returns) r.std_return += (v - r.mean_return) * (v - r.mean_return);
    r.std_return = std::sqrt(r.std_return / episodes);
    r.stderr_return = r.std_return / std::sqrt(static_cast<double>(episodes));
    r.mean_length = steps / episodes;
    return r;
}

void check_eval_schedule(const Env& train, const Env* eval, int32_t episodes, int64_t every, uint64_t seed,
                         const std::string& field) {
    if (eval == nullptr) return;
    if (eval == &train) {
        fail(ErrorKind::invalid_argument, field,
             ".env is the training env; evaluation needs an env of its own (it resets it)");
    }
    if (episodes < 1) fail(ErrorKind::invalid_argument, field, ".episodes is ", episodes, "; expected >= 1");
    if (every < 1) fail(ErrorKind::invalid_argument, field, ".every is ", every, "; expected >= 1");
    if (eval->obs_dim() != train.obs_dim() || eval->action_space().describe() != train.action_space().describe()) {
        fail(ErrorKind::shape, field, ".env (", eval->obs_dim(), " observation values, ",
             eval->action_space().describe(), ") does not match the training env (", train.obs_dim(), ", ",
             train.action_space().describe(), ")");
    }
    check_time_limit(*eval, field + ".env");
    check_seed_range(seed, static_cast<uint64_t>(episodes), "episodes", field + ".seed");
}

}  // namespace pidail
