// A host-defined environment (pidail_env_callbacks) as a pidail::Env, so
// that every learner and tool uses it exactly like a built-in one. It lives
// in capi/ because it speaks C: callbacks return pidail_status, which
// become pidail::Error here.
#pragma once

#include "env/env.hpp"
#include "pidail/env.h"

namespace pidail::capi {

// Checks the callbacks and the spaces (Error(invalid_argument) naming the
// field) and copies them.
class CallbackEnv final : public Env {
public:
    explicit CallbackEnv(const pidail_env_callbacks& callbacks);
    ~CallbackEnv() override;
    bool has_state() const override { return false; }

protected:
    void reset_model(uint64_t seed, float* obs) override;
    StepResult step_model(const float* continuous, int32_t discrete, float* obs) override;
    size_t model_state_size() const override { return 0; }
    void model_state(double* /*out*/) const override {}
    void set_model_state(const double* /*values*/, size_t /*len*/, int64_t /*elapsed*/, bool /*started*/) override {}

private:
    void check_observation(const float* obs, const char* callback) const;

    pidail_env_callbacks callbacks_;
};

// The space a C caller described, checked (`name` in messages).
Space space_from(const pidail_space& s, const char* name);

}  // namespace pidail::capi
