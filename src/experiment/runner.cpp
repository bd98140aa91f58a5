#include "experiment/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "cluster/clustering.hpp"
#include "core/error.hpp"
#include "demo/collect.hpp"
#include "demo/experts.hpp"
#include "env/registry.hpp"
#include "learn/bc.hpp"
#include "learn/evaluate.hpp"
#include "learn/fitted_q.hpp"
#include "learn/gail.hpp"
#include "learn/policy_file.hpp"
#include "learn/q_learner.hpp"
#include "nn/mlp.hpp"

namespace pidail {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

// Seeds are spread so that no two seeds' or demonstrators' episodes share
// reset seeds.
constexpr uint64_t kSeedStride = 1000003;
constexpr uint64_t kDemonstratorStride = 100003;
// The final evaluation's episodes are not the curve's.
constexpr uint64_t kFinalEvalOffset = 1000000;

const char* options_of(const ExperimentConfig& c) {
    return c.env_options.empty() ? nullptr : c.env_options.c_str();
}

// Runs `make`, prefixing any error's message with the configuration field it concerns.
template <class Make>
auto with_field(const std::string& field, const Make& make) {
    try {
        return make();
    } catch (const Error& e) {
        fail(e.kind(), field, ": ", e.what());
    }
}

std::unique_ptr<Env> env_of(const ExperimentConfig& c) {
    return with_field("config.env", [&] { return make_env(c.env_id, options_of(c)); });
}

class Experiment {
public:
    Experiment(const ExperimentConfig& c, const Progress& progress)
        : c_(c), outer_(progress), env_(env_of(c)), eval_env_(env_of(c)) {
        if (c.learner.kind == LearnerConfig::Kind::gail && c.learner.copies > 1) {
            std::vector<std::unique_ptr<Env>> copies;
            for (int32_t i = 0; i < c.learner.copies; ++i) copies.push_back(env_of(c));
            copies_ = std::make_unique<VectorEnv>(std::move(copies), 1);
        }
        for (size_t i = 0; i < c.demonstrators.size(); ++i) {
            const std::string field = "config.demonstrators[" + std::to_string(i) + "]";
            const DemonstratorConfig& d = c.demonstrators[i];
            policies_.push_back(with_field(field + ".policy", [&] {
                return d.policy == "expert"
                           ? make_expert_for(c.env_id, *env_, d.options.empty() ? nullptr : d.options.c_str())
                           : load_policy(d.policy);
            }));
            with_field(field + ".noise", [&] {
                check_noise(d.noise, env_->action_space(), "noise");
                return 0;
            });
            with_field(field + ".policy", [&] {
                check_policy_fits(*policies_.back(), *env_);
                return 0;
            });
        }
        with_field("config.learner", [&] {
            check_learner_fits_env();
            return 0;
        });
        with_field("config.learner.hidden", [&] {
            for (const std::vector<int32_t>& sizes : network_sizes()) check_network_size(sizes);
            return 0;
        });
        r_.config = c;
        r_.planned = static_cast<int64_t>(c.seeds.size() * (1 + c.clusterers.size() * c.pruners.size()));
    }

