// Soft Actor-Critic (Haarnoja et al. 2018, with the learned temperature of
// "SAC: Algorithms and Applications") for box actions, as stable-baselines3
// runs it: uniformly random actions for the first learning_starts steps,
// then the policy's samples; every train_every environment steps,
// gradient_steps updates on batches from the replay; truncated episodes
// bootstrap, terminated ones do not. Trains on one environment (built-in or
// a host's) or on every copy of a vector env, and hands back the
// deterministic policy tanh(mean) on the action bounds.
#pragma once

#include <cstdint>
#include <memory>

#include "env/env.hpp"
#include "env/vector_env.hpp"
#include "learn/mlp_policy.hpp"
#include "learn/sac/continuous_replay.hpp"
#include "learn/sac/sac_agent.hpp"
#include "learn/sac/sac_batch.hpp"
#include "learn/sac/sac_options.hpp"
#include "learn/training_monitor.hpp"

namespace pidail {

struct SacResult {
    std::unique_ptr<MlpPolicy> policy;
    LearningCurve curve;
    // Means over the last 1,000 gradient steps (alpha: the last one's).
    SacLossTerms final_loss;
    int64_t updates = 0;
};

// Error(invalid_argument) naming `name`'s field for a bad option; Error(shape)
// for actions that are not a box, Error(invalid_argument) for a box with
// infinite bounds (the squash needs finite ones); Error(numeric) if a loss
// diverges; Error(cancelled) from the progress callback.
SacResult train_sac(Env& env, const SacOptions& options, const char* name = "options");
// The same acting in every copy of a vector env each step: total_steps,
// learning_starts and train_every count stored transitions of all copies;
// copy i's first reset has the seed seed + i; buffer_size must exceed the
// copy count.
SacResult train_sac(VectorEnv& vec, const SacOptions& options, const char* name = "options");

// What the two above run, for learners that are SAC with batches of their
// own (continuous SQIL): exactly one of env and vec; the agent's
// transitions go to `agent` (of the env's dimensions), and every batch comes
// from `batches`, which training waits for (BatchSource::ready). Checks the
// options and the env as train_sac does. `stage` names the progress stage.
SacResult train_sac_with(Env* env, VectorEnv* vec, const SacOptions& options, ContinuousReplay& agent,
                         BatchSource& batches, const char* stage, const char* name);

// The agent's replay for `copies` env copies: no larger than the run can
// fill (SB3 allocates all 10^6 slots up front; a 20,000-step run needs
// 20,000 and a few).
int64_t sac_replay_capacity(const SacOptions& options, int32_t copies);

// The target entropy `options` ask for with `action_dim` actions.
double sac_target_entropy(const SacOptions& options, int32_t action_dim);

}  // namespace pidail
