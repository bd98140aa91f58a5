#include "learn/tabular.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include "core/error.hpp"
#include "core/random.hpp"

namespace pidail {

GridDiscretizer::GridDiscretizer(std::vector<float> low, std::vector<float> high, int32_t bins)
    : low_(std::move(low)), high_(std::move(high)), bins_(bins) {
    constexpr double kMaxStates = 1 << 24;
    const double states = std::pow(static_cast<double>(bins), static_cast<double>(low_.size()));
    if (states > kMaxStates) {
        fail(ErrorKind::invalid_argument, "a grid of ", bins, " bins over ", low_.size(), " features has ", states,
             " states; at most 2^24 (use fewer bins, or a clustering)");
    }
    states_ = static_cast<int32_t>(states);
}

int32_t GridDiscretizer::state_of(const float* obs) const {
    int32_t index = 0;
    for (size_t j = 0; j < low_.size(); ++j) {
        const double span = static_cast<double>(high_[j]) - static_cast<double>(low_[j]);
        const double t = span > 0.0 ? (static_cast<double>(obs[j]) - static_cast<double>(low_[j])) / span : 0.0;
        // Clamp in double first: converting NaN or a huge value to int is undefined.
        double f = std::floor(t * bins_);
        if (!(f >= 0.0)) f = 0.0;
        if (f > bins_ - 1) f = bins_ - 1;
        const auto bin = static_cast<int32_t>(f);
        index = index * bins_ + bin;
    }
    return index;
}

TabularPolicy::TabularPolicy(std::shared_ptr<const Discretizer> states, Space actions, int32_t obs_dim,
                             std::vector<float> table)
    : Policy(obs_dim, std::move(actions)), states_(std::move(states)), table_(std::move(table)) {}

int32_t TabularPolicy::act_discrete(const float* obs) const {
    return static_cast<int32_t>(table_[static_cast<size_t>(states_->state_of(obs))]);
}

void TabularPolicy::act(const float* obs, float* action) const {
    const auto size = static_cast<size_t>(action_space().size());
    const size_t s = static_cast<size_t>(states_->state_of(obs)) * size;
    std::copy(table_.begin() + static_cast<std::ptrdiff_t>(s), table_.begin() + static_cast<std::ptrdiff_t>(s + size),
              action);
}

namespace {

void check_options(const TabularOptions& o, const char* name) {
    if (o.grid_bins < 0 || o.grid_bins > 1 << 20) {
        fail(ErrorKind::invalid_argument, name, ".grid_bins is ", o.grid_bins,
             "; expected 0 (use the clustering) or 1 .. 2^20");
    }
    if (!(o.learning_rate > 0.0 && o.learning_rate <= 1.0)) {
        fail(ErrorKind::invalid_argument, name, ".learning_rate is ", o.learning_rate, "; expected (0, 1]");
    }
    if (!(o.gamma >= 0.0 && o.gamma <= 1.0))
        fail(ErrorKind::invalid_argument, name, ".gamma is ", o.gamma, "; expected 0 .. 1");
    if (!(o.epsilon >= 0.0 && o.epsilon <= 1.0)) {
        fail(ErrorKind::invalid_argument, name, ".epsilon is ", o.epsilon, "; expected 0 .. 1");
    }
    if (o.q_steps < 0) fail(ErrorKind::invalid_argument, name, ".q_steps is ", o.q_steps, "; expected >= 0");
}

std::shared_ptr<const Discretizer> discretizer(const Dataset& demos,
                                               const std::shared_ptr<const Clustering>& clustering,
                                               const TabularOptions& o, const char* name) {
    const int32_t d = demos.shape().obs_dim;
    if (o.grid_bins > 0) {
        std::vector<float> low(static_cast<size_t>(d), std::numeric_limits<float>::infinity());
        std::vector<float> high(static_cast<size_t>(d), -std::numeric_limits<float>::infinity());
        const float* obs = demos.columns().obs.data();
        for (int64_t i = 0; i < demos.size(); ++i) {
            for (int32_t j = 0; j < d; ++j) {
                const float v = obs[i * d + j];
                low[static_cast<size_t>(j)] = std::min(low[static_cast<size_t>(j)], v);
                high[static_cast<size_t>(j)] = std::max(high[static_cast<size_t>(j)], v);
            }
        }
        return std::make_shared<GridDiscretizer>(std::move(low), std::move(high), o.grid_bins);
    }
    if (!clustering) {
        fail(ErrorKind::invalid_argument, name, ".grid_bins is 0, so a clustering of the observations is needed");
    }
    if (clustering->cols() != d) {
        fail(ErrorKind::shape, "the clustering has ", clustering->cols(), " features but the observations ", d);
    }
    return std::make_shared<ClusterDiscretizer>(clustering->nearest_centre());
}

int32_t argmax_row(const std::vector<double>& q, size_t row, int32_t actions) {
    const double* r = q.data() + row * static_cast<size_t>(actions);
    return static_cast<int32_t>(std::max_element(r, r + actions) - r);  // first of equals
}

}  // namespace

std::unique_ptr<TabularPolicy> train_tabular(const Dataset& demos, std::shared_ptr<const Clustering> clustering,
                                             const TabularOptions& o, Env* env, const char* name) {
    check_options(o, name);
    if (demos.size() == 0) fail(ErrorKind::invalid_argument, "the demonstrations are empty");
    const DatasetShape& shape = demos.shape();
    const bool discrete = shape.kind == ActionKind::discrete;
    const std::shared_ptr<const Discretizer> states = discretizer(demos, std::move(clustering), o, name);
    const auto S = static_cast<size_t>(states->states());
    const DatasetColumns& c = demos.columns();
    const auto d = static_cast<size_t>(shape.obs_dim);
    const auto n = static_cast<size_t>(demos.size());
    std::vector<int32_t> state(n);
    for (size_t i = 0; i < n; ++i) state[i] = states->state_of(&c.obs[i * d]);

    if (!discrete) {
        if (o.q_steps > 0)
            fail(ErrorKind::invalid_argument, name, ".q_steps is ", o.q_steps, ": Q-learning needs discrete actions");
        // Mean action per state; unvisited states take the overall mean.
        const auto dim = static_cast<size_t>(shape.action_dim);
        std::vector<double> sum(S * dim, 0.0);
        std::vector<double> all(dim, 0.0);
        std::vector<int64_t> count(S, 0);
        for (size_t i = 0; i < n; ++i) {
            ++count[static_cast<size_t>(state[i])];
            for (size_t j = 0; j < dim; ++j) {
                sum[static_cast<size_t>(state[i]) * dim + j] += static_cast<double>(c.continuous_actions[i * dim + j]);
                all[j] += static_cast<double>(c.continuous_actions[i * dim + j]);
            }
        }
        std::vector<float> table(S * dim);
        for (size_t s = 0; s < S; ++s) {
            for (size_t j = 0; j < dim; ++j) {
                table[s * dim + j] = static_cast<float>(count[s] > 0 ? sum[s * dim + j] / static_cast<double>(count[s])
                                                                     : all[j] / static_cast<double>(n));
            }
        }
        const std::vector<float> inf(dim, std::numeric_limits<float>::infinity());
        std::vector<float> neg(dim, -std::numeric_limits<float>::infinity());
        if (env != nullptr && (env->action_space().kind != SpaceKind::box ||
                               env->action_space().dim != shape.action_dim || env->obs_dim() != shape.obs_dim)) {
            fail(ErrorKind::shape, "the env's spaces (", env->action_space().describe(), ", ", env->obs_dim(),
                 " observation values) do not match the demonstrations' (Box(", shape.action_dim, "), ", shape.obs_dim,
                 ")");
        }
        Space actions = env != nullptr ? env->action_space() : Space::box(neg, inf);
        return std::make_unique<TabularPolicy>(states, std::move(actions), shape.obs_dim, std::move(table));
    }

    const int32_t A = shape.action_count;
    // Majority action per state (ties: the lowest index); unvisited states
    // take the overall majority.
    std::vector<int64_t> votes(S * static_cast<size_t>(A), 0);
    std::vector<int64_t> overall(static_cast<size_t>(A), 0);
    for (size_t i = 0; i < n; ++i) {
        ++votes[static_cast<size_t>(state[i]) * static_cast<size_t>(A) + static_cast<size_t>(c.discrete_actions[i])];
        ++overall[static_cast<size_t>(c.discrete_actions[i])];
    }
    const auto overall_best = static_cast<int32_t>(std::max_element(overall.begin(), overall.end()) - overall.begin());
    std::vector<float> table(S);
    std::vector<uint8_t> visited(S, 0);
    for (size_t s = 0; s < S; ++s) {
        const int64_t* v = votes.data() + s * static_cast<size_t>(A);
        const int64_t total = std::accumulate(v, v + A, int64_t{0});
        visited[s] = total > 0 ? 1 : 0;
        table[s] = static_cast<float>(total > 0 ? std::max_element(v, v + A) - v : overall_best);
    }
    if (o.q_steps == 0) {
        return std::make_unique<TabularPolicy>(states, Space::discrete(A), shape.obs_dim, std::move(table));
    }

    // Q-learning: one pass over the demonstrations' transitions, then
    // epsilon-greedy interaction. States Q-learning never updates keep the
    // demonstrators' majority action.
    if (env == nullptr) fail(ErrorKind::invalid_argument, name, ".q_steps is ", o.q_steps, " but no env was given");
    if (env->action_space().kind != SpaceKind::discrete || env->action_space().n != A ||
        env->obs_dim() != shape.obs_dim) {
        fail(ErrorKind::shape, "the env's spaces (", env->action_space().describe(), ", ", env->obs_dim(),
             " observation values) do not match the demonstrations'");
    }
    std::vector<double> q(S * static_cast<size_t>(A), 0.0);
    std::vector<uint8_t> updated(S, 0);
    auto update = [&](int32_t s, int32_t a, double r, int32_t next, bool terminal) {
        const double future = terminal ? 0.0
                                       : o.gamma * q[static_cast<size_t>(argmax_row(q, static_cast<size_t>(next), A)) +
                                                     static_cast<size_t>(next) * static_cast<size_t>(A)];
        double& cell = q[static_cast<size_t>(s) * static_cast<size_t>(A) + static_cast<size_t>(a)];
        cell += o.learning_rate * (static_cast<double>(r) + future - cell);
        updated[static_cast<size_t>(s)] = 1;
    };
    for (size_t i = 0; i < n; ++i) {
        update(state[i], c.discrete_actions[i], static_cast<double>(c.rewards[i]), states->state_of(&c.next_obs[i * d]),
               c.terminated[i] != 0);
    }
    Rng rng(o.seed, 1);
    std::vector<float> obs(d);
    std::vector<float> next(d);
    env->reset(o.seed, obs.data());
    int32_t s = states->state_of(obs.data());
    for (int64_t t = 0; t < o.q_steps; ++t) {
        const int32_t a = rng.uniform01() < o.epsilon ? static_cast<int32_t>(rng.below(static_cast<uint64_t>(A)))
                                                      : argmax_row(q, static_cast<size_t>(s), A);
        const StepResult r = env->step_discrete(a, next.data());
        const int32_t s2 = states->state_of(next.data());
        update(s, a, r.reward, s2, r.terminated);
        if (r.terminated || r.truncated) {
            env->reset(kSeedNone, obs.data());
            s = states->state_of(obs.data());
        } else {
            s = s2;
        }
        if ((t + 1) % 10000 == 0 || t + 1 == o.q_steps) {
            o.progress.report(ProgressReport{"tabular", t + 1, o.q_steps, 0, nullptr, nullptr, nullptr}, "Q-learning");
        }
    }
    for (size_t st = 0; st < S; ++st) {
        if (updated[st] != 0) table[st] = static_cast<float>(argmax_row(q, st, A));
    }
    return std::make_unique<TabularPolicy>(states, Space::discrete(A), shape.obs_dim, std::move(table));
}

}  // namespace pidail
