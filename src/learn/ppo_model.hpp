// PPO's actor-critic and its loss, with the backward pass written out.
// The actor and the critic are separate MLPs (SB3's MlpPolicy with pi and
// vf networks and no shared layers); the actor's outputs are a categorical
// distribution's logits (discrete actions) or a diagonal Gaussian's mean
// with a state-independent log-std (continuous). Templated on the scalar:
// float for training, double for the finite-difference gradient checks.
#pragma once

#include <cstdint>
#include <vector>

#include "core/random.hpp"
#include "env/space.hpp"
#include "nn/adam.hpp"
#include "nn/mlp.hpp"

namespace pidail {

template <class T>
class ActorCritic {
public:
    using Matrix = typename BasicMlp<T>::Matrix;
    using Vector = typename BasicMlp<T>::Vector;

    // `actions` discrete: outputs() logits; box: outputs() means and as many log-stds.
    ActorCritic(int32_t obs_dim, const Space& actions, const std::vector<int32_t>& policy_hidden,
                Activation policy_activation, const std::vector<int32_t>& value_hidden, Activation value_activation,
                double log_std_init);

    // SB3's initialisation: orthogonal weights, gain sqrt(2) in the hidden
    // layers, 0.01 for the actor's output and 1 for the value; zero biases.
    void initialise(Rng& rng);

    bool discrete() const { return discrete_; }
    int32_t outputs() const { return actor_.outputs(); }
    BasicMlp<T>& actor() { return actor_; }
    const BasicMlp<T>& actor() const { return actor_; }
    BasicMlp<T>& critic() { return critic_; }
    const BasicMlp<T>& critic() const { return critic_; }
    Vector& log_std() { return log_std_; }
    const Vector& log_std() const { return log_std_; }
    Vector& log_std_gradient() { return log_std_grad_; }

    // What ppo_loss() works in, kept so that an update allocates nothing
    // once the batch size settles.
    struct Scratch {
        Matrix d_out, d_value;
        std::vector<double> log_std, d_log_std, z, p;
    };
    Scratch& scratch() { return scratch_; }

private:
    bool discrete_;
    BasicMlp<T> actor_;
    BasicMlp<T> critic_;
    Vector log_std_;
    Vector log_std_grad_;
    Scratch scratch_;
};

// log pi(a) of one sample from the actor's outputs: logits and an index,
// or means, log-stds and an action (all dims summed).
double categorical_log_prob(const double* logits, int32_t n, int32_t action);
double gaussian_log_prob(const double* mean, const double* log_std, const double* action, int32_t dim);

struct PpoLossSettings {
    double clip_range = 0.2;
    double clip_range_vf = 0.0;  // <= 0: the value is not clipped
    double ent_coef = 0.0;
    double vf_coef = 0.5;
    bool normalize_advantage = true;
};

// The loss and its parts for one minibatch, and the diagnostics SB3 logs.
struct PpoLossTerms {
    double total = 0.0;
    double policy = 0.0;         // -mean min(A r, A clip(r, 1 - c, 1 + c))
    double value = 0.0;          // mean (R - V)^2, V clipped around the old value when asked
    double entropy = 0.0;        // -mean H: the term ent_coef weighs
    double approx_kl = 0.0;      // mean (r - 1) - log r
    double clip_fraction = 0.0;  // share of samples with |r - 1| > c
};

// A minibatch, one sample per column (observations already normalised).
template <class T>
struct PpoMinibatch {
    typename BasicMlp<T>::Matrix obs;      // obs_dim x B
    typename BasicMlp<T>::Matrix actions;  // discrete: 1 x B holding indices; box: dim x B
    std::vector<double> old_log_prob, old_values, advantages, returns;
};

// Forward through both networks, the clipped-surrogate loss
// policy + ent_coef * entropy + vf_coef * value, and the backward pass:
// the networks' gradients() and log_std_gradient() hold d(total)/d(.)
// afterwards (overwritten). Advantages are standardised inside the batch
// (mean, unbiased std + 1e-8) when asked and the batch has two or more.
template <class T>
PpoLossTerms ppo_loss(ActorCritic<T>& model, const PpoMinibatch<T>& batch, const PpoLossSettings& s);

// One gradient step after ppo_loss(): the gradients' global L2 norm over
// the actor, the critic and the log-std clipped to max_grad_norm (torch's
// clip_grad_norm_ over all of SB3's policy parameters; 0: no clipping),
// then Adam with SB3's eps 1e-5 on each (Adam is element-wise, so three
// optimisers step exactly as one would).
class PpoOptimizer {
public:
    explicit PpoOptimizer(const ActorCritic<float>& model);
    void step(ActorCritic<float>& model, double learning_rate, double max_grad_norm);

private:
    Adam actor_, critic_, log_std_;
    std::vector<float> log_std_values_, log_std_grads_;
};

}  // namespace pidail