    ExperimentResults run() {
        const Clock::time_point start = Clock::now();
        try {
            for (const uint64_t seed : c_.seeds) run_seed(seed);
            r_.complete = true;
        } catch (const Error& e) {
            if (e.kind() != ErrorKind::cancelled) throw;
        }
        r_.seconds = seconds_since(start);
        return std::move(r_);
    }

private:
    // What training would refuse, found before the first run: a value
    // learner on an env it cannot act in, and a network too large to
    // allocate.
    void check_learner_fits_env() const {
        const LearnerConfig& l = c_.learner;
        if (l.kind == LearnerConfig::Kind::dqfd) check_q_learner(*env_, nullptr, l.dqfd, "learner");
        if (l.kind == LearnerConfig::Kind::sqil) {
            if (env_->action_space().kind == SpaceKind::box) {
                fail(ErrorKind::invalid_argument, "kind is \"sqil\" (discrete actions) but the env's actions are ",
                     env_->action_space().describe(), "; use \"sqil_sac\" for box actions");
            }
            check_q_learner(*env_, nullptr, l.sqil, "learner");
        }
        if (l.kind == LearnerConfig::Kind::sqil_sac) {
            check_sqil_sac_options(l.sqil_sac, "learner");
            check_sac_options(l.sqil_sac, "learner");
            check_off_policy_options(l.sqil_sac, "learner");
            if (env_->action_space().kind != SpaceKind::box) {
                fail(ErrorKind::invalid_argument, "kind is \"sqil_sac\" (box actions) but the env's actions are ",
                     env_->action_space().describe(), "; use \"sqil\" for discrete actions");
            }
        }
        if (l.kind == LearnerConfig::Kind::gail) check_gail_options(*env_, l.copies, l.gail, "learner");
    }
    // The learner's networks as layer sizes: the policy's, and for SAC's
    // kind the critic's too (the actor outputs a mean and a log-std per
    // action; a critic reads the observation and the action). GAIL's
    // discriminator is check_gail_options'.
    std::vector<std::vector<int32_t>> network_sizes() const {
        const LearnerConfig& l = c_.learner;
        const std::vector<int32_t>& hidden = l.kind == LearnerConfig::Kind::bc         ? l.bc.hidden
                                             : l.kind == LearnerConfig::Kind::dqfd     ? l.dqfd.hidden
                                             : l.kind == LearnerConfig::Kind::sqil     ? l.sqil.hidden
                                             : l.kind == LearnerConfig::Kind::sqil_sac ? l.sqil_sac.hidden
                                                                                       : l.gail.ppo.policy_hidden;
        const Space& actions = env_->action_space();
        const int32_t outputs = actions.kind == SpaceKind::discrete ? static_cast<int32_t>(actions.n) : actions.dim;
        auto network = [&](int32_t inputs, int32_t out) {
            std::vector<int32_t> sizes{inputs};
            sizes.insert(sizes.end(), hidden.begin(), hidden.end());
            sizes.push_back(out);
            return sizes;
        };
        if (l.kind == LearnerConfig::Kind::sqil_sac) {
            return {network(env_->obs_dim(), 2 * outputs), network(env_->obs_dim() + outputs, 1)};
        }
        return {network(env_->obs_dim(), outputs)};
    }

    void report() const {
        outer_.report(ProgressReport{"experiment", static_cast<int64_t>(r_.runs.size()), r_.planned, 0, nullptr,
                                     nullptr, nullptr},
                      "the experiment");
    }

    Dataset demonstrations(uint64_t seed) {
        auto one = [&](size_t i) {
            const DemonstratorConfig& d = c_.demonstrators[i];
            NoiseOptions noise = d.noise;
            noise.seed = d.noise.seed + seed;
            const uint64_t first = d.seed + seed * kSeedStride + i * kDemonstratorStride;
            const std::string name = "config.demonstrators[" + std::to_string(i) + "].noise";
            return collect(*env_, *policies_[i], noise, d.episodes, first, static_cast<int32_t>(i), Progress(),
                           name.c_str());
        };
        Dataset all = one(0);
        for (size_t i = 1; i < c_.demonstrators.size(); ++i) all.append(one(i));
        return all;
    }

    void run_seed(uint64_t seed) {
        Clock::time_point start = Clock::now();
        const Dataset demos = demonstrations(seed);
        RunRecord base = train("", "", seed, demos, demos);
        base.seconds = seconds_since(start);
        finish(std::move(base));
        const StridedPoints obs = demos.observations();
        for (const ClustererConfig& k : c_.clusterers) {
            const Clock::time_point cluster_start = Clock::now();
            const Clustering groups = cluster(k, obs, seed);
            const double cluster_seconds = seconds_since(cluster_start);
            for (const PrunerConfig& p : c_.pruners) {
                start = Clock::now();
                PruneOptions o = p.options;
                if (p.fitted_q_steps > 0) o.values = fitted_q_action_values(p.fitted_q_steps, seed);
                const PruneReport report = prune(demos, groups.labels().data(), groups.labels().size(), o, "pruner");
                const Dataset kept = demos.select(report.keep.data(), report.keep.size());
                RunRecord run = train(k.name, p.name, seed, demos, kept);
                run.quality = prune_quality(report, demos);
                run.seconds = seconds_since(start) + cluster_seconds;
                finish(std::move(run));
            }
        }
    }

    Clustering cluster(const ClustererConfig& k, const StridedPoints& obs, uint64_t seed) const {
        if (k.kind == ClustererConfig::Kind::kmeans) {
            KMeansOptions o = k.kmeans;
            o.seed = seed;
            o.k = static_cast<int32_t>(std::min<int64_t>(o.k, obs.rows));
            return Clustering::fit_kmeans(obs, o, k.standardize, "clusterer");
        }
        CutRequest cut = k.cut;
        if (cut.n_clusters > obs.rows) cut.n_clusters = obs.rows;
        return Clustering::fit_agglomerative(obs, k.agglomerative, k.standardize, cut, "clusterer");
    }

    void finish(RunRecord run) {
        r_.runs.push_back(std::move(run));
        report();
    }

