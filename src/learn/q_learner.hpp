// The machinery DQfD and SQIL share: the online and target Q networks with
// Adam, batches gathered from the replay buffer, target updates, and on top
// of the off-policy learners' shared acting (interaction.hpp) and reporting
// (training_monitor.hpp) the links between consecutive transitions.
#pragma once

#include <cstdint>
#include <vector>

#include "core/random.hpp"
#include "env/env.hpp"
#include "env/vector_env.hpp"
#include "learn/interaction.hpp"
#include "learn/q_network.hpp"
#include "learn/replay_buffer.hpp"
#include "learn/training_monitor.hpp"
#include "learn/value_learners.hpp"
#include "nn/adam.hpp"

namespace pidail {

// The shared options (check_off_policy_options), and the env's, the demonstrations' and the evaluation env's
// spaces (Error(shape)).
void check_q_learner(const Env& env, const Dataset* demos, const QLearnerOptions& o, const char* name);
// For a vector env: its first copy's spaces (all copies share them), and a
// buffer larger than the copy count.
void check_q_learner(const VectorEnv& vec, const Dataset* demos, const QLearnerOptions& o, const char* name);

class QLearner {
public:
    using Matrix = QNetwork::Matrix;

    // Acts in `env` or in every copy of `vec` (one of them, or neither for
    // learning from stored transitions alone: then act_and_store must not
    // be called).
    QLearner(Env* env, VectorEnv* vec, int32_t obs_dim, int32_t actions, const QLearnerOptions& o, bool dueling,
             double weight_decay, const char* stage);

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

    // One step of every copy (one env: one copy): each copy's action from
    // `choose` (its observation in, the action out), then its transition
    // stored, except for a vector env's copy that was resetting itself
    // (Gymnasium's next-step autoreset: that step is no transition). The
    // slots written go to `slots`, in copy order.
    template <class Choose>
    void act_and_store(const Choose& choose, ReplayBuffer& b, std::vector<int64_t>& slots) {
        for (int32_t i = 0; i < interaction_->copies(); ++i) {
            interaction_->action(i)[0] = static_cast<float>(choose(interaction_->obs(i)));
        }
        slots.clear();
        interaction_->step([&](const Transition& t) {
            const auto k = static_cast<size_t>(t.copy);
            const int64_t slot = b.add(t.obs, static_cast<int32_t>(t.action[0]), static_cast<float>(t.reward),
                                       t.next_obs, t.terminated, previous_[k]);
            slots.push_back(slot);
            previous_[k] = t.terminated || t.truncated ? ReplayBuffer::kNone : slot;
        });
    }

    // Evaluates every eval_every steps (and at `last`) and reports every
    // hundredth of `total`; done counts from the stage's start.
    void after_step(int64_t done, int64_t total, int64_t env_steps, bool last);

    QTrainingResult finish();

private:
    const QLearnerOptions& o_;
    int32_t actions_;
    QNetwork online_;
    QNetwork target_;
    Adam adam_;
    Rng rng_;
    int64_t updates_ = 0;
    // Acting: absent when learning from stored transitions alone.
    std::unique_ptr<Interaction> interaction_;
    // Per copy: the slot of its episode's last stored transition.
    std::vector<int64_t> previous_;
    std::vector<float> scratch_;
    // The last 1,000 losses, for the reports and the final figures.
    RunningMean total_, td_, n_step_, margin_;
    TrainingMonitor monitor_;
    const char* stage_;  // names the learner in a divergence's message
};

}  // namespace pidail
