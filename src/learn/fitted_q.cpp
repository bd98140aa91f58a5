#include "learn/fitted_q.hpp"

#include <algorithm>

#include "core/blas_threads.hpp"
#include "core/denormals.hpp"
#include "core/error.hpp"
#include "core/random.hpp"
#include "learn/value_learners.hpp"
#include "nn/adam.hpp"
#include "nn/losses.hpp"
#include "nn/mlp.hpp"

namespace pidail {

namespace {

constexpr int32_t kBatch = 64;
constexpr int64_t kTargetUpdate = 500;
constexpr int32_t kWidth = 64;  // two hidden layers of this many ReLU units

std::vector<double> discrete_values(const Dataset& ds, const FittedQOptions& o, const char* name) {
    DqfdOptions d;
    d.hidden = {kWidth, kWidth};
    d.dueling = false;
    d.pretrain_steps = o.steps;
    d.batch_size = kBatch;
    d.learning_rate = 1e-3;
    d.gamma = o.gamma;
    // Values, not imitation: no margin towards the demonstrated action; and
    // 1-step targets only, so Q is that of acting best afterwards (n-step
    // returns would mix in the demonstrators' later choices, which the
    // returns-to-go source already measures).
    d.lambda_e = 0.0;
    d.lambda_n = 0.0;
    d.per_alpha = 0.0;
    d.target_update = kTargetUpdate;
    d.seed = o.seed;
    const QTrainingResult r = fit_q_offline(ds, d, name);
    const Mlp& q = r.policy->network();
    const DatasetColumns& c = ds.columns();
    const int32_t dim = ds.shape().obs_dim;
    std::vector<double> values(static_cast<size_t>(ds.size()));
    std::vector<float> scratch(static_cast<size_t>(q.scratch_size()));
    std::vector<float> out(static_cast<size_t>(q.outputs()));
    for (int64_t i = 0; i < ds.size(); ++i) {
        q.forward_one(&c.obs[static_cast<size_t>(i * dim)], out.data(), scratch.data());
        values[static_cast<size_t>(i)] =
            static_cast<double>(out[static_cast<size_t>(c.discrete_actions[static_cast<size_t>(i)])]);
    }
    return values;
}

// Fitted Q evaluation for continuous actions (see the header).
class ContinuousFqe {
public:
    ContinuousFqe(const Dataset& ds, const FittedQOptions& o)
        : ds_(ds),
          o_(o),
          obs_dim_(ds.shape().obs_dim),
          act_dim_(ds.shape().action_dim),
          net_(sizes(), Activation::relu),
          target_(sizes(), Activation::relu),
          adam_(net_.parameter_count(), adam_options()),
          rng_(o.seed, 11) {
        net_.initialise(Init::orthogonal, rng_, 1.0f);
        target_.parameters() = net_.parameters();
        // The next step's row of each transition, when the episode goes on
        // without a gap.
        const DatasetColumns& c = ds.columns();
        next_row_.assign(static_cast<size_t>(ds.size()), -1);
        for (int64_t i = 0; i + 1 < ds.size(); ++i) {
            const auto k = static_cast<size_t>(i);
            if (c.terminated[k] == 0 && c.truncated[k] == 0 && c.episode[k + 1] == c.episode[k] &&
                c.step[k + 1] == c.step[k] + 1) {
                next_row_[k] = i + 1;
            }
        }
    }

