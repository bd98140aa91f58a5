#include "learn/bc.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/blas_threads.hpp"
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

// The evaluation env, checked before the first epoch rather than after it.
void check_eval_env(const Dataset& demos, const BcOptions& o, const char* name) {
    if (o.eval_env == nullptr) return;
    const DatasetShape& shape = demos.shape();
    const bool discrete = shape.kind == ActionKind::discrete;
    const Space& a = o.eval_env->action_space();
    const bool fits =
        o.eval_env->obs_dim() == shape.obs_dim && (discrete ? a.kind == SpaceKind::discrete && a.n == shape.action_count
                                                            : a.kind == SpaceKind::box && a.dim == shape.action_dim);
    if (!fits) {
        fail(ErrorKind::shape, name, ".eval env (", a.describe(), " actions, ", o.eval_env->obs_dim(),
             " observation values) does not match the demonstrations");
    }
    check_time_limit(*o.eval_env, std::string(name) + ".eval.env");
}

// One behavior-cloning run, in the stages train() calls: per epoch a
// shuffle, then per batch load, loss and gradients, L2, clipping, Adam; an
// evaluation and a progress report after each epoch.
class BcTrainer {
public:
    BcTrainer(const Dataset& demos, const BcOptions& o)
        : demos_(demos),
          o_(o),
          discrete_(demos.shape().kind == ActionKind::discrete),
          d_(demos.shape().obs_dim),
          outputs_(discrete_ ? demos.shape().action_count : demos.shape().action_dim),
          net_(layer_sizes(), o.activation),
          rng_(o.seed, 0),
          log_std_(LossVector<float>::Zero(discrete_ ? 0 : outputs_)),
          adam_(net_.parameter_count(), adam_options(o)),
          adam_log_std_(log_std_.size(), adam_options(o)),
          order_(static_cast<size_t>(demos.size())) {
        // SB3's initialisation: orthogonal, gain sqrt(2) inside, 0.01 for the action head.
        net_.initialise(Init::orthogonal, rng_, 0.01f);
        if (o.normalize_observations) observation_moments(demos, mean_, sd_);
        std::iota(order_.begin(), order_.end(), int64_t{0});
    }

    std::unique_ptr<MlpPolicy> train() {
        for (int32_t epoch = 0; epoch < o_.epochs; ++epoch) {
            shuffle();
            double epoch_loss = 0.0;
            int64_t batches = 0;
            for (int64_t begin = 0; begin < demos_.size(); begin += o_.batch_size) {
                epoch_loss += train_batch(begin, epoch);
                ++batches;
            }
            report_epoch(epoch, epoch_loss / static_cast<double>(batches));
        }
        check_finite_parameters(net_.parameters(), "BC's network");
        return std::make_unique<MlpPolicy>(std::move(net_), action_space(), std::move(mean_), std::move(sd_),
                                           log_std_values());
    }

private:
    // Clipping is done here, over the network's and the log-std's gradients
    // together (one global norm), so the optimisers do not clip on their own.
    static AdamOptions adam_options(const BcOptions& o) {
        AdamOptions a;
        a.learning_rate = o.learning_rate;
        return a;
    }

    std::vector<int32_t> layer_sizes() const {
        std::vector<int32_t> sizes{d_};
        sizes.insert(sizes.end(), o_.hidden.begin(), o_.hidden.end());
        sizes.push_back(outputs_);
        return sizes;
    }

    // Fisher-Yates from the seed's stream: the same seed, the same batches.
    void shuffle() {
        for (int64_t i = demos_.size() - 1; i > 0; --i) {
            std::swap(order_[static_cast<size_t>(i)],
                      order_[static_cast<size_t>(rng_.below(static_cast<uint64_t>(i + 1)))]);
        }
    }

