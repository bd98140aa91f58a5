#include "demo/experts.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "demo/cartpole_expert.hpp"
#include "demo/embedded_policies.hpp"
#include "demo/lunar_lander_expert.hpp"
#include "env/env.hpp"
#include "env/options.hpp"
#include "learn/policy_file.hpp"

namespace pidail {

namespace {

// The embedded policies trained on `env_id`, the final one (steps 0) first,
// then the checkpoints by their steps.
std::vector<const EmbeddedPolicy*> trained_on(const std::string& env_id) {
    size_t n = 0;
    const EmbeddedPolicy* all = embedded_policies(&n);
    std::vector<const EmbeddedPolicy*> found;
    for (size_t i = 0; i < n; ++i) {
        if (env_id == all[i].env_id) found.push_back(&all[i]);
    }
    std::sort(found.begin(), found.end(), [](const auto* a, const auto* b) { return a->steps < b->steps; });
    return found;
}

// The trained expert for `env_id` (which has one) after `checkpoint`
// environment steps of its training, or the final one for 0.
std::unique_ptr<Policy> trained_expert(const std::string& env_id, const std::vector<const EmbeddedPolicy*>& trained,
                                       int64_t checkpoint) {
    for (const EmbeddedPolicy* p : trained) {
        if (p->steps == checkpoint) {
            const std::string name = "the built-in " + env_id + " expert" +
                                     (checkpoint > 0 ? " (checkpoint " + std::to_string(checkpoint) + ")" : "");
            return load_policy_from_memory(p->data, p->size, name);
        }
    }
    std::ostringstream have;
    for (const EmbeddedPolicy* p : trained) {
        if (p->steps > 0) have << (have.tellp() > 0 ? ", " : "") << p->steps;
    }
    fail(ErrorKind::not_found, "checkpoint is ", checkpoint, "; the ", env_id, " expert has checkpoints after ",
         have.str().empty() ? std::string("no") : have.str(), " environment steps (0: the final policy)");
}

std::string trained_ids() {
    size_t n = 0;
    const EmbeddedPolicy* all = embedded_policies(&n);
    std::vector<std::string> ids;
    for (size_t i = 0; i < n; ++i) {
        const std::string id = all[i].env_id;
        // The lander's trained expert is an option of its heuristic one, listed already.
        if (id != "LunarLander-v3" && std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
    }
    std::sort(ids.begin(), ids.end());
    std::string text;
    for (const std::string& id : ids) text += ", " + id;
    return text;
}

}  // namespace

std::unique_ptr<Policy> make_expert(const std::string& env_id, const char* options) {
    if (env_id == "CartPole-v1") {
        const EnvOptions o(options, "the CartPole-v1 expert", {});
        (void)o;
        return std::make_unique<CartPoleExpert>();
    }
    if (env_id == "LunarLander-v3") {
        const EnvOptions o(options, "the LunarLander-v3 expert", {"continuous", "trained", "checkpoint"});
        const bool continuous = o.flag("continuous", false);
        const int64_t checkpoint = o.integer("checkpoint", 0, 0, int64_t{1} << 40);
        if (!o.flag("trained", false)) {
            if (checkpoint != 0) {
                fail(ErrorKind::invalid_argument, "options: checkpoint is ", checkpoint,
                     "; checkpoints belong to the trained expert (trained=1), not to the heuristic");
            }
            return std::make_unique<LunarLanderExpert>(continuous);
        }
        // The SAC policy trained on the continuous lander (docs/experts.md).
        if (!continuous) {
            fail(ErrorKind::invalid_argument,
                 "options: trained=1 is the SAC expert of the continuous lander; add continuous=1 (the env's "
                 "actions must be a box)");
        }
        return trained_expert(env_id, trained_on(env_id), checkpoint);
    }
    const std::vector<const EmbeddedPolicy*> trained = trained_on(env_id);
    if (!trained.empty()) {
        const EnvOptions o(options, "the " + env_id + " expert", {"checkpoint"});
        return trained_expert(env_id, trained, o.integer("checkpoint", 0, 0, int64_t{1} << 40));
    }
    fail(ErrorKind::not_found, "env_id is '", env_id, "'; built-in experts exist for CartPole-v1, LunarLander-v3",
         trained_ids());
}

std::unique_ptr<Policy> make_expert_for(const std::string& env_id, const Env& env, const char* options) {
    std::string own = options != nullptr ? options : "";
    if (env_id == "LunarLander-v3" && env.action_space().kind == SpaceKind::box &&
        own.find("continuous") == std::string::npos) {
        own = "continuous=1" + (own.empty() ? "" : " " + own);
    }
    return make_expert(env_id, own.c_str());
}

}  // namespace pidail
