#include "experiment/config.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <map>
#include <set>

#include "core/bounded_json.hpp"
#include "core/error.hpp"
#include "learn/fitted_q.hpp"

namespace pidail {

namespace {

using nlohmann::json;

// A real config is a few kilobytes and nests four or five levels; these
// bounds leave a wide margin and keep a hostile file from taking the memory
// or the stack (see core/bounded_json.hpp).
constexpr size_t kMaxConfigBytes = size_t{4} << 20;
constexpr int kMaxConfigDepth = 32;

const char* metric_key(Metric m) {
    switch (m) {
        case Metric::l2: return "l2";
        case Metric::l1: return "l1";
        case Metric::cosine: return "cosine";
    }
    return "l2";
}

const char* linkage_key(Linkage l) {
    switch (l) {
        case Linkage::single: return "single";
        case Linkage::complete: return "complete";
        case Linkage::average: return "average";
        case Linkage::ward: return "ward";
    }
    return "average";
}

// One JSON object being read: typed getters that check ranges and name the
// path, and a final check that no field was misspelt.
class Fields {
public:
    Fields(const json& j, std::string path) : j_(j), path_(std::move(path)) {
        if (!j.is_object())
            fail(ErrorKind::invalid_argument, where(""), " is ", describe_json(j), "; expected an object");
    }
    ~Fields() = default;
    Fields(const Fields&) = delete;
    Fields& operator=(const Fields&) = delete;

    std::string where(const std::string& key) const { return key.empty() ? path_ : path_ + "." + key; }
    bool has(const std::string& key) const { return j_.contains(key); }
    const json& raw(const std::string& key) {
        seen_.insert(key);
        return j_.at(key);
    }

