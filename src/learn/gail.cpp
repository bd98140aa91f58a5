#include "learn/gail.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/denormals.hpp"
#include "core/error.hpp"
#include "core/system_memory.hpp"
#include "learn/demo_checks.hpp"
#include "learn/ppo_trainer.hpp"
#include "nn/adam.hpp"

namespace pidail {

namespace {

// The generator replay's bound, as a rollout's (ppo.cpp): far beyond any tuned setting.
constexpr int64_t kMaxGenReplay = int64_t{1} << 26;

void check_reward_net(const RewardNetOptions& r, const char* name) {
    if (r.hidden.empty() || r.hidden.size() > 8) {
        fail(ErrorKind::invalid_argument, name, ".reward_net.network.n_hidden is ", r.hidden.size(),
             "; expected 1 .. 8");
    }
    for (size_t i = 0; i < r.hidden.size(); ++i) {
        if (r.hidden[i] < 1 || r.hidden[i] > (1 << 16)) {
            fail(ErrorKind::invalid_argument, name, ".reward_net.network.hidden[", i, "] is ", r.hidden[i],
                 "; expected 1 .. 65536");
        }
    }
}

int64_t replay_capacity(const GailOptions& o, int32_t copies) {
    return o.gen_replay_buffer_capacity > 0 ? o.gen_replay_buffer_capacity
                                            : static_cast<int64_t>(o.ppo.n_steps) * copies;
}

// One transition's stored values: obs, action, next obs (floats) and the end flag.
int64_t floats_per_transition(const Env& env) {
    return 2 * static_cast<int64_t>(env.obs_dim()) + env.action_space().size();
}

// The generator's transitions, the newest `capacity` of them, with the
// actions as the env received them (clipped to the bounds).
class GenReplay {
public:
    GenReplay(int64_t capacity, int32_t obs_dim, int32_t action_size)
        : capacity_(capacity), d_(static_cast<size_t>(obs_dim)), na_(static_cast<size_t>(action_size)) {
        obs_.resize(static_cast<size_t>(capacity) * d_);
        next_obs_.resize(obs_.size());
        actions_.resize(static_cast<size_t>(capacity) * na_);
        done_.resize(static_cast<size_t>(capacity));
    }

    void store(const float* obs, const float* action, const float* next_obs, bool done) {
        const auto i = static_cast<size_t>(next_);
        std::copy(obs, obs + d_, &obs_[i * d_]);
        std::copy(action, action + na_, &actions_[i * na_]);
        std::copy(next_obs, next_obs + d_, &next_obs_[i * d_]);
        done_[i] = done ? 1 : 0;
        next_ = (next_ + 1) % capacity_;
        size_ = std::min(size_ + 1, capacity_);
    }