    // One gradient step on the batch starting at `begin`; returns its loss.
    double train_batch(int64_t begin, int32_t epoch) {
        const int64_t b = std::min<int64_t>(o_.batch_size, demos_.size() - begin);
        load_observations(begin, b);
        const Eigen::MatrixXf& out = net_.forward(x_);
        grad_.setZero(outputs_, b);
        double loss = discrete_ ? categorical_loss(out, begin, b) : gaussian_loss(out, begin, b);
        net_.backward(grad_);
        if (o_.l2_weight > 0.0) loss += add_l2();
        if (!std::isfinite(loss)) {
            fail(ErrorKind::numeric, "the BC loss became ", loss, " in epoch ", epoch + 1,
                 " (try a smaller learning_rate)");
        }
        if (o_.max_grad_norm > 0.0) clip_gradients();
        adam_.step(net_.parameters(), net_.gradients());
        if (!discrete_) step_log_std();
        return loss;
    }

    // The batch's observations as columns of x_, standardised when asked.
    void load_observations(int64_t begin, int64_t b) {
        const DatasetColumns& c = demos_.columns();
        x_.resize(d_, b);
        for (int64_t k = 0; k < b; ++k) {
            const size_t row = member(begin + k);
            for (int32_t j = 0; j < d_; ++j) {
                const float v = c.obs[row * static_cast<size_t>(d_) + static_cast<size_t>(j)];
                x_(j, k) =
                    o_.normalize_observations ? (v - mean_[static_cast<size_t>(j)]) / sd_[static_cast<size_t>(j)] : v;
            }
        }
    }

    // Discrete actions: cross-entropy minus the entropy bonus, gradients into grad_.
    double categorical_loss(const Eigen::MatrixXf& out, int64_t begin, int64_t b) {
        labels_.resize(static_cast<size_t>(b));
        for (int64_t k = 0; k < b; ++k)
            labels_[static_cast<size_t>(k)] = demos_.columns().discrete_actions[member(begin + k)];
        double loss = static_cast<double>(cross_entropy<float>(out, labels_.data(), 1.0f, grad_));
        loss -= o_.ent_weight *
                static_cast<double>(categorical_entropy<float>(out, static_cast<float>(-o_.ent_weight), grad_));
        return loss;
    }

    // Continuous actions: the Gaussian's negative log-likelihood minus the
    // entropy bonus, gradients into grad_ and grad_log_std_.
    double gaussian_loss(const Eigen::MatrixXf& out, int64_t begin, int64_t b) {
        target_.resize(outputs_, b);
        for (int64_t k = 0; k < b; ++k) {
            const size_t row = member(begin + k);
            for (int32_t j = 0; j < outputs_; ++j) {
                target_(j, k) =
                    demos_.columns().continuous_actions[row * static_cast<size_t>(outputs_) + static_cast<size_t>(j)];
            }
        }
        grad_log_std_.setZero(outputs_);
        double loss = static_cast<double>(gaussian_nll<float>(out, log_std_, target_, 1.0f, grad_, grad_log_std_));
        loss -= o_.ent_weight * static_cast<double>(gaussian_entropy<float>(
                                    log_std_, static_cast<float>(-o_.ent_weight), grad_log_std_));
        return loss;
    }

    // l2_weight * ||theta||^2 / 2 over every parameter (imitation's l2_loss):
    // its gradient added in place, its value returned.
    double add_l2() {
        double sq = 0.0;
        std::vector<float>& p = net_.parameters();
        std::vector<float>& g = net_.gradients();
        for (size_t i = 0; i < p.size(); ++i) {
            sq += static_cast<double>(p[i]) * static_cast<double>(p[i]);
            g[i] += static_cast<float>(o_.l2_weight) * p[i];
        }
        for (Eigen::Index i = 0; i < log_std_.size(); ++i) {
            sq += static_cast<double>(log_std_(i)) * static_cast<double>(log_std_(i));
            grad_log_std_(i) += static_cast<float>(o_.l2_weight) * log_std_(i);
        }
        return o_.l2_weight * sq / 2.0;
    }