    void number(const std::string& key, double& out, double lo, double hi) {
        if (!has(key)) return;
        const json& v = raw(key);
        if (!v.is_number() || !(v.get<double>() >= lo && v.get<double>() <= hi)) {
            fail(ErrorKind::invalid_argument, where(key), " is ", describe_json(v), "; expected a number ", lo, " .. ",
                 hi);
        }
        out = v.get<double>();
    }
    template <class Int>
    void integer(const std::string& key, Int& out, int64_t lo, int64_t hi) {
        if (!has(key)) return;
        const json& v = raw(key);
        if (!v.is_number_integer() || v.get<int64_t>() < lo || v.get<int64_t>() > hi) {
            fail(ErrorKind::invalid_argument, where(key), " is ", describe_json(v), "; expected an integer ", lo,
                 " .. ", hi);
        }
        out = static_cast<Int>(v.get<int64_t>());
    }
    void seed(const std::string& key, uint64_t& out) {
        if (!has(key)) return;
        const json& v = raw(key);
        if (!v.is_number_unsigned() || v.get<uint64_t>() >= (uint64_t{1} << 53)) {
            fail(ErrorKind::invalid_argument, where(key), " is ", describe_json(v),
                 "; expected an integer 0 .. 2^53 - 1");
        }
        out = v.get<uint64_t>();
    }
    void boolean(const std::string& key, bool& out) {
        if (!has(key)) return;
        const json& v = raw(key);
        if (!v.is_boolean())
            fail(ErrorKind::invalid_argument, where(key), " is ", describe_json(v), "; expected true or false");
        out = v.get<bool>();
    }
    void text(const std::string& key, std::string& out) {
        if (!has(key)) return;
        const json& v = raw(key);
        if (!v.is_string())
            fail(ErrorKind::invalid_argument, where(key), " is ", describe_json(v), "; expected a string");
        out = v.get<std::string>();
    }
    template <class E>
    void choice(const std::string& key, E& out, const std::map<std::string, E>& names) {
        if (!has(key)) return;
        const json& v = raw(key);
        std::string list;
        for (const auto& [name, value] : names) list += (list.empty() ? "" : ", ") + name;
        if (!v.is_string() || names.count(v.get<std::string>()) == 0) {
            fail(ErrorKind::invalid_argument, where(key), " is ", describe_json(v), "; expected one of ", list);
        }
        out = names.at(v.get<std::string>());
    }
    void hidden(const std::string& key, std::vector<int32_t>& out) {
        if (!has(key)) return;
        const json& v = raw(key);
        if (!v.is_array() || v.empty() || v.size() > 8) {
            fail(ErrorKind::invalid_argument, where(key), " is ", describe_json(v), "; expected 1 .. 8 layer widths");
        }
        out.clear();
        for (size_t i = 0; i < v.size(); ++i) {
            if (!v[i].is_number_integer() || v[i].get<int64_t>() < 1 || v[i].get<int64_t>() > (1 << 16)) {
                fail(ErrorKind::invalid_argument, where(key), "[", i, "] is ", describe_json(v[i]),
                     "; expected 1 .. 65536");
            }
            out.push_back(static_cast<int32_t>(v[i].get<int64_t>()));
        }
    }
    // Every field read; anything else is a misspelling or a field of another kind.
    void done() const {
        for (auto it = j_.begin(); it != j_.end(); ++it) {
            if (seen_.count(it.key()) == 0) {
                fail(ErrorKind::invalid_argument, where(it.key()), " is not a field here");
            }
        }
    }

private:
    const json& j_;
    std::string path_;
    std::set<std::string> seen_;
};

void read_noise(Fields& f, NoiseOptions& n) {
    f.choice<NoiseKind>("kind", n.kind,
                        {{"none", NoiseKind::none},
                         {"epsilon", NoiseKind::epsilon},
                         {"gaussian", NoiseKind::gaussian},
                         {"indecisive", NoiseKind::indecisive}});
    f.number("epsilon", n.epsilon, 0.0, 1.0);
    f.number("sigma", n.sigma, 0.0, 1e6);
    f.number("deviation_norm", n.deviation_norm, 0.0, 1e6);
    f.integer("regions", n.regions, 1, 1 << 16);
    f.number("region_fraction", n.region_fraction, 0.0, 1.0);
    f.integer("region_episodes", n.region_episodes, 1, 100000);
    f.seed("seed", n.seed);
    f.done();
}

DemonstratorConfig read_demonstrator(const json& j, const std::string& path) {
    DemonstratorConfig d;
    Fields f(j, path);
    f.text("policy", d.policy);
    f.text("options", d.options);
    if (!d.options.empty() && d.policy != "expert") {
        fail(ErrorKind::invalid_argument, f.where("options"), " is set but ", f.where("policy"), " is \"", d.policy,
             "\"; options are for the built-in expert");
    }
    f.integer("episodes", d.episodes, 1, 1000000);
    f.seed("seed", d.seed);
    if (f.has("noise")) {
        Fields n(f.raw("noise"), f.where("noise"));
        read_noise(n, d.noise);
    }
    f.done();
    return d;
}

ClustererConfig read_clusterer(const json& j, const std::string& path) {
    ClustererConfig c;
    Fields f(j, path);
    f.text("name", c.name);
    f.choice<ClustererConfig::Kind>(
        "kind", c.kind,
        {{"kmeans", ClustererConfig::Kind::kmeans}, {"agglomerative", ClustererConfig::Kind::agglomerative}});
    f.boolean("standardize", c.standardize);
    c.kmeans.k = 50;
    c.kmeans.n_init = 1;
    if (c.kind == ClustererConfig::Kind::kmeans) {
        f.integer("k", c.kmeans.k, 1, 1 << 24);
        f.integer("n_init", c.kmeans.n_init, 1, 1000);
        f.integer("max_iter", c.kmeans.max_iter, 1, 1 << 20);
        f.number("tol", c.kmeans.tol, 0.0, 1.0);
        if (c.name.empty()) c.name = "k-means k=" + std::to_string(c.kmeans.k);
    } else {
        c.agglomerative.linkage = Linkage::average;
        c.cut.n_clusters = 50;
        f.choice<Linkage>("linkage", c.agglomerative.linkage,
                          {{"single", Linkage::single},
                           {"complete", Linkage::complete},
                           {"average", Linkage::average},
                           {"ward", Linkage::ward}});
        f.choice<Metric>("metric", c.agglomerative.metric,
                         {{"l2", Metric::l2}, {"l1", Metric::l1}, {"cosine", Metric::cosine}});
        if (c.agglomerative.linkage == Linkage::ward && c.agglomerative.metric != Metric::l2) {
            fail(ErrorKind::invalid_argument, f.where("metric"), " is \"", metric_key(c.agglomerative.metric),
                 "\" but Ward linkage is defined for \"l2\" only; use \"l2\" or another linkage");
        }
        if (f.has("distance_threshold")) {
            c.cut.n_clusters = 0;
            f.number("distance_threshold", c.cut.distance_threshold, 1e-300, 1e300);
            if (f.has("n_clusters")) {
                fail(ErrorKind::invalid_argument, f.where("n_clusters"), " and ", f.where("distance_threshold"),
                     " are both set; give one");
            }
        } else {
            f.integer("n_clusters", c.cut.n_clusters, 1, int64_t{1} << 40);
        }
        if (c.name.empty()) {
            c.name = std::string("agglomerative ") + linkage_key(c.agglomerative.linkage) + " " +
                     (c.cut.n_clusters > 0 ? "n=" + std::to_string(c.cut.n_clusters) : "threshold");
        }
    }
    f.done();
    return c;
}

const std::map<std::string, PruneMethod>& prune_methods() {
    static const std::map<std::string, PruneMethod> methods{{"group_dispersion", PruneMethod::group_dispersion},
                                                            {"outcome_dispersion", PruneMethod::outcome_dispersion},
                                                            {"action_value", PruneMethod::action_value},
                                                            {"action_frequency", PruneMethod::action_frequency}};
    return methods;
}

PrunerConfig read_pruner(const json& j, const std::string& path) {
    PrunerConfig p;
    Fields f(j, path);
    f.text("name", p.name);
    f.choice<PruneMethod>("method", p.options.method, prune_methods());
    f.choice<Dispersion>("measure", p.options.measure,
                         {{"variance", Dispersion::variance}, {"entropy", Dispersion::entropy}});
    if (f.has("percentile")) {
        fail(ErrorKind::invalid_argument, f.where("percentile"),
             " was split in pidail 0.2: use remove_above_percentile (group and outcome dispersion), keep_percent "
             "(action value and frequency), or \"threshold\": \"otsu\" for the automatic cut");
    }
    f.choice<Threshold>("threshold", p.options.threshold,
                        {{"percentile", Threshold::percentile}, {"otsu", Threshold::otsu}});
    f.number("remove_above_percentile", p.options.remove_above_percentile, 0.0, 100.0);
    f.number("keep_percent", p.options.keep_percent, 0.0, 100.0);
    f.integer("horizon", p.options.horizon, 1, 1 << 20);
    f.integer("min_group_size", p.options.min_group_size, 1, int64_t{1} << 40);
    f.number("gamma", p.options.gamma, 0.0, 1.0);
    f.number("gate_percentile", p.options.gate_percentile, 0.0, 100.0);
    std::string source = "returns";
    f.text("value_source", source);
    if (source != "returns" && source != "fitted_q") {
        fail(ErrorKind::invalid_argument, f.where("value_source"), " is \"", source,
             "\"; expected returns or fitted_q");
    }
    if (source == "fitted_q") {
        p.fitted_q_steps = FittedQOptions{}.steps;
        f.integer("fitted_q_steps", p.fitted_q_steps, 1, int64_t{1} << 40);
    }
    if (p.name.empty()) {
        for (const auto& [name, method] : prune_methods()) {
            if (method == p.options.method) p.name = name;
        }
    }
    f.done();
    return p;
}

void read_eval(Fields& f, EvaluationConfig& e, bool per_epoch) {
    e.every = per_epoch ? 1 : 5000;
    f.integer("episodes", e.episodes, 1, 100000);
    f.integer("every", e.every, 1, int64_t{1} << 40);
    f.integer("final_episodes", e.final_episodes, 1, 100000);
    f.seed("seed", e.seed);
    f.done();
}

// The fields every off-policy learner (DQfD, SQIL, continuous SQIL) shares.
void read_off_policy_fields(Fields& f, OffPolicyOptions& o, const std::map<std::string, Activation>& activations) {
    f.hidden("hidden", o.hidden);
    f.choice<Activation>("activation", o.activation, activations);
    f.integer("total_steps", o.total_steps, 0, int64_t{1} << 40);
    f.integer("batch_size", o.batch_size, 2, 1 << 16);
    f.number("learning_rate", o.learning_rate, 1e-12, 10.0);
    f.number("gamma", o.gamma, 0.0, 1.0);
}

LearnerConfig read_learner(const json& j, const std::string& path) {
    LearnerConfig l;
    Fields f(j, path);
    f.choice<LearnerConfig::Kind>("kind", l.kind,
                                  {{"bc", LearnerConfig::Kind::bc},
                                   {"dqfd", LearnerConfig::Kind::dqfd},
                                   {"sqil", LearnerConfig::Kind::sqil},
                                   {"sqil_sac", LearnerConfig::Kind::sqil_sac},
                                   {"gail", LearnerConfig::Kind::gail}});
    const std::map<std::string, Activation> activations{{"tanh", Activation::tanh}, {"relu", Activation::relu}};
    if (l.kind == LearnerConfig::Kind::sqil_sac) {
        SqilSacOptions& s = l.sqil_sac;
        read_off_policy_fields(f, s, activations);
        f.integer("buffer_size", s.buffer_size, 1, int64_t{1} << 32);
        f.number("tau", s.target_tau, 1e-12, 1.0);
        f.integer("train_every", s.train_every, 1, 1 << 20);
        f.integer("learning_starts", s.learning_starts, 0, int64_t{1} << 40);
        f.integer("gradient_steps", s.gradient_steps, 1, 10000);
        f.number("demo_fraction", s.demo_fraction, 1e-9, 1.0 - 1e-9);
    } else if (l.kind == LearnerConfig::Kind::gail) {
        // The preset first: the other fields change it.
        f.text("preset", l.gail_preset);
        try {
            l.gail = gail_preset(l.gail_preset);
        } catch (const Error& e) {
            fail(ErrorKind::invalid_argument, f.where("preset"), ": ", e.what());
        }
        GailOptions& g = l.gail;
        PpoOptions& p = g.ppo;
        f.integer("copies", l.copies, 1, 256);
        if (f.has("hidden")) {
            f.hidden("hidden", p.policy_hidden);
            p.value_hidden = p.policy_hidden;  // the actor's and the critic's, as one field
        }
        f.integer("total_steps", p.total_steps, 1, int64_t{1} << 40);
        f.integer("n_steps", p.n_steps, 1, 1 << 20);
        f.integer("batch_size", p.batch_size, 1, 1 << 20);
        f.integer("n_epochs", p.n_epochs, 1, 10000);
        f.number("learning_rate", p.learning_rate, 1e-12, 10.0);
        f.number("gamma", p.gamma, 0.0, 1.0);
        f.number("gae_lambda", p.gae_lambda, 0.0, 1.0);
        f.number("ent_coef", p.ent_coef, 0.0, 1e6);
        f.number("clip_range", p.clip_range, 1e-9, 1e6);
        f.boolean("normalize_observations", p.normalize_observations);
        f.hidden("reward_hidden", g.reward_net.hidden);
        f.integer("demo_batch_size", g.demo_batch_size, 1, 1 << 24);
        f.integer("n_disc_updates_per_round", g.n_disc_updates_per_round, 1, 1000000);
        f.number("disc_learning_rate", g.disc_learning_rate, 1e-12, 10.0);
        f.integer("gen_replay_buffer_capacity", g.gen_replay_buffer_capacity, 0, int64_t{1} << 26);
    } else if (l.kind == LearnerConfig::Kind::bc) {
        BcOptions& b = l.bc;
        f.hidden("hidden", b.hidden);
        f.choice<Activation>("activation", b.activation, activations);
        f.integer("epochs", b.epochs, 1, 1000000);
        f.integer("batch_size", b.batch_size, 1, 1 << 20);
        f.number("learning_rate", b.learning_rate, 1e-12, 10.0);
        f.number("ent_weight", b.ent_weight, 0.0, 1e6);
        f.number("l2_weight", b.l2_weight, 0.0, 1e6);
        f.boolean("normalize_observations", b.normalize_observations);
    } else {
        QLearnerOptions& q = l.kind == LearnerConfig::Kind::dqfd ? static_cast<QLearnerOptions&>(l.dqfd)
                                                                 : static_cast<QLearnerOptions&>(l.sqil);
        read_off_policy_fields(f, q, activations);
        f.integer("target_update", q.target_update, 1, int64_t{1} << 40);
        f.integer("buffer_size", q.buffer_size, 1, int64_t{1} << 32);
        if (l.kind == LearnerConfig::Kind::dqfd) {
            DqfdOptions& d = l.dqfd;
            f.boolean("dueling", d.dueling);
            f.integer("pretrain_steps", d.pretrain_steps, 0, int64_t{1} << 40);
            f.integer("n_step", d.n_step, 1, 1000);
            f.number("margin", d.margin, 0.0, 1e6);
            f.number("lambda_n", d.lambda_n, 0.0, 1e6);
            f.number("lambda_e", d.lambda_e, 0.0, 1e6);
            f.number("epsilon_start", d.epsilon_start, 0.0, 1.0);
            f.number("epsilon_end", d.epsilon_end, 0.0, 1.0);
            f.integer("epsilon_decay_steps", d.epsilon_decay_steps, 0, int64_t{1} << 40);
        } else {
            f.number("temperature", l.sqil.temperature, 1e-12, 1e6);
        }
    }
    f.done();
    return l;
}

const char* noise_name(NoiseKind k) {
    switch (k) {
        case NoiseKind::none: return "none";
        case NoiseKind::epsilon: return "epsilon";
        case NoiseKind::gaussian: return "gaussian";
        case NoiseKind::indecisive: return "indecisive";
    }
    return "none";
}

const char* learner_name(LearnerConfig::Kind k) {
    switch (k) {
        case LearnerConfig::Kind::bc: return "bc";
        case LearnerConfig::Kind::dqfd: return "dqfd";
        case LearnerConfig::Kind::sqil: return "sqil";
        case LearnerConfig::Kind::sqil_sac: return "sqil_sac";
        case LearnerConfig::Kind::gail: return "gail";
    }
    return "bc";
}

json q_learner_json(const QLearnerOptions& q) {
    return json{{"hidden", q.hidden},
                {"activation", q.activation == Activation::tanh ? "tanh" : "relu"},
                {"total_steps", q.total_steps},
                {"batch_size", q.batch_size},
                {"learning_rate", q.learning_rate},
                {"gamma", q.gamma},
                {"target_update", q.target_update},
                {"buffer_size", q.buffer_size}};
}

}  // namespace

std::string experiment_config_json(const ExperimentConfig& c) {
    json j;
    j["name"] = c.name;
    j["env"] = json{{"id", c.env_id}, {"options", c.env_options}};
    for (const DemonstratorConfig& d : c.demonstrators) {
        const NoiseOptions& n = d.noise;
        j["demonstrators"].push_back(json{{"policy", d.policy},
                                          {"options", d.options},
                                          {"episodes", d.episodes},
                                          {"seed", d.seed},
                                          {"noise",
                                           {{"kind", noise_name(n.kind)},
                                            {"epsilon", n.epsilon},
                                            {"sigma", n.sigma},
                                            {"deviation_norm", n.deviation_norm},
                                            {"regions", n.regions},
                                            {"region_fraction", n.region_fraction},
                                            {"region_episodes", n.region_episodes},
                                            {"seed", n.seed}}}});
    }
    for (const ClustererConfig& k : c.clusterers) {
        json o{{"name", k.name}, {"standardize", k.standardize}};
        if (k.kind == ClustererConfig::Kind::kmeans) {
            o.update(json{{"kind", "kmeans"},
                          {"k", k.kmeans.k},
                          {"n_init", k.kmeans.n_init},
                          {"max_iter", k.kmeans.max_iter},
                          {"tol", k.kmeans.tol}});
        } else {
            o.update(json{{"kind", "agglomerative"},
                          {"linkage", linkage_key(k.agglomerative.linkage)},
                          {"metric", metric_key(k.agglomerative.metric)}});
            if (k.cut.n_clusters > 0) {
                o["n_clusters"] = k.cut.n_clusters;
            } else {
                o["distance_threshold"] = k.cut.distance_threshold;
            }
        }
        j["clusterers"].push_back(o);
    }
    for (const PrunerConfig& p : c.pruners) {
        json o{{"name", p.name},
               {"measure", p.options.measure == Dispersion::variance ? "variance" : "entropy"},
               {"threshold", p.options.threshold == Threshold::otsu ? "otsu" : "percentile"},
               {"remove_above_percentile", p.options.remove_above_percentile},
               {"keep_percent", p.options.keep_percent},
               {"horizon", p.options.horizon},
               {"min_group_size", p.options.min_group_size},
               {"gamma", p.options.gamma},
               {"gate_percentile", p.options.gate_percentile},
               {"value_source", p.fitted_q_steps > 0 ? "fitted_q" : "returns"}};
        for (const auto& [name, method] : prune_methods()) {
            if (method == p.options.method) o["method"] = name;
        }
        if (p.fitted_q_steps > 0) o["fitted_q_steps"] = p.fitted_q_steps;
        j["pruners"].push_back(o);
    }
    const LearnerConfig& l = c.learner;
    json learner{{"kind", learner_name(l.kind)}};
    if (l.kind == LearnerConfig::Kind::bc) {
        learner.update(json{{"hidden", l.bc.hidden},
                            {"activation", l.bc.activation == Activation::tanh ? "tanh" : "relu"},
                            {"epochs", l.bc.epochs},
                            {"batch_size", l.bc.batch_size},
                            {"learning_rate", l.bc.learning_rate},
                            {"ent_weight", l.bc.ent_weight},
                            {"l2_weight", l.bc.l2_weight},
                            {"normalize_observations", l.bc.normalize_observations}});
    } else if (l.kind == LearnerConfig::Kind::dqfd) {
        learner.update(q_learner_json(l.dqfd));
        learner.update(json{{"dueling", l.dqfd.dueling},
                            {"pretrain_steps", l.dqfd.pretrain_steps},
                            {"n_step", l.dqfd.n_step},
                            {"margin", l.dqfd.margin},
                            {"lambda_n", l.dqfd.lambda_n},
                            {"lambda_e", l.dqfd.lambda_e},
                            {"epsilon_start", l.dqfd.epsilon_start},
                            {"epsilon_end", l.dqfd.epsilon_end},
                            {"epsilon_decay_steps", l.dqfd.epsilon_decay_steps}});
    } else if (l.kind == LearnerConfig::Kind::sqil) {
        learner.update(q_learner_json(l.sqil));
        learner["temperature"] = l.sqil.temperature;
    } else if (l.kind == LearnerConfig::Kind::sqil_sac) {
        const SqilSacOptions& s = l.sqil_sac;
        learner.update(json{{"hidden", s.hidden},
                            {"activation", s.activation == Activation::tanh ? "tanh" : "relu"},
                            {"total_steps", s.total_steps},
                            {"batch_size", s.batch_size},
                            {"learning_rate", s.learning_rate},
                            {"gamma", s.gamma},
                            {"buffer_size", s.buffer_size},
                            {"tau", s.target_tau},
                            {"train_every", s.train_every},
                            {"learning_starts", s.learning_starts},
                            {"gradient_steps", s.gradient_steps},
                            {"demo_fraction", s.demo_fraction}});
    } else {
        const GailOptions& g = l.gail;
        const PpoOptions& p = g.ppo;
        if (p.policy_hidden == p.value_hidden) learner["hidden"] = p.policy_hidden;
        learner.update(json{{"preset", l.gail_preset},
                            {"copies", l.copies},
                            {"total_steps", p.total_steps},
                            {"n_steps", p.n_steps},
                            {"batch_size", p.batch_size},
                            {"n_epochs", p.n_epochs},
                            {"learning_rate", p.learning_rate},
                            {"gamma", p.gamma},
                            {"gae_lambda", p.gae_lambda},
                            {"ent_coef", p.ent_coef},
                            {"clip_range", p.clip_range},
                            {"normalize_observations", p.normalize_observations},
                            {"reward_hidden", g.reward_net.hidden},
                            {"demo_batch_size", g.demo_batch_size},
                            {"n_disc_updates_per_round", g.n_disc_updates_per_round},
                            {"disc_learning_rate", g.disc_learning_rate},
                            {"gen_replay_buffer_capacity", g.gen_replay_buffer_capacity}});
    }
    j["learner"] = learner;
    j["seeds"] = c.seeds;
    j["evaluation"] = json{{"episodes", c.evaluation.episodes},
                           {"every", c.evaluation.every},
                           {"final_episodes", c.evaluation.final_episodes},
                           {"seed", c.evaluation.seed}};
    return j.dump(2);
}

// Names head the rows of summary.md and runs.csv: one line each, and no
// two alike, or two rows would read as one.
template <class Item>
void check_names(const std::vector<Item>& items, const std::string& list) {
    for (size_t i = 0; i < items.size(); ++i) {
        const std::string& name = items[i].name;
        const std::string where = list + "[" + std::to_string(i) + "].name";
        if (name.size() > 100) fail(ErrorKind::invalid_argument, where, " is ", name.size(), " bytes; at most 100");
        for (const char ch : name) {
            if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f || ch == '|') {
                fail(ErrorKind::invalid_argument, where, " is ", describe_json(json(name)),
                     "; names are one line without control characters or '|'");
            }
        }
        for (size_t j = 0; j < i; ++j) {
            if (items[j].name == name) {
                fail(ErrorKind::invalid_argument, where, " is ", describe_json(json(name)), ", as is ", list, "[", j,
                     "].name; give each a name of its own");
            }
        }
    }
}