    // Trains the learner on `data` (of `all`), records its curve and final score.
    RunRecord train(const std::string& clusterer, const std::string& pruner, uint64_t seed, const Dataset& all,
                    const Dataset& data) {
        RunRecord r;
        r.clusterer = clusterer;
        r.pruner = pruner;
        r.seed = seed;
        r.transitions = all.size();
        r.kept = data.size();
        if (data.size() == 0) {
            r.final_return = r.best_return = r.auc = std::nan("");
            return r;
        }
        // Inner reports keep the terminal alive and carry a cancel through.
        const Progress inner([this](const ProgressReport&) {
            report();
            return true;
        });
        const EvaluationConfig& e = c_.evaluation;
        std::unique_ptr<Policy> policy;
        if (c_.learner.kind == LearnerConfig::Kind::bc) {
            BcOptions o = c_.learner.bc;
            o.seed = seed;
            o.eval_env = eval_env_.get();
            o.eval_episodes = e.episodes;
            o.eval_every = static_cast<int32_t>(std::min<int64_t>(e.every, INT32_MAX));
            o.eval_seed = e.seed;
            o.progress = Progress([&](const ProgressReport& p) {
                if (p.n_metrics > 1) {
                    r.curve.steps.push_back(p.done);
                    r.curve.mean_returns.push_back(p.metric_values[1]);
                }
                report();
                return true;
            });
            policy = train_bc(data, o, "learner");
        } else if (c_.learner.kind == LearnerConfig::Kind::sqil_sac) {
            SqilSacOptions o = c_.learner.sqil_sac;
            o.seed = seed;
            o.eval_env = eval_env_.get();
            o.eval_episodes = e.episodes;
            o.eval_every = e.every;
            o.eval_seed = e.seed;
            o.progress = inner;
            SacResult t = train_sqil_sac(*env_, data, o, "learner");
            r.curve = t.curve;
            policy = std::move(t.policy);
        } else if (c_.learner.kind == LearnerConfig::Kind::gail) {
            GailOptions o = c_.learner.gail;
            o.ppo.seed = seed;
            o.ppo.eval_env = eval_env_.get();
            o.ppo.eval_episodes = e.episodes;
            o.ppo.eval_every = e.every;
            o.ppo.eval_seed = e.seed;
            o.ppo.progress = inner;
            // demo_batch_size is at most the demonstrations: pruning may leave fewer.
            o.demo_batch_size = static_cast<int32_t>(std::min<int64_t>(o.demo_batch_size, data.size()));
            GailResult t =
                copies_ != nullptr ? train_gail(*copies_, data, o, "learner") : train_gail(*env_, data, o, "learner");
            r.curve = t.curve;
            policy = std::move(t.policy);
        } else {
            QLearnerOptions* q = nullptr;
            DqfdOptions dq = c_.learner.dqfd;
            SqilOptions sq = c_.learner.sqil;
            q = c_.learner.kind == LearnerConfig::Kind::dqfd ? static_cast<QLearnerOptions*>(&dq)
                                                             : static_cast<QLearnerOptions*>(&sq);
            q->seed = seed;
            q->eval_env = eval_env_.get();
            q->eval_episodes = e.episodes;
            q->eval_every = e.every;
            q->eval_seed = e.seed;
            q->progress = inner;
            QTrainingResult t = c_.learner.kind == LearnerConfig::Kind::dqfd ? train_dqfd(*env_, &data, dq, "learner")
                                                                             : train_sqil(*env_, data, sq, "learner");
            r.curve = t.curve;
            policy = std::move(t.policy);
        }
        const EvalResult last = evaluate(*policy, *eval_env_, e.final_episodes, e.seed + kFinalEvalOffset);
        r.final_return = last.mean_return;
        r.final_stderr = last.stderr_return;
        const std::vector<double>& v = r.curve.mean_returns;
        r.best_return = v.empty() ? last.mean_return : *std::max_element(v.begin(), v.end());
        r.auc = v.empty() ? last.mean_return : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
        return r;
    }

    const ExperimentConfig& c_;
    Progress outer_;  // a copy: validate_experiment passes a temporary
    std::unique_ptr<Env> env_;
    std::unique_ptr<Env> eval_env_;
    std::unique_ptr<VectorEnv> copies_;  // GAIL's env copies, when more than one
    std::vector<std::unique_ptr<Policy>> policies_;
    ExperimentResults r_;
};

}  // namespace

void validate_experiment(const ExperimentConfig& config) {
    const Experiment check(config, Progress());
}

ExperimentResults run_experiment(const ExperimentConfig& config, const Progress& progress) {
    Experiment e(config, progress);
    return e.run();
}

}  // namespace pidail
