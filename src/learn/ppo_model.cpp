#include "learn/ppo_model.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace pidail {

namespace {

constexpr double kHalfLog2Pi = 0.91893853320467274178;  // log(2 pi) / 2

std::vector<int32_t> layer_sizes(int32_t in, const std::vector<int32_t>& hidden, int32_t out) {
    std::vector<int32_t> sizes{in};
    sizes.insert(sizes.end(), hidden.begin(), hidden.end());
    sizes.push_back(out);
    return sizes;
}

int32_t actor_outputs(const Space& actions) {
    return actions.kind == SpaceKind::discrete ? actions.n : actions.dim;
}

// Mean and unbiased standard deviation (torch.std's default).
void moments(const std::vector<double>& x, double& mean, double& sd) {
    mean = 0.0;
    for (const double v : x) mean += v;
    mean /= static_cast<double>(x.size());
    double ss = 0.0;
    for (const double v : x) ss += (v - mean) * (v - mean);
    sd = x.size() > 1 ? std::sqrt(ss / static_cast<double>(x.size() - 1)) : 0.0;
}

}  // namespace

template <class T>
ActorCritic<T>::ActorCritic(int32_t obs_dim, const Space& actions, const std::vector<int32_t>& policy_hidden,
                            Activation policy_activation, const std::vector<int32_t>& value_hidden,
                            Activation value_activation, double log_std_init)
    : discrete_(actions.kind == SpaceKind::discrete),
      actor_(layer_sizes(obs_dim, policy_hidden, actor_outputs(actions)), policy_activation),
      critic_(layer_sizes(obs_dim, value_hidden, 1), value_activation),
      log_std_(Vector::Constant(discrete_ ? 0 : actions.dim, static_cast<T>(log_std_init))),
      log_std_grad_(Vector::Zero(log_std_.size())) {}

template <class T>
void ActorCritic<T>::initialise(Rng& rng) {
    actor_.initialise(Init::orthogonal, rng, T(0.01));
    critic_.initialise(Init::orthogonal, rng, T(1));
}

double categorical_log_prob(const double* logits, int32_t n, int32_t action) {
    const double top = *std::max_element(logits, logits + n);
    double sum = 0.0;
    for (int32_t k = 0; k < n; ++k) sum += std::exp(logits[k] - top);
    return logits[action] - top - std::log(sum);
}

double gaussian_log_prob(const double* mean, const double* log_std, const double* action, int32_t dim) {
    double lp = 0.0;
    for (int32_t d = 0; d < dim; ++d) {
        const double z = (action[d] - mean[d]) * std::exp(-log_std[d]);
        lp += -0.5 * z * z - log_std[d] - kHalfLog2Pi;
    }
    return lp;
}

