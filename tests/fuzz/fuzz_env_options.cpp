// libFuzzer target: an environment id and option string on arbitrary
// bytes: the first line is the id, the rest, up to a NUL as the C API would
// see it, the "key=value key=value" string. Every input must
// make the environment (which is then reset and stepped once) or be
// rejected with pidail::Error naming the option; nothing else is caught.
// In every build the committed seeds run through replay_env_options.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "env/registry.hpp"
#include "fuzz_target.hpp"

std::string pidail::fuzz::run_input(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), strnlen(reinterpret_cast<const char*>(data), size));
    const size_t line = text.find('\n');
    const std::string id = text.substr(0, line);
    const std::string options = line == std::string::npos ? "" : text.substr(line + 1);
    const std::unique_ptr<Env> env = make_env(id, options.c_str());
    std::vector<float> obs(static_cast<size_t>(env->obs_dim()));
    env->reset(1, obs.data());
    const Space& a = env->action_space();
    if (a.kind == SpaceKind::box) {
        const std::vector<float> action(static_cast<size_t>(a.dim), 0.0f);
        env->step(action.data(), action.size(), obs.data());
    } else {
        env->step_discrete(0, obs.data());
    }
    return id + " with '" + options + "'";
}