ExperimentConfig parse_experiment_config(const std::string& text, const std::string& source) {
    if (text.size() > kMaxConfigBytes) {
        fail(ErrorKind::invalid_argument, "'", source, "' is ", text.size(), " bytes; an experiment config is at most ",
             kMaxConfigBytes, " bytes");
    }
    const json j = parse_bounded_json(text, source, JsonLimits{kMaxConfigDepth, ErrorKind::invalid_argument, "config"});
    ExperimentConfig c;
    Fields f(j, "config");
    f.text("name", c.name);
    if (f.has("env")) {
        Fields env(f.raw("env"), f.where("env"));
        env.text("id", c.env_id);
        env.text("options", c.env_options);
        env.done();
    }
    auto list = [&](const std::string& key) -> const json& {
        const json& v = f.raw(key);
        if (!v.is_array() || v.empty()) {
            fail(ErrorKind::invalid_argument, f.where(key), " is ", describe_json(v), "; expected a non-empty list");
        }
        return v;
    };
    if (f.has("demonstrators")) {
        c.demonstrators.clear();
        const json& v = list("demonstrators");
        for (size_t i = 0; i < v.size(); ++i) {
            c.demonstrators.push_back(
                read_demonstrator(v[i], f.where("demonstrators") + "[" + std::to_string(i) + "]"));
        }
    }
    if (f.has("clusterers")) {
        const json& v = list("clusterers");
        for (size_t i = 0; i < v.size(); ++i) {
            c.clusterers.push_back(read_clusterer(v[i], f.where("clusterers") + "[" + std::to_string(i) + "]"));
        }
    } else {
        c.clusterers.push_back(read_clusterer(json::object(), "config.clusterers[0]"));
    }
    if (f.has("pruners")) {
        const json& v = list("pruners");
        for (size_t i = 0; i < v.size(); ++i) {
            c.pruners.push_back(read_pruner(v[i], f.where("pruners") + "[" + std::to_string(i) + "]"));
        }
    } else {
        c.pruners.push_back(read_pruner(json::object(), "config.pruners[0]"));
    }
    if (f.has("learner")) c.learner = read_learner(f.raw("learner"), f.where("learner"));
    if (f.has("seeds")) {
        const json& v = f.raw("seeds");
        c.seeds.clear();
        if (v.is_number_integer() && v.get<int64_t>() >= 1 && v.get<int64_t>() <= 10000) {
            for (int64_t s = 0; s < v.get<int64_t>(); ++s) c.seeds.push_back(static_cast<uint64_t>(s));
        } else if (v.is_array() && !v.empty()) {
            for (size_t i = 0; i < v.size(); ++i) {
                if (!v[i].is_number_unsigned() || v[i].get<uint64_t>() >= 1000000) {
                    fail(ErrorKind::invalid_argument, f.where("seeds"), "[", i, "] is ", describe_json(v[i]),
                         "; expected an integer 0 .. 999999");
                }
                c.seeds.push_back(v[i].get<uint64_t>());
            }
        } else {
            fail(ErrorKind::invalid_argument, f.where("seeds"), " is ", describe_json(v),
                 "; expected a count 1 .. 10000 or a list of seeds");
        }
    }
    {
        const json none = json::object();
        Fields e(f.has("evaluation") ? f.raw("evaluation") : none, f.where("evaluation"));
        read_eval(e, c.evaluation, c.learner.kind == LearnerConfig::Kind::bc);
    }
    check_names(c.clusterers, "config.clusterers");
    check_names(c.pruners, "config.pruners");
    f.done();
    return c;
}

}  // namespace pidail
