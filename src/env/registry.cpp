#include "env/registry.hpp"

#include "core/error.hpp"
#include "env/cartpole.hpp"
#include "env/legged/legged_env.hpp"
#include "env/lunar_lander.hpp"
#include "env/pendulum.hpp"

namespace pidail {

namespace {

struct Entry {
    const char* id;
    std::unique_ptr<Env> (*make)(const char* options);
};

const Entry kEntries[] = {
    {"CartPole-v1", &CartPole::make},
    {"LunarLander-v3", &LunarLander::make},
    {"Pendulum-v1", &Pendulum::make},
    {"HopperODE-v0", [](const char* o) { return legged::LeggedEnv::make(legged::Task::hopper, o); }},
    {"Walker2dODE-v0", [](const char* o) { return legged::LeggedEnv::make(legged::Task::walker2d, o); }},
    {"HalfCheetahODE-v0", [](const char* o) { return legged::LeggedEnv::make(legged::Task::half_cheetah, o); }},
    {"AntODE-v0", [](const char* o) { return legged::LeggedEnv::make(legged::Task::ant, o); }},
};

}  // namespace

std::vector<std::string> env_ids() {
    std::vector<std::string> ids;
    for (const Entry& e : kEntries) ids.emplace_back(e.id);
    return ids;
}

std::unique_ptr<Env> make_env(const std::string& id, const char* options) {
    for (const Entry& e : kEntries) {
        if (id == e.id) return e.make(options);
    }
    std::string known;
    for (const Entry& e : kEntries) known += (known.empty() ? "" : ", ") + std::string(e.id);
    fail(ErrorKind::not_found, "id is '", id, "'; the built-in environments are ", known);
}

}  // namespace pidail