    std::vector<double> run() {
        const int64_t n = ds_.size();
        const int32_t in = obs_dim_ + act_dim_;
        Mlp::Matrix x(in, kBatch);
        Mlp::Matrix next(in, kBatch);
        Mlp::Matrix y(1, kBatch);
        Mlp::Matrix grad(1, kBatch);
        std::vector<int64_t> rows(kBatch);
        const DatasetColumns& c = ds_.columns();
        for (int64_t step = 0; step < o_.steps; ++step) {
            for (int32_t j = 0; j < kBatch; ++j) {
                const int64_t i = static_cast<int64_t>(rng_.below(static_cast<uint64_t>(n)));
                rows[static_cast<size_t>(j)] = i;
                input(&c.obs[static_cast<size_t>(i * obs_dim_)], action_of(i), x.col(j).data());
                const int64_t after = next_row_[static_cast<size_t>(i)];
                input(&c.next_obs[static_cast<size_t>(i * obs_dim_)], action_of(after >= 0 ? after : i),
                      next.col(j).data());
            }
            const Mlp::Matrix& q_next = target_.forward(next);
            for (int32_t j = 0; j < kBatch; ++j) {
                const auto k = static_cast<size_t>(rows[static_cast<size_t>(j)]);
                const double boot = c.terminated[k] != 0 ? 0.0 : static_cast<double>(q_next(0, j));
                y(0, j) = static_cast<float>(static_cast<double>(c.rewards[k]) + o_.gamma * boot);
            }
            const Mlp::Matrix& q = net_.forward(x);
            grad.setZero();
            mse<float>(q, y, 1.0f, grad);
            net_.backward(grad);
            adam_.step(net_.parameters(), net_.gradients());
            if ((step + 1) % kTargetUpdate == 0) target_.parameters() = net_.parameters();
        }
        std::vector<double> values(static_cast<size_t>(n));
        std::vector<float> scratch(static_cast<size_t>(net_.scratch_size()));
        std::vector<float> row(static_cast<size_t>(in));
        for (int64_t i = 0; i < n; ++i) {
            input(&c.obs[static_cast<size_t>(i * obs_dim_)], action_of(i), row.data());
            float out = 0.0f;
            net_.forward_one(row.data(), &out, scratch.data());
            values[static_cast<size_t>(i)] = static_cast<double>(out);
        }
        return values;
    }

private:
    static AdamOptions adam_options() {
        AdamOptions a;
        a.learning_rate = 1e-3;
        a.max_grad_norm = 10.0;
        return a;
    }
    std::vector<int32_t> sizes() const { return {obs_dim_ + act_dim_, kWidth, kWidth, 1}; }
    const float* action_of(int64_t row) const {
        return &ds_.columns().continuous_actions[static_cast<size_t>(row * act_dim_)];
    }
    void input(const float* obs, const float* action, float* out) const {
        std::copy(obs, obs + obs_dim_, out);
        std::copy(action, action + act_dim_, out + obs_dim_);
    }

    const Dataset& ds_;
    const FittedQOptions& o_;
    int32_t obs_dim_;
    int32_t act_dim_;
    Mlp net_;
    Mlp target_;
    Adam adam_;
    Rng rng_;
    std::vector<int64_t> next_row_;
};

}  // namespace

std::vector<double> fitted_q_values(const Dataset& ds, const FittedQOptions& o, const char* name) {
    const SingleThreadedBlas one_blas_thread;  // held for the whole run, not toggled per product
    if (ds.size() == 0) fail(ErrorKind::invalid_argument, "fitting Q needs transitions; the dataset is empty");
    if (o.steps < 1) fail(ErrorKind::invalid_argument, name, ".fitted_q_steps is ", o.steps, "; expected >= 1");
    if (!(o.gamma >= 0.0 && o.gamma <= 1.0)) {
        fail(ErrorKind::invalid_argument, name, ".gamma is ", o.gamma, "; expected 0 .. 1");
    }
    if (ds.shape().kind == ActionKind::discrete) return discrete_values(ds, o, name);
    const FlushDenormals fast_tiny_values;
    ContinuousFqe fqe(ds, o);
    return fqe.run();
}

namespace {

class FittedQActionValues final : public ActionValues {
public:
    FittedQActionValues(int64_t steps, uint64_t seed) : steps_(steps), seed_(seed) {}

    void check(const char* name) const override {
        if (steps_ < 1) fail(ErrorKind::invalid_argument, name, ".fitted_q_steps is ", steps_, "; expected >= 1");
    }

    std::vector<double> values(const Dataset& ds, double gamma, const char* name) const override {
        FittedQOptions o;
        o.steps = steps_;
        o.gamma = gamma;
        o.seed = seed_;
        return fitted_q_values(ds, o, name);
    }

private:
    int64_t steps_;
    uint64_t seed_;
};

}  // namespace

std::shared_ptr<const ActionValues> fitted_q_action_values(int64_t steps, uint64_t seed) {
    return std::make_shared<FittedQActionValues>(steps, seed);
}

}  // namespace pidail
