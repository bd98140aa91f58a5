// PPO in stages, for callers that need to act between them: collect() one
// rollout with the current policy, optionally relabel() its rewards (GAIL
// replaces the env's reward by its discriminator's, computed from the
// rollout's raw observations, actions, next observations and episode ends,
// and updates the discriminator on the same rollout), then update() the
// policy from it. train_ppo() is this loop until the budget is spent.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/random.hpp"
#include "env/env.hpp"
#include "env/vector_env.hpp"
#include "learn/mlp_policy.hpp"
#include "learn/ppo.hpp"
#include "learn/ppo_model.hpp"
#include "learn/ppo_rollout.hpp"
#include "learn/running_norm.hpp"

namespace pidail {

// Fills rewards (one per slot of the rollout; invalid slots are ignored)
// from the rollout's transitions: raw_obs, actions, raw_next_obs and
// terminated / truncated.
using RewardFunction = std::function<void(const Rollout& rollout, std::vector<double>& rewards)>;

class PpoTrainer {
public:
    // Checks the options (as train_ppo) and resets the env from options.seed
    // (a vector env's copy i from seed + i). The env must outlive the trainer.
    PpoTrainer(Env& env, const PpoOptions& options, const char* name = "options");
    PpoTrainer(VectorEnv& vec, const PpoOptions& options, const char* name = "options");

    // Whether the steps taken reach options.total_steps.
    bool finished() const { return steps_ >= o_.total_steps; }
    int64_t env_steps() const { return steps_; }

    // One rollout of n_steps per copy. Error(state) when the last one has
    // not been used by update().
    void collect();
    // The last rollout; its `rewards` may be changed before update().
    Rollout& rollout() { return rollout_; }
    // rollout().rewards from `reward` (which is handed them to fill).
    void relabel(const RewardFunction& reward);
    // Reward normalisation (when asked), GAE, n_epochs of minibatch steps,
    // then the evaluation when due and a progress report. Error(state)
    // without a fresh rollout; Error(numeric) if the loss is not finite.
    void update();

    // The deterministic policy now (argmax or the Gaussian's mean), with the
    // observation normalisation's current mean and std.
    std::unique_ptr<MlpPolicy> policy() const;
    ActorCritic<float>& model() { return model_; }
    const PpoLossTerms& last_loss() const { return last_loss_; }
    // The evaluations so far, and whether the last update() ended with one
    // (its mean return is then curve().mean_returns.back()).
    const LearningCurve& curve() const { return curve_; }
    bool evaluated_now() const { return evaluated_now_; }
    // The policy that evaluation scored, while evaluated_now(); else null.
    std::shared_ptr<const MlpPolicy> evaluated_policy() const { return evaluated_now_ ? evaluated_ : nullptr; }
    // Mean env return of the last 100 finished training episodes; NaN before one ends.
    double train_return() const;
    PpoResult finish();

private:
    PpoTrainer(Env* env, VectorEnv* vec, const PpoOptions& options);
    void normalise(const float* raw, float* out) const;
    void sample(const float* out, float* action, float* env_action, double* log_prob);
    void step_env();
    void after_step(int32_t t);
    void minibatch(const std::vector<int64_t>& order, size_t begin, size_t end);
    void evaluate_and_report(int64_t previous_steps);

    Env* env_;
    VectorEnv* vec_;
    const Env& shape_;  // the env, or the vector env's first copy
    PpoOptions o_;
    int32_t copies_;
    int32_t obs_dim_;
    int32_t action_size_;
    ActorCritic<float> model_;
    Rng rng_;
    PpoOptimizer optimizer_;
    ObservationNormalizer obs_norm_;
    RewardNormalizer reward_norm_;
    Rollout rollout_;
    bool fresh_ = false;
    int64_t steps_ = 0;
    int64_t updates_ = 0;
    // Per copy: the observation to act on, the step's outputs, whether the
    // copy resets itself on the next vector step, the episode's return so far.
    std::vector<float> obs_, next_, env_actions_, norm_obs_;
    std::vector<double> step_rewards_, episode_returns_;
    std::vector<uint8_t> terminated_, truncated_, resetting_;
    std::vector<double> finished_returns_;  // the last 100 episodes'
    size_t next_finished_ = 0;
    // Scratch.
    Eigen::MatrixXf x_;
    PpoMinibatch<float> batch_;
    std::vector<double> rewards_, sample_scratch_;
    std::vector<uint8_t> ended_;
    PpoLossTerms last_loss_;
    LearningCurve curve_;
    double last_eval_ = 0.0;
    bool evaluated_now_ = false;
    std::shared_ptr<const MlpPolicy> evaluated_;
};

}  // namespace pidail
