#include "learn/bc.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/error.hpp"
#include "core/random.hpp"
#include "nn/losses.hpp"

namespace pidail {

namespace {

void check_options(const BcOptions& o, const char* name) {
    if (o.hidden.empty() || o.hidden.size() > 8) {
        fail(ErrorKind::invalid_argument, name, ".hidden has ", o.hidden.size(), " layers; expected 1 .. 8");
    }
    if (o.epochs < 1) fail(ErrorKind::invalid_argument, name, ".epochs is ", o.epochs, "; expected >= 1");
    if (o.batch_size < 1) fail(ErrorKind::invalid_argument, name, ".batch_size is ", o.batch_size, "; expected >= 1");
    if (!(o.learning_rate > 0.0) || !std::isfinite(o.learning_rate)) {
        fail(ErrorKind::invalid_argument, name, ".optimizer.learning_rate is ", o.learning_rate, "; expected > 0");
    }
    if (!(o.ent_weight >= 0.0) || !std::isfinite(o.ent_weight)) {
        fail(ErrorKind::invalid_argument, name, ".ent_weight is ", o.ent_weight, "; expected >= 0");
    }
    if (!(o.l2_weight >= 0.0) || !std::isfinite(o.l2_weight)) {
        fail(ErrorKind::invalid_argument, name, ".l2_weight is ", o.l2_weight, "; expected >= 0");
    }
    if (!(o.max_grad_norm >= 0.0) || !std::isfinite(o.max_grad_norm)) {
        fail(ErrorKind::invalid_argument, name, ".optimizer.max_grad_norm is ", o.max_grad_norm, "; expected >= 0");
    }
    if (o.eval_env != nullptr && (o.eval_episodes < 1 || o.eval_every < 1)) {
        fail(ErrorKind::invalid_argument, name, ".eval episodes and every are ", o.eval_episodes, " and ", o.eval_every,
             "; expected >= 1");
    }
}

// Mean and standard deviation of each observation feature (population,
// with a floor so constant features divide by 1 instead of 0).
void observation_moments(const Dataset& ds, std::vector<float>& mean, std::vector<float>& sd) {
    const auto d = static_cast<size_t>(ds.shape().obs_dim);
    const auto n = static_cast<size_t>(ds.size());
    std::vector<double> m(d, 0.0);
    std::vector<double> v(d, 0.0);
    const float* obs = ds.columns().obs.data();
    for (size_t i = 0; i < n; ++i) {
        for (size_t j = 0; j < d; ++j) m[j] += static_cast<double>(obs[i * d + j]);
    }
    for (double& x : m) x /= static_cast<double>(n);
    for (size_t i = 0; i < n; ++i) {
        for (size_t j = 0; j < d; ++j) {
            const double e = static_cast<double>(obs[i * d + j]) - m[j];
            v[j] += e * e;
        }
    }
    mean.resize(d);
    sd.resize(d);
    for (size_t j = 0; j < d; ++j) {
        mean[j] = static_cast<float>(m[j]);
        const double s = std::sqrt(v[j] / static_cast<double>(n));
        sd[j] = static_cast<float>(s > 1e-6 ? s : 1.0);
    }
}

}  // namespace

std::unique_ptr<MlpPolicy> train_bc(const Dataset& demos, const BcOptions& o, const char* name) {
    check_options(o, name);
    if (demos.size() == 0) fail(ErrorKind::invalid_argument, "the demonstrations are empty");
    const DatasetShape& shape = demos.shape();
    const bool discrete = shape.kind == ActionKind::discrete;
    if (o.eval_env != nullptr) {
        // Checked now, not after the first epochs of training.
        const Space& a = o.eval_env->action_space();
        const bool fits = o.eval_env->obs_dim() == shape.obs_dim &&
                          (discrete ? a.kind == SpaceKind::discrete && a.n == shape.action_count
                                    : a.kind == SpaceKind::box && a.dim == shape.action_dim);
        if (!fits) {
            fail(ErrorKind::shape, name, ".eval env (", a.describe(), " actions, ", o.eval_env->obs_dim(),
                 " observation values) does not match the demonstrations");
        }
    }
    const int32_t outputs = discrete ? shape.action_count : shape.action_dim;
    std::vector<int32_t> sizes{shape.obs_dim};
    sizes.insert(sizes.end(), o.hidden.begin(), o.hidden.end());
    sizes.push_back(outputs);
    Mlp net(sizes, o.activation);
    Rng rng(o.seed, 0);
    // SB3's initialisation: orthogonal, gain sqrt(2) inside, 0.01 for the action head.
    net.initialise(Init::orthogonal, rng, 0.01f);

    std::vector<float> mean;
    std::vector<float> sd;
    if (o.normalize_observations) observation_moments(demos, mean, sd);
    LossVector<float> log_std = LossVector<float>::Zero(discrete ? 0 : outputs);

    // Clipping is done here, over the network's and the log-std's gradients
    // together (one global norm), so the optimisers do not clip on their own.
    AdamOptions adam_options;
    adam_options.learning_rate = o.learning_rate;
    Adam adam(net.parameter_count(), adam_options);
    Adam adam_log_std(log_std.size(), adam_options);

    const int64_t n = demos.size();
    const int32_t d = shape.obs_dim;
    const DatasetColumns& c = demos.columns();
    std::vector<int64_t> order(static_cast<size_t>(n));
    std::iota(order.begin(), order.end(), int64_t{0});
    Eigen::MatrixXf x;
    Eigen::MatrixXf target;
    std::vector<int32_t> labels;
    Eigen::MatrixXf grad;
    LossVector<float> grad_log_std;
    const char* names[2] = {"loss", "eval_return"};
    for (int32_t epoch = 0; epoch < o.epochs; ++epoch) {
        // Fisher-Yates from the seed's stream: the same seed, the same batches.
        for (int64_t i = n - 1; i > 0; --i) {
            std::swap(order[static_cast<size_t>(i)],
                      order[static_cast<size_t>(rng.below(static_cast<uint64_t>(i + 1)))]);
        }
        double epoch_loss = 0.0;
        int64_t batches = 0;
        for (int64_t begin = 0; begin < n; begin += o.batch_size) {
            const int64_t b = std::min<int64_t>(o.batch_size, n - begin);
            x.resize(d, b);
            for (int64_t k = 0; k < b; ++k) {
                const auto row = static_cast<size_t>(order[static_cast<size_t>(begin + k)]);
                for (int32_t j = 0; j < d; ++j) {
                    const float v = c.obs[row * static_cast<size_t>(d) + static_cast<size_t>(j)];
                    x(j, k) =
                        o.normalize_observations ? (v - mean[static_cast<size_t>(j)]) / sd[static_cast<size_t>(j)] : v;
                }
            }
            const Eigen::MatrixXf& out = net.forward(x);
            grad.setZero(outputs, b);
            double loss = 0.0;
            if (discrete) {
                labels.resize(static_cast<size_t>(b));
                for (int64_t k = 0; k < b; ++k) {
                    labels[static_cast<size_t>(k)] =
                        c.discrete_actions[static_cast<size_t>(order[static_cast<size_t>(begin + k)])];
                }
                loss += static_cast<double>(cross_entropy<float>(out, labels.data(), 1.0f, grad));
                loss -= o.ent_weight *
                        static_cast<double>(categorical_entropy<float>(out, static_cast<float>(-o.ent_weight), grad));
            } else {
                target.resize(outputs, b);
                for (int64_t k = 0; k < b; ++k) {
                    const auto row = static_cast<size_t>(order[static_cast<size_t>(begin + k)]);
                    for (int32_t j = 0; j < outputs; ++j) {
                        target(j, k) =
                            c.continuous_actions[row * static_cast<size_t>(outputs) + static_cast<size_t>(j)];
                    }
                }
                grad_log_std.setZero(outputs);
                loss += static_cast<double>(gaussian_nll<float>(out, log_std, target, 1.0f, grad, grad_log_std));
                loss -= o.ent_weight * static_cast<double>(gaussian_entropy<float>(
                                           log_std, static_cast<float>(-o.ent_weight), grad_log_std));
            }
            net.backward(grad);
            if (o.l2_weight > 0.0) {
                // l2_weight * ||theta||^2 / 2 over every parameter (imitation's l2_loss).
                double sq = 0.0;
                std::vector<float>& p = net.parameters();
                std::vector<float>& g = net.gradients();
                for (size_t i = 0; i < p.size(); ++i) {
                    sq += static_cast<double>(p[i]) * static_cast<double>(p[i]);
                    g[i] += static_cast<float>(o.l2_weight) * p[i];
                }
                for (Eigen::Index i = 0; i < log_std.size(); ++i) {
                    sq += static_cast<double>(log_std(i)) * static_cast<double>(log_std(i));
                    grad_log_std(i) += static_cast<float>(o.l2_weight) * log_std(i);
                }
                loss += o.l2_weight * sq / 2.0;
            }
            if (!std::isfinite(loss)) {
                fail(ErrorKind::numeric, "the BC loss became ", loss, " in epoch ", epoch + 1,
                     " (try a smaller learning_rate)");
            }
            if (o.max_grad_norm > 0.0) {
                double norm = 0.0;
                for (const float g : net.gradients()) norm += static_cast<double>(g) * static_cast<double>(g);
                for (Eigen::Index i = 0; i < grad_log_std.size(); ++i) {
                    norm += static_cast<double>(grad_log_std(i)) * static_cast<double>(grad_log_std(i));
                }
                const double coef = o.max_grad_norm / (std::sqrt(norm) + 1e-6);
                if (coef < 1.0) {
                    for (float& g : net.gradients()) g = static_cast<float>(static_cast<double>(g) * coef);
                    grad_log_std *= static_cast<float>(coef);
                }
            }
            adam.step(net.parameters(), net.gradients());
            if (!discrete) {
                std::vector<float> ls(log_std.data(), log_std.data() + log_std.size());
                std::vector<float> gl(grad_log_std.data(), grad_log_std.data() + grad_log_std.size());
                adam_log_std.step(ls, gl);
                for (Eigen::Index i = 0; i < log_std.size(); ++i) log_std(i) = ls[static_cast<size_t>(i)];
            }
            epoch_loss += loss;
            ++batches;
        }
        double metrics[2] = {epoch_loss / static_cast<double>(batches), std::nan("")};
        int32_t n_metrics = 1;
        if (o.eval_env != nullptr && (epoch + 1) % o.eval_every == 0) {
            const MlpPolicy now(net, discrete ? Space::discrete(outputs) : o.eval_env->action_space(), mean, sd,
                                std::vector<float>(log_std.data(), log_std.data() + log_std.size()));
            metrics[1] = evaluate(now, *o.eval_env, o.eval_episodes, o.eval_seed).mean_return;
            n_metrics = 2;
        }
        o.progress.report(ProgressReport{"bc", epoch + 1, o.epochs, n_metrics, names, metrics}, "behavior cloning");
    }
    Space action =
        discrete
            ? Space::discrete(outputs)
            : (o.eval_env != nullptr
                   ? o.eval_env->action_space()
                   : Space::box(
                         std::vector<float>(static_cast<size_t>(outputs), -std::numeric_limits<float>::infinity()),
                         std::vector<float>(static_cast<size_t>(outputs), std::numeric_limits<float>::infinity())));
    return std::make_unique<MlpPolicy>(std::move(net), std::move(action), std::move(mean), std::move(sd),
                                       std::vector<float>(log_std.data(), log_std.data() + log_std.size()));
}

}  // namespace pidail
