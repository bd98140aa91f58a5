// pidail evaluate: score a policy (a policy file, or a built-in expert and
// its options, a checkpoint for instance) in a built-in environment over
// seeded episodes, acting deterministically, as pidail_evaluate does.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cli/commands.hpp"
#include "pidail/pidail.h"

namespace pidail::cli {

namespace {

int usage_error(const std::string& message) {
    std::fprintf(stderr,
                 "pidail evaluate: %s\nusage: pidail evaluate ENV_ID [--policy FILE|expert] [--expert-options "
                 "\"k=v ...\"] [--options \"k=v ...\"] [--episodes N] [--seed S]\n",
                 message.c_str());
    return 2;
}

bool parse_count(const std::string& text, unsigned long long max, unsigned long long& out) {
    char* end = nullptr;
    errno = 0;
    if (text.empty() || text[0] == '-') return false;
    const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
    if (errno != 0 || *end != '\0' || v > max) return false;
    out = v;
    return true;
}

}  // namespace

int run_evaluate(const Args& args) {
    std::string id, policy_path = "expert", expert_options, env_options;
    unsigned long long episodes = 100, seed = 0;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            std::printf(
                "usage: pidail evaluate ENV_ID [--policy FILE|expert] [--expert-options \"k=v ...\"] [--options "
                "\"k=v ...\"] [--episodes N] [--seed S]\n"
                "Plays N episodes (default 100), episode i from reset(S + i) (default S 0), with the policy acting\n"
                "deterministically: a saved policy file, or the environment's built-in expert (the default) with\n"
                "its options (a robot's checkpoint=STEPS). --options are the environment's.\n");
            return 0;
        }
        const bool has_value = i + 1 < args.size();
        if (a == "--policy" || a == "--expert-options" || a == "--options" || a == "--episodes" || a == "--seed") {
            if (!has_value) return usage_error(a + " needs a value");
            const std::string& v = args[++i];
            if (a == "--policy") policy_path = v;
            if (a == "--expert-options") expert_options = v;
            if (a == "--options") env_options = v;
            if (a == "--episodes" && (!parse_count(v, 1000000, episodes) || episodes == 0)) {
                return usage_error("--episodes is '" + v + "'; expected 1 .. 1000000");
            }
            if (a == "--seed" && !parse_count(v, (1ull << 53) - 1, seed)) {
                return usage_error("--seed is '" + v + "'; expected 0 .. 2^53 - 1");
            }
        } else if (id.empty() && a.rfind("--", 0) != 0) {
            id = a;
        } else {
            return usage_error("unexpected argument '" + a + "'");
        }
    }
    if (id.empty()) return usage_error("no ENV_ID");
    if (policy_path != "expert" && !expert_options.empty()) {
        return usage_error("--expert-options apply to the built-in expert, not to the policy file '" + policy_path +
                           "'");
    }
    pidail_env* env = nullptr;
    pidail_policy* policy = nullptr;
    pidail_status s = pidail_env_make(id.c_str(), env_options.empty() ? nullptr : env_options.c_str(), &env);
    if (s != PIDAIL_OK) return report_failure("evaluate", s);
    // The lander's expert acts in the action space the env's options chose, as
    // in experiments and pidail render.
    if (policy_path == "expert" && env_options.find("continuous=1") != std::string::npos &&
        expert_options.find("continuous") == std::string::npos) {
        expert_options = "continuous=1" + (expert_options.empty() ? "" : " " + expert_options);
    }
    s = policy_path == "expert"
            ? pidail_expert_make(id.c_str(), expert_options.empty() ? nullptr : expert_options.c_str(), &policy)
            : pidail_policy_load(policy_path.c_str(), &policy);
    if (s != PIDAIL_OK) {
        pidail_env_free(env);
        return report_failure("evaluate", s);
    }
    pidail_eval_result r{};
    r.struct_size = sizeof r;
    s = pidail_evaluate(policy, env, static_cast<int32_t>(episodes), seed, &r);
    pidail_policy_free(policy);
    pidail_env_free(env);
    if (s != PIDAIL_OK) return report_failure("evaluate", s);
    const std::string who = policy_path != "expert"  ? policy_path
                            : expert_options.empty() ? std::string("expert")
                                                     : "expert " + expert_options;
    std::printf("%s, %s: mean return %.2f +- %.2f (std %.2f) over %d episode%s from seed %llu, mean length %.1f\n",
                id.c_str(), who.c_str(), r.mean_return, r.stderr_return, r.std_return, r.episodes,
                r.episodes == 1 ? "" : "s", seed, r.mean_length);
    return 0;
}

}  // namespace pidail::cli
