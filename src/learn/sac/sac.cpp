#include "learn/sac/sac.hpp"

#include <algorithm>
#include <cmath>

#include "core/denormals.hpp"
#include "core/error.hpp"
#include "learn/interaction.hpp"
#include "learn/off_policy.hpp"

namespace pidail {

namespace {

void check_sac_env(const Env& env, const SacOptions& o, const char* name) {
    check_off_policy_options(o, name);
    check_sac_options(o, name);
    const Space& a = env.action_space();
    if (a.kind != SpaceKind::box) {
        fail(ErrorKind::shape, "the env's actions are ", a.describe(), "; SAC needs box actions");
    }
    for (int32_t i = 0; i < a.dim; ++i) {
        const float low = a.low[static_cast<size_t>(i)];
        const float high = a.high[static_cast<size_t>(i)];
        if (!std::isfinite(low) || !std::isfinite(high) || !std::isfinite(high - low)) {
            fail(ErrorKind::invalid_argument, "the env's action bounds [", i, "] are [", low, ", ", high,
                 "]; SAC squashes its actions into bounds whose width (high - low) is a finite float");
        }
    }
    check_eval_env(env, o, name);
}

class SacRun {
public:
    SacRun(Env* env, VectorEnv* vec, const SacOptions& o, ContinuousReplay& replay, BatchSource& batches,
           const char* stage)
        : o_(o),
          space_((env != nullptr ? *env : vec->env(0)).action_space()),
          dim_(space_.dim),
          rng_(o.seed, 11),
          agent_(replay.obs_dim(), dim_, o, sac_target_entropy(o, dim_), rng_),
          interaction_(env, vec, o.seed),
          replay_(replay),
          batches_(batches),
          monitor_(o, stage, {"loss", "actor_loss", "ent_coef"}),
          unit_(static_cast<size_t>(interaction_.copies()) * static_cast<size_t>(dim_)) {}

    SacResult run() {
        int64_t t = 0;  // transitions stored, the environment steps counted
        while (t < o_.total_steps) {
            act(t < o_.learning_starts);
            int64_t fresh = 0;
            interaction_.step([&](const Transition& s) {
                const float* unit = &unit_[static_cast<size_t>(s.copy) * static_cast<size_t>(dim_)];
                replay_.add(s.obs, unit, static_cast<float>(s.reward), s.next_obs, s.terminated);
                ++fresh;
            });
            for (int64_t i = 0; i < fresh && t < o_.total_steps; ++i) {
                ++t;
                if (t > o_.learning_starts && t % o_.train_every == 0 && batches_.ready(o_.batch_size)) {
                    for (int32_t g = 0; g < o_.gradient_steps; ++g) train_once();
                }
                monitor_.after_step(
                    t, o_.total_steps, t, t == o_.total_steps, [&] { return agent_.to_policy(space_); },
                    [&](double* m) {
                        m[0] = critic_.mean();
                        m[1] = actor_.mean();
                        m[2] = agent_.alpha();
                    });
            }
        }
        SacResult r;
        r.policy = agent_.to_policy(space_);
        r.curve = monitor_.curve();
        r.final_loss = SacLossTerms{critic_.mean(), actor_.mean(), temperature_.mean(), agent_.alpha()};
        r.updates = agent_.updates();
        return r;
    }

private:
    // Each copy's action: uniform over the box while warming up (SB3 samples
    // the action space), else a sample of the policy; kept in [-1, 1] for
    // the replay and mapped onto the bounds for the env.
    void act(bool warm_up) {
        for (int32_t c = 0; c < interaction_.copies(); ++c) {
            float* unit = &unit_[static_cast<size_t>(c) * static_cast<size_t>(dim_)];
            if (warm_up) {
                for (int32_t i = 0; i < dim_; ++i) unit[i] = static_cast<float>(2.0 * rng_.uniform01() - 1.0);
            } else {
                agent_.explore(interaction_.obs(c), rng_, unit);
            }
            scale_to_bounds(space_, unit, interaction_.action(c));
        }
    }

    void train_once() {
        batches_.sample(rng_, o_.batch_size, batch_);
        const SacLossTerms terms = agent_.update(batch_, rng_);
        critic_.add(terms.critic);
        actor_.add(terms.actor);
        temperature_.add(terms.temperature);
    }

    const SacOptions& o_;
    Space space_;
    int32_t dim_;
    Rng rng_;
    SacAgent agent_;
    Interaction interaction_;
    ContinuousReplay& replay_;
    BatchSource& batches_;
    TrainingMonitor monitor_;
    std::vector<float> unit_;  // per copy: the action in [-1, 1]
    SacBatch batch_;
    // The last 1,000 updates' losses, for the reports and the final figures.
    RunningMean critic_, actor_, temperature_;
};

}  // namespace

int64_t sac_replay_capacity(const SacOptions& o, int32_t copies) {
    return std::max<int64_t>(1, std::min(o.buffer_size, o.total_steps + copies));
}

double sac_target_entropy(const SacOptions& options, int32_t action_dim) {
    return options.auto_target_entropy ? -static_cast<double>(action_dim) : options.target_entropy;
}

SacResult train_sac_with(Env* env, VectorEnv* vec, const SacOptions& options, ContinuousReplay& agent,
                         BatchSource& batches, const char* stage, const char* name) {
    if ((env == nullptr) == (vec == nullptr)) fail(ErrorKind::internal, "train_sac_with: one env or one vector env");
    const Env& first = env != nullptr ? *env : vec->env(0);
    check_sac_env(first, options, name);
    if (vec != nullptr) check_vector_env(*vec, options, name);
    if (agent.obs_dim() != first.obs_dim() || agent.action_dim() != first.action_space().dim) {
        fail(ErrorKind::internal, "train_sac_with: a replay of ", agent.obs_dim(), " + ", agent.action_dim(),
             " values for an env of ", first.obs_dim(), " + ", first.action_space().dim);
    }
    const FlushDenormals fast_tiny_values;
    SacRun run(env, vec, options, agent, batches, stage);
    return run.run();
}

SacResult train_sac(Env& env, const SacOptions& options, const char* name) {
    check_sac_env(env, options, name);
    ContinuousReplay replay(env.obs_dim(), env.action_space().dim, sac_replay_capacity(options, 1));
    UniformReplaySource batches(replay);
    return train_sac_with(&env, nullptr, options, replay, batches, "sac", name);
}

SacResult train_sac(VectorEnv& vec, const SacOptions& options, const char* name) {
    const Env& first = vec.env(0);
    check_sac_env(first, options, name);
    check_vector_env(vec, options, name);
    ContinuousReplay replay(first.obs_dim(), first.action_space().dim, sac_replay_capacity(options, vec.size()));
    UniformReplaySource batches(replay);
    return train_sac_with(nullptr, &vec, options, replay, batches, "sac", name);
}

}  // namespace pidail
