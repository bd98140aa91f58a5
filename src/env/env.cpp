#include "env/env.hpp"

#include <cmath>
#include <utility>

#include "core/error.hpp"

namespace pidail {

void check_seed_range(uint64_t seed, uint64_t count, const char* what, const std::string& field) {
    if (count > 0 && seed > kSeedNone - count) {
        fail(ErrorKind::invalid_argument, field, " is ", seed, "; the ", count, " ", what, "' seeds ", field,
             " + 0 .. ", field, " + ", count - 1, " must stay below PIDAIL_SEED_NONE");
    }
}

Env::Env(Space observation, Space action, int32_t max_episode_steps)
    : observation_(std::move(observation)), action_(std::move(action)), max_episode_steps_(max_episode_steps) {}

void Env::reset(uint64_t seed, float* obs) {
    // An env never seeded draws from seed 0, so every run is reproducible.
    if (seed == kSeedNone && !seeded_) seed = 0;
    try {
        reset_model(seed, obs);
    } catch (...) {
        // A host's reset that failed: whatever episode ran is over now.
        if (phase_ == Phase::running) phase_ = Phase::ended;
        throw;
    }
    seeded_ = true;
    elapsed_ = 0;
    phase_ = Phase::running;
}

void Env::require_running() const {
    if (phase_ == Phase::not_reset) fail(ErrorKind::state, "the environment was never reset: reset it first");
    if (phase_ == Phase::ended) {
        fail(ErrorKind::state, "the episode ended after ", elapsed_, " steps: reset the environment before stepping");
    }
}

StepResult Env::run_model(const float* continuous, int32_t discrete, float* obs) {
    StepResult r;
    try {
        r = step_model(continuous, discrete, obs);
    } catch (...) {
        phase_ = Phase::ended;  // the model's state is unknown now
        throw;
    }
    return account_step(r);
}

StepResult Env::account_step(StepResult r) {
    ++elapsed_;
    if (max_episode_steps_ > 0 && elapsed_ >= max_episode_steps_) r.truncated = true;
    if (r.terminated || r.truncated) phase_ = Phase::ended;
    return r;
}

void Env::check_action(const float* action, size_t len, const char* name) const {
    if (len != static_cast<size_t>(action_.size())) {
        fail(ErrorKind::invalid_argument, name, "_len is ", len, " but the action space ", action_.describe(),
             " takes ", action_.size());
    }
    if (action_.kind == SpaceKind::discrete) {
        if (!action_.contains(action)) {
            fail(ErrorKind::invalid_argument, name, "[0] is ", action[0], "; the action space ", action_.describe(),
                 " takes an integer 0 .. ", action_.n - 1);
        }
        return;
    }
    for (int32_t j = 0; j < action_.dim; ++j) {
        if (!std::isfinite(action[j])) fail(ErrorKind::invalid_argument, name, "[", j, "] is ", action[j]);
    }
}

bool Env::action_valid(const float* action) const {
    if (action_.kind == SpaceKind::discrete) return action_.contains(action);
    for (int32_t j = 0; j < action_.dim; ++j) {
        if (!std::isfinite(action[j])) return false;
    }
    return true;
}

StepResult Env::step_checked(const float* action, float* obs) {
    require_running();
    if (action_.kind == SpaceKind::discrete) return run_model(nullptr, static_cast<int32_t>(action[0]), obs);
    return run_model(action, 0, obs);
}

StepResult Env::step(const float* action, size_t len, float* obs) {
    require_running();
    check_action(action, len);
    return step_checked(action, obs);
}

StepResult Env::step_discrete(int32_t action, float* obs) {
    require_running();
    if (action_.kind != SpaceKind::discrete) {
        fail(ErrorKind::invalid_argument, "the action space is ", action_.describe(),
             ": step with a float action instead");
    }
    if (action < 0 || action >= action_.n) {
        fail(ErrorKind::invalid_argument, "action is ", action, "; the action space ", action_.describe(),
             " takes 0 .. ", action_.n - 1);
    }
    return run_model(nullptr, action, obs);
}

void Env::render(uint8_t* rgb, int32_t width, int32_t height) const {
    if (phase_ == Phase::not_reset) fail(ErrorKind::state, "the environment was never reset: there is nothing to draw");
    draw(rgb, width, height);
}

void Env::draw(uint8_t* /*rgb*/, int32_t /*width*/, int32_t /*height*/) const {
    fail(ErrorKind::unsupported, "this environment has no drawing (host-defined environments draw themselves)");
}

std::vector<double> Env::state() const {
    if (!has_state()) fail(ErrorKind::unsupported, "a host-defined environment's state lives in the host");
    std::vector<double> out(state_size());
    out[0] = static_cast<double>(elapsed_);
    out[1] = static_cast<double>(static_cast<int>(phase_));
    model_state(out.data() + 2);
    return out;
}

void Env::set_state(const double* values, size_t len) {
    if (!has_state()) fail(ErrorKind::unsupported, "a host-defined environment's state lives in the host");
    if (len < 2) fail(ErrorKind::shape, "len is ", len, "; a state starts with the elapsed steps and the phase");
    const double elapsed = values[0];
    const double phase = values[1];
    if (!(elapsed >= 0.0 && elapsed <= 9.0e15) || std::floor(elapsed) != elapsed) {
        fail(ErrorKind::invalid_argument, "state[0] (elapsed steps) is ", elapsed, "; expected a whole number >= 0");
    }
    if (phase != 0.0 && phase != 1.0 && phase != 2.0) {
        fail(ErrorKind::invalid_argument, "state[1] (phase) is ", phase,
             "; expected 0 (not reset), 1 (running) or 2 (ended)");
    }
    if (phase == 1.0 && len - 2 == model_state_size()) {
        bool finite = true;
        for (size_t i = 2; i < len; ++i) finite = finite && std::isfinite(values[i]);
        if (finite) check_running_state(values + 2, len - 2);  // else set_model_state names the value
    }
    set_model_state(values + 2, len - 2, static_cast<int64_t>(elapsed), phase != 0.0);
    elapsed_ = static_cast<int64_t>(elapsed);
    phase_ = static_cast<Phase>(static_cast<int>(phase));
    if (phase_ != Phase::not_reset) seeded_ = true;
}

const std::vector<std::string>& Env::info_names() const {
    static const std::vector<std::string> none;
    return none;
}

void Env::info(double* /*out*/) const {}

}  // namespace pidail