    int64_t size() const { return size_; }
    template <class T>
    void write(const RewardFeatures& f, int64_t k, T* out) const {
        const auto i = static_cast<size_t>(k);
        f.write(&obs_[i * d_], &actions_[i * na_], &next_obs_[i * d_], done_[i] != 0, out);
    }

private:
    int64_t capacity_;
    size_t d_, na_;
    std::vector<float> obs_, next_obs_, actions_;
    std::vector<uint8_t> done_;
    int64_t next_ = 0;
    int64_t size_ = 0;
};

class Gail {
public:
    Gail(Env* env, VectorEnv* vec, const Dataset& demos, const GailOptions& o, const std::string& ppo_name)
        : o_(o),
          shape_(env != nullptr ? *env : vec->env(0)),
          demos_(demos),
          trainer_(env != nullptr ? PpoTrainer(*env, generator_options(o), ppo_name.c_str())
                                  : PpoTrainer(*vec, generator_options(o), ppo_name.c_str())),
          rng_(o.ppo.seed, 23),
          features_(shape_.obs_dim(), shape_.action_space(), o.reward_net.use_next_obs, o.reward_net.use_done),
          net_(features_, o.reward_net),
          adam_(net_.mlp().parameter_count(), disc_adam(o)),
          replay_(replay_capacity(o, vec != nullptr ? vec->size() : 1), shape_.obs_dim(),
                  shape_.action_space().size()) {
        net_.initialise(rng_);
        order_.resize(static_cast<size_t>(demos.size()));
        for (size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int64_t>(i);
        cursor_ = order_.size();  // shuffled before the first batch
        const auto b = static_cast<size_t>(o.demo_batch_size);
        labels_.assign(2 * b, 0.0f);
        std::fill(labels_.begin(), labels_.begin() + static_cast<std::ptrdiff_t>(b), 1.0f);
    }

    GailResult run() {
        while (!trainer_.finished()) {
            trainer_.collect();
            trainer_.relabel([this](const Rollout& r, std::vector<double>& rewards) { reward(r, rewards); });
            store(trainer_.rollout());
            DiscriminatorStats sum;
            for (int32_t k = 0; k < o_.n_disc_updates_per_round; ++k) {
                const DiscriminatorStats s = disc_step();
                sum.loss += s.loss;
                sum.accuracy += s.accuracy;
                sum.accuracy_expert += s.accuracy_expert;
                sum.accuracy_gen += s.accuracy_gen;
            }
            const auto n = static_cast<double>(o_.n_disc_updates_per_round);
            disc_ = DiscriminatorStats{sum.loss / n, sum.accuracy / n, sum.accuracy_expert / n, sum.accuracy_gen / n};
            trainer_.update();
            ++rounds_;
            report();
        }
        PpoResult p = trainer_.finish();
        GailResult out;
        out.policy = std::move(p.policy);
        out.curve = std::move(p.curve);
        out.disc = disc_;
        out.gen_reward = gen_reward_;
        out.env_steps = p.env_steps;
        out.rounds = rounds_;
        out.train_return = p.train_return;
        return out;
    }

private:
    static AdamOptions disc_adam(const GailOptions& o) {
        AdamOptions a;
        a.learning_rate = o.disc_learning_rate;
        a.max_grad_norm = o.disc_max_grad_norm;
        return a;
    }

    // The generator runs quietly: GAIL reports once a round for both.
    static PpoOptions generator_options(const GailOptions& o) {
        PpoOptions p = o.ppo;
        p.progress = Progress();
        return p;
    }

    // The action the env received in slot s (PpoTrainer keeps the unclipped sample).
    const float* env_action(const Rollout& r, size_t s) {
        const auto na = static_cast<size_t>(r.action_size);
        action_.assign(&r.actions[s * na], &r.actions[s * na] + na);
        const Space& space = shape_.action_space();
        if (space.kind == SpaceKind::box) {
            for (size_t j = 0; j < na; ++j) action_[j] = std::clamp(action_[j], space.low[j], space.high[j]);
        }
        return action_.data();
    }

    // softplus of the current discriminator's logits, without touching its
    // input statistics (imitation computes rewards in eval mode).
    void reward(const Rollout& r, std::vector<double>& rewards) {
        const auto d = static_cast<size_t>(r.obs_dim);
        std::vector<size_t> slots;
        for (int64_t s = 0; s < r.slots(); ++s) {
            if (r.valid[static_cast<size_t>(s)] != 0) slots.push_back(static_cast<size_t>(s));
        }
        x_.resize(features_.size(), static_cast<Eigen::Index>(slots.size()));
        for (size_t j = 0; j < slots.size(); ++j) {
            const size_t s = slots[j];
            features_.write(&r.raw_obs[s * d], env_action(r, s), &r.raw_next_obs[s * d],
                            r.ended(static_cast<int64_t>(s)), x_.col(static_cast<Eigen::Index>(j)).data());
        }
        const RewardNet::Matrix& z = net_.logits(x_);
        double sum = 0.0;
        for (size_t j = 0; j < slots.size(); ++j) {
            rewards[slots[j]] = softplus(static_cast<double>(z(0, static_cast<Eigen::Index>(j))));
            sum += rewards[slots[j]];
        }
        gen_reward_ = slots.empty() ? 0.0 : sum / static_cast<double>(slots.size());
    }

    void store(const Rollout& r) {
        const auto d = static_cast<size_t>(r.obs_dim);
        for (int64_t s = 0; s < r.slots(); ++s) {
            const auto i = static_cast<size_t>(s);
            if (r.valid[i] == 0) continue;
            replay_.store(&r.raw_obs[i * d], env_action(r, i), &r.raw_next_obs[i * d], r.ended(s));
        }
    }

    // The next demonstrated transition: epochs over the demonstrations in a
    // fresh shuffled order each, a batch never straddling two (PyTorch's
    // DataLoader with shuffle and drop_last, as imitation's loader is).
    void start_demo_batch() {
        if (cursor_ + static_cast<size_t>(o_.demo_batch_size) <= order_.size()) return;
        for (size_t i = order_.size(); i > 1; --i) std::swap(order_[i - 1], order_[rng_.below(i)]);
        cursor_ = 0;
    }

    void write_demo(int64_t k, float* out) const {
        const DatasetColumns& c = demos_.columns();
        const DatasetShape& s = demos_.shape();
        const auto i = static_cast<size_t>(k);
        const auto d = static_cast<size_t>(s.obs_dim);
        float index = 0.0f;
        const float* action = nullptr;
        if (s.kind == ActionKind::discrete) {
            index = static_cast<float>(c.discrete_actions[i]);
            action = &index;
        } else {
            action = &c.continuous_actions[i * static_cast<size_t>(s.action_dim)];
        }
        features_.write(&c.obs[i * d], action, &c.next_obs[i * d], c.terminated[i] != 0 || c.truncated[i] != 0, out);
    }

    DiscriminatorStats disc_step() {
        const FlushDenormals fast_tiny_values;
        const Eigen::Index b = o_.demo_batch_size;
        x_.resize(features_.size(), 2 * b);
        start_demo_batch();
        for (Eigen::Index j = 0; j < b; ++j) write_demo(order_[cursor_++], x_.col(j).data());
        for (Eigen::Index j = 0; j < b; ++j) {
            const auto k = static_cast<int64_t>(rng_.below(static_cast<uint64_t>(replay_.size())));
            replay_.write(features_, k, x_.col(b + j).data());
        }
        DiscriminatorStats s;
        s.loss = net_.loss_and_gradients(x_, labels_);
        if (!std::isfinite(s.loss)) {
            fail(ErrorKind::numeric, "the discriminator's loss became ", s.loss, " after ", trainer_.env_steps(),
                 " steps (try a smaller disc learning_rate or normalize_input)");
        }
        adam_.step(net_.mlp().parameters(), net_.mlp().gradients());
        // imitation's counting: a logit below 0 predicts the generator.
        const auto& z = net_.last_logits();
        int64_t expert_right = 0;
        int64_t gen_right = 0;
        for (Eigen::Index j = 0; j < b; ++j) {
            if (!(z(0, j) < 0.0f)) ++expert_right;
            if (z(0, b + j) < 0.0f) ++gen_right;
        }
        s.accuracy_expert = static_cast<double>(expert_right) / static_cast<double>(b);
        s.accuracy_gen = static_cast<double>(gen_right) / static_cast<double>(b);
        s.accuracy = 0.5 * (s.accuracy_expert + s.accuracy_gen);
        return s;
    }

    void report() {
        if (!o_.ppo.progress.enabled()) return;
        static const char* const names[11] = {"disc_loss",  "disc_acc",     "disc_acc_expert", "disc_acc_gen",
                                              "gen_reward", "policy_loss",  "value_loss",      "entropy_loss",
                                              "approx_kl",  "train_return", "eval_return"};
        const PpoLossTerms& l = trainer_.last_loss();
        const bool evaluated = trainer_.evaluated_now();
        const double metrics[11] = {disc_.loss,
                                    disc_.accuracy,
                                    disc_.accuracy_expert,
                                    disc_.accuracy_gen,
                                    gen_reward_,
                                    l.policy,
                                    l.value,
                                    l.entropy,
                                    l.approx_kl,
                                    trainer_.train_return(),
                                    evaluated ? trainer_.curve().mean_returns.back() : std::nan("")};
        const int64_t done = std::min(trainer_.env_steps(), o_.ppo.total_steps);
        o_.ppo.progress.report(ProgressReport{"gail", done, o_.ppo.total_steps, evaluated ? 11 : 10, names, metrics,
                                              trainer_.evaluated_policy()},
                               "GAIL");
    }

    const GailOptions& o_;
    const Env& shape_;
    const Dataset& demos_;
    PpoTrainer trainer_;
    Rng rng_;
    RewardFeatures features_;
    RewardNet net_;
    Adam adam_;
    GenReplay replay_;
    std::vector<int64_t> order_;
    size_t cursor_ = 0;
    std::vector<float> labels_;
    std::vector<float> action_;
    RewardNet::Matrix x_;
    DiscriminatorStats disc_;
    double gen_reward_ = 0.0;
    int64_t rounds_ = 0;
};

std::string ppo_name(const char* name) {
    return std::string(name) + ".ppo";
}

}  // namespace

void check_gail_options(const Env& env, int32_t copies, const GailOptions& o, const char* name) {
    check_ppo_options(o.ppo, env, copies, ppo_name(name).c_str());
    check_reward_net(o.reward_net, name);
    if (o.demo_batch_size < 1 || o.demo_batch_size > (1 << 24)) {
        fail(ErrorKind::invalid_argument, name, ".demo_batch_size is ", o.demo_batch_size, "; expected 1 .. 2^24");
    }
    if (o.n_disc_updates_per_round < 1 || o.n_disc_updates_per_round > 1000000) {
        fail(ErrorKind::invalid_argument, name, ".n_disc_updates_per_round is ", o.n_disc_updates_per_round,
             "; expected 1 .. 1000000");
    }
    if (!(std::isfinite(o.disc_learning_rate) && o.disc_learning_rate > 0.0)) {
        fail(ErrorKind::invalid_argument, name, ".disc_learning_rate is ", o.disc_learning_rate, "; expected > 0");
    }
    if (!(std::isfinite(o.disc_max_grad_norm) && o.disc_max_grad_norm >= 0.0)) {
        fail(ErrorKind::invalid_argument, name, ".disc_max_grad_norm is ", o.disc_max_grad_norm,
             "; expected >= 0 (0: no clipping)");
    }
    if (o.gen_replay_buffer_capacity < 0 || o.gen_replay_buffer_capacity > kMaxGenReplay) {
        fail(ErrorKind::invalid_argument, name, ".gen_replay_buffer_capacity is ", o.gen_replay_buffer_capacity,
             "; expected 0 (one rollout) .. 2^26");
    }
    const double bytes =
        static_cast<double>(replay_capacity(o, copies)) * (4.0 * static_cast<double>(floats_per_transition(env)) + 1.0);
    if (bytes > static_cast<double>(default_memory_limit())) {
        fail(ErrorKind::out_of_memory, name, ".gen_replay_buffer_capacity is ", replay_capacity(o, copies), ": ",
             bytes / 1e9, " GB (more than half the physical memory)");
    }
    check_network_size([&] {
        std::vector<int32_t> sizes{
            RewardFeatures(env.obs_dim(), env.action_space(), o.reward_net.use_next_obs, o.reward_net.use_done).size()};
        sizes.insert(sizes.end(), o.reward_net.hidden.begin(), o.reward_net.hidden.end());
        sizes.push_back(1);
        return sizes;
    }());
}

void check_gail(const Env& env, int32_t copies, const Dataset& demos, const GailOptions& o, const char* name) {
    check_gail_options(env, copies, o, name);
    check_demos_fit(env, demos, "GAIL");
    const int64_t n = demos.size();
    const int64_t most = std::min<int64_t>(n, int64_t{1} << 24);
    if (o.demo_batch_size > most) {
        fail(ErrorKind::invalid_argument, name, ".demo_batch_size is ", o.demo_batch_size, "; expected 1 .. ", most,
             " (the demonstrations hold ", n, " transitions)");
    }
}

GailResult train_gail(Env& env, const Dataset& demos, const GailOptions& options, const char* name) {
    check_gail(env, 1, demos, options, name);
    Gail g(&env, nullptr, demos, options, ppo_name(name));
    return g.run();
}

GailResult train_gail(VectorEnv& vec, const Dataset& demos, const GailOptions& options, const char* name) {
    check_gail(vec.env(0), vec.size(), demos, options, name);
    Gail g(nullptr, &vec, demos, options, ppo_name(name));
    return g.run();
}

}  // namespace pidail