    // One global L2 norm over the network's and the log-std's gradients.
    void clip_gradients() {
        double norm = 0.0;
        for (const float g : net_.gradients()) norm += static_cast<double>(g) * static_cast<double>(g);
        for (Eigen::Index i = 0; i < grad_log_std_.size(); ++i) {
            norm += static_cast<double>(grad_log_std_(i)) * static_cast<double>(grad_log_std_(i));
        }
        const double coef = o_.max_grad_norm / (std::sqrt(norm) + 1e-6);
        if (coef < 1.0) {
            for (float& g : net_.gradients()) g = static_cast<float>(static_cast<double>(g) * coef);
            grad_log_std_ *= static_cast<float>(coef);
        }
    }

    void step_log_std() {
        std::vector<float> ls = log_std_values();
        std::vector<float> gl(grad_log_std_.data(), grad_log_std_.data() + grad_log_std_.size());
        adam_log_std_.step(ls, gl);
        for (Eigen::Index i = 0; i < log_std_.size(); ++i) log_std_(i) = ls[static_cast<size_t>(i)];
    }

    // The epoch's mean loss and, on evaluation epochs, the current policy's return.
    void report_epoch(int32_t epoch, double mean_loss) const {
        static const char* const names[2] = {"loss", "eval_return"};
        double metrics[2] = {mean_loss, std::nan("")};
        int32_t n_metrics = 1;
        std::shared_ptr<const MlpPolicy> now;
        if (o_.eval_env != nullptr && (epoch + 1) % o_.eval_every == 0) {
            now = std::make_shared<const MlpPolicy>(net_,
                                                    discrete_ ? Space::discrete(outputs_) : o_.eval_env->action_space(),
                                                    mean_, sd_, log_std_values());
            metrics[1] = evaluate(*now, *o_.eval_env, o_.eval_episodes, o_.eval_seed).mean_return;
            n_metrics = 2;
        }
        o_.progress.report(ProgressReport{"bc", epoch + 1, o_.epochs, n_metrics, names, metrics, now},
                           "behavior cloning");
    }

    // Discrete: the action count; continuous: the eval env's box, else an unbounded one.
    Space action_space() const {
        if (discrete_) return Space::discrete(outputs_);
        if (o_.eval_env != nullptr) return o_.eval_env->action_space();
        return Space::box(std::vector<float>(static_cast<size_t>(outputs_), -std::numeric_limits<float>::infinity()),
                          std::vector<float>(static_cast<size_t>(outputs_), std::numeric_limits<float>::infinity()));
    }

    std::vector<float> log_std_values() const {
        return std::vector<float>(log_std_.data(), log_std_.data() + log_std_.size());
    }

    size_t member(int64_t position) const { return static_cast<size_t>(order_[static_cast<size_t>(position)]); }

    const Dataset& demos_;
    const BcOptions& o_;
    bool discrete_;
    int32_t d_;
    int32_t outputs_;
    Mlp net_;
    Rng rng_;
    std::vector<float> mean_;
    std::vector<float> sd_;
    LossVector<float> log_std_;
    Adam adam_;
    Adam adam_log_std_;
    std::vector<int64_t> order_;
    Eigen::MatrixXf x_;
    Eigen::MatrixXf target_;
    std::vector<int32_t> labels_;
    Eigen::MatrixXf grad_;
    LossVector<float> grad_log_std_;
};

}  // namespace

std::unique_ptr<MlpPolicy> train_bc(const Dataset& demos, const BcOptions& o, const char* name) {
    const SingleThreadedBlas one_blas_thread;  // held for the whole run, not toggled per product
    check_options(o, name);
    if (demos.size() == 0) fail(ErrorKind::invalid_argument, "the demonstrations are empty");
    check_eval_env(demos, o, name);
    return BcTrainer(demos, o).train();
}

}  // namespace pidail
