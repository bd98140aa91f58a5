#include "demo/collect.hpp"

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "core/random.hpp"

namespace pidail {

namespace {

void check_compatible(const Env& env, const Policy& p, const NoiseOptions& noise) {
    check_policy_fits(p, env);
    const Space& a = env.action_space();
    if (noise.kind == NoiseKind::epsilon) {
        if (!(noise.epsilon >= 0.0 && noise.epsilon <= 1.0)) {
            fail(ErrorKind::invalid_argument, "noise epsilon is ", noise.epsilon, "; expected 0 .. 1");
        }
        if (a.kind == SpaceKind::box) {
            for (int32_t j = 0; j < a.dim; ++j) {
                if (!std::isfinite(a.low[static_cast<size_t>(j)]) || !std::isfinite(a.high[static_cast<size_t>(j)])) {
                    fail(ErrorKind::invalid_argument, "epsilon-random noise needs a bounded action space; dimension ",
                         j, " is unbounded");
                }
            }
        }
    }
}

// A uniformly random action of the space.
void random_action(const Space& s, Rng& rng, float* out) {
    if (s.kind == SpaceKind::discrete) {
        out[0] = static_cast<float>(rng.below(static_cast<uint64_t>(s.n)));
        return;
    }
    for (int32_t j = 0; j < s.dim; ++j) {
        const auto lo = static_cast<double>(s.low[static_cast<size_t>(j)]);
        const auto hi = static_cast<double>(s.high[static_cast<size_t>(j)]);
        out[j] = static_cast<float>(lo + (hi - lo) * rng.uniform01());
    }
}

}  // namespace

Dataset collect(Env& env, const Policy& demonstrator, const NoiseOptions& noise, int32_t episodes, uint64_t seed,
                int32_t demonstrator_id, const Progress& progress) {
    if (episodes < 0) fail(ErrorKind::invalid_argument, "episodes is ", episodes, "; expected >= 0");
    if (demonstrator_id < 0)
        fail(ErrorKind::invalid_argument, "demonstrator_id is ", demonstrator_id, "; expected >= 0");
    check_compatible(env, demonstrator, noise);
    check_seed_range(seed, static_cast<uint64_t>(episodes), "episodes");
    const Space& space = env.action_space();
    const bool discrete = space.kind == SpaceKind::discrete;
    const auto dim = static_cast<size_t>(env.obs_dim());
    const auto action_size = static_cast<size_t>(space.size());

    DatasetShape shape;
    shape.obs_dim = env.obs_dim();
    shape.kind = discrete ? ActionKind::discrete : ActionKind::continuous;
    shape.action_dim = discrete ? 1 : space.dim;
    shape.action_count = discrete ? space.n : 0;
    Dataset out(shape);

    std::vector<float> obs;
    std::vector<int32_t> discrete_actions;
    std::vector<float> continuous_actions;
    std::vector<float> rewards;
    std::vector<uint8_t> deviated;
    std::vector<float> clean(action_size);
    std::vector<float> taken(action_size);
    for (int32_t e = 0; e < episodes; ++e) {
        Rng rng(noise.seed, static_cast<uint64_t>(e));
        obs.assign(dim, 0.0f);
        discrete_actions.clear();
        continuous_actions.clear();
        rewards.clear();
        deviated.clear();
        env.reset(seed + static_cast<uint64_t>(e), obs.data());
        StepResult r;
        while (!env.episode_over()) {
            const float* now = obs.data() + obs.size() - dim;
            demonstrator.act(now, clean.data());
            taken = clean;
            if (noise.kind == NoiseKind::epsilon && rng.uniform01() < noise.epsilon) {
                random_action(space, rng, taken.data());
            }
            deviated.push_back(taken != clean ? 1 : 0);
            if (discrete) {
                discrete_actions.push_back(static_cast<int32_t>(taken[0]));
            } else {
                continuous_actions.insert(continuous_actions.end(), taken.begin(), taken.end());
            }
            obs.resize(obs.size() + dim);
            r = env.step(taken.data(), action_size, obs.data() + obs.size() - dim);
            rewards.push_back(static_cast<float>(r.reward));
        }
        EpisodeInput in;
        in.steps = static_cast<int64_t>(rewards.size());
        in.obs = obs.data();
        in.discrete_actions = discrete ? discrete_actions.data() : nullptr;
        in.continuous_actions = discrete ? nullptr : continuous_actions.data();
        in.rewards = rewards.data();
        in.terminated = r.terminated;
        in.demonstrator = demonstrator_id;
        in.deviated = deviated.data();
        out.add_episode(in);
        progress.report(ProgressReport{"collect", e + 1, episodes, 0, nullptr, nullptr}, "collecting");
    }
    return out;
}

}  // namespace pidail
