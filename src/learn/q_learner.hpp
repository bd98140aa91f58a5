// The machinery DQfD and SQIL share: the online and target Q networks with
// Adam, batches gathered from the replay buffer, target updates, the
// environment loop's bookkeeping (episodes, links between consecutive
// transitions), periodic greedy evaluation and progress reports.
#pragma once

#include <cstdint>
#include <vector>

#include "core/random.hpp"
#include "env/env.hpp"
#include "learn/q_network.hpp"
#include "learn/replay_buffer.hpp"
#include "learn/value_learners.hpp"
#include "nn/adam.hpp"

namespace pidail {

// The mean of the last `window` values added.
class RunningMean {
public:
    explicit RunningMean(size_t window = 1000) : window_(window) {}
    void add(double v);
    double mean() const;

private:
    size_t window_;
    size_t next_ = 0;
    std::vector<double> values_;
};

// Checks the shared options; throws Error(invalid_argument) naming `name`'s field.
void check_q_options(const QLearnerOptions& o, const char* name);
// The same, and the env's, the demonstrations' and the evaluation env's
// spaces (Error(shape)).
void check_q_learner(const Env& env, const Dataset* demos, const QLearnerOptions& o, const char* name);

class QLearner {
public:
    using Matrix = QNetwork::Matrix;

    // env may be null for learning from stored transitions alone (then
    // step_and_store must not be called).
    QLearner(Env* env, int32_t obs_dim, int32_t actions, const QLearnerOptions& o, bool dueling, double weight_decay,
             const char* stage);

    QNetwork& online() { return online_; }
    QNetwork& target() { return target_; }
    Rng& rng() { return rng_; }
    int32_t actions() const { return actions_; }

    // Columns of obs_dim values: the observations or next observations of
    // `slots` (next_of: the window's last slot's next observation).
    void gather_obs(const ReplayBuffer& b, const std::vector<int64_t>& slots, Matrix& out) const;
    void gather_next(const ReplayBuffer& b, const std::vector<int64_t>& slots, Matrix& out) const;

    // Clip, Adam step from the online network's gradients, target update
    // when due; the loss terms feed the reported running means.
    void apply_gradients(const QLossTerms& loss);
    int64_t updates() const { return updates_; }

    // Q of one observation (actions values).
    void q_values(const float* obs, float* q);

    // The environment loop's state: the current observation and the slot
    // of the last transition of the running episode.
    const float* observation() const { return obs_.data(); }
    // Steps the env with `action`, stores the transition (reward as the env
    // gives it) and starts a new episode when this one ended; returns the
    // transition's slot.
    int64_t step_and_store(int32_t action, ReplayBuffer& b);

    // Evaluates every eval_every steps (and at `last`) and reports every
    // hundredth of `total`; done counts from the stage's start.
    void after_step(int64_t done, int64_t total, int64_t env_steps, bool last);

    QTrainingResult finish();

private:
    Env* env_;
    const QLearnerOptions& o_;
    const char* stage_;
    int32_t actions_;
    QNetwork online_;
    QNetwork target_;
    Adam adam_;
    Rng rng_;
    int64_t updates_ = 0;
    std::vector<float> obs_, next_, scratch_;
    int64_t previous_ = ReplayBuffer::kNone;
    // The last 1,000 losses, for the reports and the final figures.
    RunningMean total_, td_, n_step_, margin_;
    LearningCurve curve_;
    double last_eval_ = 0.0;
};

}  // namespace pidail
