#include "demo/collect.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "cluster/clustering.hpp"
#include "core/error.hpp"
#include "core/random.hpp"

namespace pidail {

namespace {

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

// The indecisive demonstrator's map of the state space: which region a
// state falls in, and whether the demonstrator is unsure there.
struct Regions {
    NearestCentre map;
    std::vector<uint8_t> indecisive;
};

Regions build_regions(Env& env, const Policy& demonstrator, const NoiseOptions& noise) {
    // The clean demonstrator's own states, from episodes of their own.
    const Dataset sample = collect(env, demonstrator, NoiseOptions{}, noise.region_episodes, noise.seed, 0);
    const StridedPoints states = sample.observations();
    KMeansOptions km;
    km.k = static_cast<int32_t>(std::min<int64_t>(noise.regions, sample.size()));
    km.n_init = 1;
    km.seed = noise.seed;
    const Clustering regions = Clustering::fit_kmeans(states, km, true, "noise regions");
    Regions out{regions.nearest_centre(), std::vector<uint8_t>(static_cast<size_t>(km.k), 0)};
    // round(f R) regions, drawn without replacement by a shuffle of the seed's own stream.
    std::vector<int32_t> order(static_cast<size_t>(km.k));
    for (int32_t i = 0; i < km.k; ++i) order[static_cast<size_t>(i)] = i;
    Rng rng(noise.seed, 0x5e610);
    for (int32_t i = km.k - 1; i > 0; --i) {
        std::swap(order[static_cast<size_t>(i)], order[static_cast<size_t>(rng.below(static_cast<uint64_t>(i) + 1))]);
    }
    const auto unsure = static_cast<int32_t>(std::lround(noise.region_fraction * km.k));
    for (int32_t i = 0; i < unsure; ++i) out.indecisive[static_cast<size_t>(order[static_cast<size_t>(i)])] = 1;
    return out;
}

}  // namespace

void check_noise(const NoiseOptions& noise, const Space& a, const char* name) {
    auto in_unit = [&](const char* field, double v) {
        if (!(v >= 0.0 && v <= 1.0))
            fail(ErrorKind::invalid_argument, name, ".", field, " is ", v, "; expected 0 .. 1");
    };
    if (noise.kind == NoiseKind::none) return;
    if (noise.kind == NoiseKind::gaussian) {
        if (a.kind != SpaceKind::box) {
            fail(ErrorKind::invalid_argument, name,
                 ".kind is Gaussian noise, which needs continuous actions; the env's are ", a.describe());
        }
        if (!(noise.sigma > 0.0 && std::isfinite(noise.sigma))) {
            fail(ErrorKind::invalid_argument, name, ".sigma is ", noise.sigma, "; expected > 0");
        }
        if (!(noise.deviation_norm >= 0.0 && std::isfinite(noise.deviation_norm))) {
            fail(ErrorKind::invalid_argument, name, ".deviation_norm is ", noise.deviation_norm,
                 "; expected >= 0 (0: sigma * sqrt(dim))");
        }
        return;
    }
    in_unit("epsilon", noise.epsilon);
    if (a.kind == SpaceKind::box) {
        for (int32_t j = 0; j < a.dim; ++j) {
            if (!std::isfinite(a.low[static_cast<size_t>(j)]) || !std::isfinite(a.high[static_cast<size_t>(j)])) {
                fail(ErrorKind::invalid_argument, "random actions need a bounded action space; dimension ", j,
                     " is unbounded");
            }
        }
    }
    if (noise.kind == NoiseKind::indecisive) {
        if (noise.regions < 1 || noise.regions > (1 << 16)) {
            fail(ErrorKind::invalid_argument, name, ".regions is ", noise.regions, "; expected 1 .. 65536");
        }
        in_unit("region_fraction", noise.region_fraction);
        if (noise.region_episodes < 1 || noise.region_episodes > 100000) {
            fail(ErrorKind::invalid_argument, name, ".region_episodes is ", noise.region_episodes,
                 "; expected 1 .. 100000");
        }
        check_seed_range(noise.seed, static_cast<uint64_t>(noise.region_episodes), "region episodes",
                         std::string(name) + ".seed");
    }
}

Dataset collect(Env& env, const Policy& demonstrator, const NoiseOptions& noise, int32_t episodes, uint64_t seed,
                int32_t demonstrator_id, const Progress& progress, const char* noise_name) {
    if (episodes < 0) fail(ErrorKind::invalid_argument, "episodes is ", episodes, "; expected >= 0");
    if (demonstrator_id < 0)
        fail(ErrorKind::invalid_argument, "demonstrator_id is ", demonstrator_id, "; expected >= 0");
    check_policy_fits(demonstrator, env);
    check_noise(noise, env.action_space(), noise_name);
    check_seed_range(seed, static_cast<uint64_t>(episodes), "episodes");
    const Space& space = env.action_space();
    const bool discrete = space.kind == SpaceKind::discrete;
    const auto dim = static_cast<size_t>(env.obs_dim());
    const auto action_size = static_cast<size_t>(space.size());
    Regions regions;
    if (noise.kind == NoiseKind::indecisive) regions = build_regions(env, demonstrator, noise);
    const double deviation_norm =
        noise.deviation_norm > 0.0 ? noise.deviation_norm : noise.sigma * std::sqrt(static_cast<double>(action_size));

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
            bool off = false;
            switch (noise.kind) {
                case NoiseKind::none: break;
                case NoiseKind::epsilon:
                    if (rng.uniform01() < noise.epsilon) random_action(space, rng, taken.data());
                    off = taken != clean;
                    break;
                case NoiseKind::indecisive:
                    if (regions.indecisive[static_cast<size_t>(regions.map.label_of(now))] != 0 &&
                        rng.uniform01() < noise.epsilon) {
                        random_action(space, rng, taken.data());
                    }
                    off = taken != clean;
                    break;
                case NoiseKind::gaussian: {
                    double norm2 = 0.0;
                    for (size_t j = 0; j < action_size; ++j) {
                        const double v = static_cast<double>(clean[j]) + noise.sigma * standard_normal(rng);
                        taken[j] = static_cast<float>(
                            std::clamp(v, static_cast<double>(space.low[j]), static_cast<double>(space.high[j])));
                        const double diff = static_cast<double>(taken[j]) - static_cast<double>(clean[j]);
                        norm2 += diff * diff;
                    }
                    off = std::sqrt(norm2) > deviation_norm;
                    break;
                }
            }
            deviated.push_back(off ? 1 : 0);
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
        progress.report(ProgressReport{"collect", e + 1, episodes, 0, nullptr, nullptr, nullptr}, "collecting");
    }
    return out;
}

}  // namespace pidail