template <class T>
PpoLossTerms ppo_loss(ActorCritic<T>& model, const PpoMinibatch<T>& batch, const PpoLossSettings& s) {
    using Matrix = typename ActorCritic<T>::Matrix;
    const auto b = static_cast<int64_t>(batch.obs.cols());
    if (b < 1 || static_cast<int64_t>(batch.advantages.size()) != b) {
        fail(ErrorKind::internal, "a PPO minibatch of ", b, " observations and ", batch.advantages.size(),
             " advantages");
    }
    const Matrix& out = model.actor().forward(batch.obs);
    const Matrix& values = model.critic().forward(batch.obs);
    const int32_t k = model.outputs();
    const double inv_b = 1.0 / static_cast<double>(b);

    double adv_mean = 0.0;
    double adv_sd = 1.0;
    const bool standardise = s.normalize_advantage && b > 1;
    if (standardise) moments(batch.advantages, adv_mean, adv_sd);

    // Everything per sample in double; the gradients go back as T.
    typename ActorCritic<T>::Scratch& w = model.scratch();
    Matrix& d_out = w.d_out;
    Matrix& d_value = w.d_value;
    d_out.resize(k, b);
    d_value.resize(1, b);
    const auto dims = static_cast<size_t>(model.log_std().size());
    std::vector<double>& log_std = w.log_std;
    log_std.resize(dims);
    for (size_t d = 0; d < dims; ++d) log_std[d] = static_cast<double>(model.log_std()(static_cast<Eigen::Index>(d)));
    std::vector<double>& d_log_std = w.d_log_std;
    d_log_std.assign(dims, 0.0);
    std::vector<double>& z = w.z;
    std::vector<double>& p = w.p;
    z.resize(static_cast<size_t>(k));
    p.resize(static_cast<size_t>(k));
    PpoLossTerms t;
    for (int64_t i = 0; i < b; ++i) {
        const auto si = static_cast<size_t>(i);
        for (int32_t j = 0; j < k; ++j) z[static_cast<size_t>(j)] = static_cast<double>(out(j, i));
        double lp = 0.0;
        double entropy = 0.0;
        if (model.discrete()) {
            const auto a = static_cast<int32_t>(batch.actions(0, i));
            const double top = *std::max_element(z.begin(), z.end());
            double sum = 0.0;
            for (int32_t j = 0; j < k; ++j) sum += std::exp(z[static_cast<size_t>(j)] - top);
            const double lse = top + std::log(sum);
            for (int32_t j = 0; j < k; ++j) {
                const auto sj = static_cast<size_t>(j);
                p[sj] = std::exp(z[sj] - lse);
                if (p[sj] > 0.0) entropy -= p[sj] * (z[sj] - lse);
            }
            lp = z[static_cast<size_t>(a)] - lse;
        } else {
            for (int32_t j = 0; j < k; ++j) {
                const auto sj = static_cast<size_t>(j);
                const double e = (static_cast<double>(batch.actions(j, i)) - z[sj]) * std::exp(-log_std[sj]);
                lp += -0.5 * e * e - log_std[sj] - kHalfLog2Pi;
                entropy += 0.5 + kHalfLog2Pi + log_std[sj];
            }
        }
        // The clipped surrogate. Where min() takes the clipped branch the
        // ratio is outside the clip range and the gradient is zero; inside
        // the range both branches agree.
        const double adv = standardise ? (batch.advantages[si] - adv_mean) / (adv_sd + 1e-8) : batch.advantages[si];
        const double log_ratio = lp - batch.old_log_prob[si];
        const double ratio = std::exp(log_ratio);
        const double clipped = std::clamp(ratio, 1.0 - s.clip_range, 1.0 + s.clip_range);
        const double unclipped_term = adv * ratio;
        const double clipped_term = adv * clipped;
        t.policy -= std::min(unclipped_term, clipped_term) * inv_b;
        const double d_lp = unclipped_term <= clipped_term ? -adv * ratio * inv_b : 0.0;
        t.approx_kl += ((ratio - 1.0) - log_ratio) * inv_b;
        if (std::abs(ratio - 1.0) > s.clip_range) t.clip_fraction += inv_b;
        t.entropy -= entropy * inv_b;
        const double d_entropy = -s.ent_coef * inv_b;  // d(total) / dH_i

        if (model.discrete()) {
            const auto a = static_cast<int32_t>(batch.actions(0, i));
            for (int32_t j = 0; j < k; ++j) {
                const auto sj = static_cast<size_t>(j);
                // d log p_a / dz_j = [j = a] - p_j; dH / dz_j = -p_j (log p_j + H).
                const double log_p = p[sj] > 0.0 ? std::log(p[sj]) : 0.0;
                const double g = d_lp * ((j == a ? 1.0 : 0.0) - p[sj]) + d_entropy * (-p[sj] * (log_p + entropy));
                d_out(j, i) = static_cast<T>(g);
            }
        } else {
            for (int32_t j = 0; j < k; ++j) {
                const auto sj = static_cast<size_t>(j);
                const double inv_var = std::exp(-2.0 * log_std[sj]);
                const double diff = static_cast<double>(batch.actions(j, i)) - z[sj];
                d_out(j, i) = static_cast<T>(d_lp * diff * inv_var);
                d_log_std[sj] += d_lp * (diff * diff * inv_var - 1.0) + d_entropy;
            }
        }

        // The value loss, the prediction clipped around the rollout's value when asked.
        const double v = static_cast<double>(values(0, i));
        double v_pred = v;
        double pass = 1.0;
        if (s.clip_range_vf > 0.0) {
            const double step = v - batch.old_values[si];
            v_pred = batch.old_values[si] + std::clamp(step, -s.clip_range_vf, s.clip_range_vf);
            pass = std::abs(step) <= s.clip_range_vf ? 1.0 : 0.0;
        }
        const double err = v_pred - batch.returns[si];
        t.value += err * err * inv_b;
        d_value(0, i) = static_cast<T>(s.vf_coef * 2.0 * err * inv_b * pass);
    }
    t.total = t.policy + s.ent_coef * t.entropy + s.vf_coef * t.value;
    model.actor().backward(d_out);
    model.critic().backward(d_value);
    for (size_t d = 0; d < d_log_std.size(); ++d)
        model.log_std_gradient()(static_cast<Eigen::Index>(d)) = static_cast<T>(d_log_std[d]);
    return t;
}

