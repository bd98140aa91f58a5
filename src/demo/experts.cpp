#include "demo/experts.hpp"

#include "core/error.hpp"
#include "demo/cartpole_expert.hpp"
#include "demo/lunar_lander_expert.hpp"
#include "env/env.hpp"
#include "env/options.hpp"

namespace pidail {

std::unique_ptr<Policy> make_expert(const std::string& env_id, const char* options) {
    if (env_id == "CartPole-v1") {
        const EnvOptions o(options, "the CartPole-v1 expert", {});
        (void)o;
        return std::make_unique<CartPoleExpert>();
    }
    if (env_id == "LunarLander-v3") {
        const EnvOptions o(options, "the LunarLander-v3 expert", {"continuous"});
        return std::make_unique<LunarLanderExpert>(o.flag("continuous", false));
    }
    fail(ErrorKind::not_found, "env_id is '", env_id, "'; built-in experts exist for CartPole-v1 and LunarLander-v3");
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
