#include "learn/sac/sqil_sac.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "learn/demo_checks.hpp"

namespace pidail {

namespace {

SacResult run(Env* env, VectorEnv* vec, const Dataset& demos, const SqilSacOptions& o, const char* name) {
    check_sqil_sac_options(o, name);
    const Env& first = env != nullptr ? *env : vec->env(0);
    // Before the demonstrations: their mismatch with a discrete env says less.
    if (first.action_space().kind != SpaceKind::box) {
        fail(ErrorKind::shape, "the env's actions are ", first.action_space().describe(),
             "; SQIL with SAC needs box actions (pidail_sqil_train learns discrete ones)");
    }
    const ContinuousReplay from_demos = sqil_demo_replay(first, demos);
    ContinuousReplay agent(first.obs_dim(), first.action_space().dim,
                           sac_replay_capacity(o, vec != nullptr ? vec->size() : 1));
    SqilBatches batches(from_demos, agent, o.demo_fraction);
    // SAC's own options sit in the def's `sac` part.
    const std::string sac_name = std::string(name) + ".sac";
    return train_sac_with(env, vec, o, agent, batches, "sqil_sac", sac_name.c_str());
}

}  // namespace

ContinuousReplay sqil_demo_replay(const Env& env, const Dataset& demos) {
    check_demos_fit(env, demos, "SQIL");
    const DatasetShape& s = demos.shape();
    const Space& a = env.action_space();
    const DatasetColumns& c = demos.columns();
    const auto d = static_cast<size_t>(s.obs_dim);
    const auto na = static_cast<size_t>(a.dim);
    ContinuousReplay replay(s.obs_dim, a.dim, demos.size());
    std::vector<float> unit(na);
    for (int64_t i = 0; i < demos.size(); ++i) {
        const auto k = static_cast<size_t>(i);
        for (size_t j = 0; j < na; ++j) {
            const double v = c.continuous_actions[k * na + j];
            const double low = a.low[j];
            const double high = a.high[j];
            // A box of zero width holds one action, the squash's centre.
            unit[j] = high > low ? static_cast<float>(2.0 * (v - low) / (high - low) - 1.0) : 0.0f;
        }
        replay.add(&c.obs[k * d], unit.data(), 1.0f, &c.next_obs[k * d], c.terminated[k] != 0);
    }
    return replay;
}

void SqilBatches::sample(Rng& rng, int32_t size, SacBatch& out) {
    resize_batch(agent_, size, out);
    const auto wanted = static_cast<int32_t>(std::lround(fraction_ * size));
    const int32_t from_demos = std::clamp(wanted, 1, size - 1);
    const auto n_demos = static_cast<uint64_t>(demos_.size());
    const auto n_agent = static_cast<uint64_t>(agent_.size());
    for (int32_t j = 0; j < size; ++j) {
        if (j < from_demos) {
            demos_.gather(static_cast<int64_t>(rng.below(n_demos)), j, out);
        } else {
            agent_.gather(static_cast<int64_t>(rng.below(n_agent)), j, out);
            out.rewards(j) = 0.0f;
        }
    }
}

void check_sqil_sac_options(const SqilSacOptions& o, const char* name) {
    if (!(o.demo_fraction > 0.0 && o.demo_fraction < 1.0)) {
        fail(ErrorKind::invalid_argument, name, ".demo_fraction is ", o.demo_fraction,
             "; expected strictly between 0 and 1 (imitation's SQIL: 0.5)");
    }
}

SacResult train_sqil_sac(Env& env, const Dataset& demos, const SqilSacOptions& options, const char* name) {
    return run(&env, nullptr, demos, options, name);
}

SacResult train_sqil_sac(VectorEnv& vec, const Dataset& demos, const SqilSacOptions& options, const char* name) {
    return run(nullptr, &vec, demos, options, name);
}

}  // namespace pidail