namespace {

AdamOptions sb3_adam() {
    AdamOptions a;
    a.epsilon = 1e-5;
    return a;
}

}  // namespace

PpoOptimizer::PpoOptimizer(const ActorCritic<float>& model)
    : actor_(model.actor().parameter_count(), sb3_adam()),
      critic_(model.critic().parameter_count(), sb3_adam()),
      log_std_(model.log_std().size(), sb3_adam()) {}

void PpoOptimizer::step(ActorCritic<float>& model, double learning_rate, double max_grad_norm) {
    std::vector<float>& ga = model.actor().gradients();
    std::vector<float>& gc = model.critic().gradients();
    Eigen::VectorXf& gl = model.log_std_gradient();
    if (max_grad_norm > 0.0) {
        double sq = 0.0;
        for (const float g : ga) sq += static_cast<double>(g) * static_cast<double>(g);
        for (const float g : gc) sq += static_cast<double>(g) * static_cast<double>(g);
        for (Eigen::Index i = 0; i < gl.size(); ++i) sq += static_cast<double>(gl(i)) * static_cast<double>(gl(i));
        const double coef = max_grad_norm / (std::sqrt(sq) + 1e-6);
        if (coef < 1.0) {
            const auto c = static_cast<float>(coef);
            for (float& g : ga) g *= c;
            for (float& g : gc) g *= c;
            gl *= c;
        }
    }
    actor_.set_learning_rate(learning_rate);
    critic_.set_learning_rate(learning_rate);
    actor_.step(model.actor().parameters(), ga);
    critic_.step(model.critic().parameters(), gc);
    if (gl.size() == 0) return;
    Eigen::VectorXf& ls = model.log_std();
    log_std_values_.assign(ls.data(), ls.data() + ls.size());
    log_std_grads_.assign(gl.data(), gl.data() + gl.size());
    log_std_.set_learning_rate(learning_rate);
    log_std_.step(log_std_values_, log_std_grads_);
    for (Eigen::Index i = 0; i < ls.size(); ++i) ls(i) = log_std_values_[static_cast<size_t>(i)];
}

template class ActorCritic<float>;
template class ActorCritic<double>;
template PpoLossTerms ppo_loss<float>(ActorCritic<float>&, const PpoMinibatch<float>&, const PpoLossSettings&);
template PpoLossTerms ppo_loss<double>(ActorCritic<double>&, const PpoMinibatch<double>&, const PpoLossSettings&);

}  // namespace pidail
