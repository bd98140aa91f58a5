// Something that acts: a built-in expert, a trained network or table, or a
// host's policy. Policies are immutable once made, so one may act from
// several threads at once.
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include "env/space.hpp"

namespace pidail {

class Policy {
public:
    Policy(int32_t obs_dim, Space action_space) : obs_dim_(obs_dim), action_(std::move(action_space)) {}
    virtual ~Policy() = default;
    Policy(const Policy&) = delete;
    Policy& operator=(const Policy&) = delete;

    int32_t obs_dim() const { return obs_dim_; }
    const Space& action_space() const { return action_; }

    // Writes action_space().size() floats: the action, or for a discrete
    // space its index as a float.
    virtual void act(const float* obs, float* action) const = 0;
    // The index, for discrete action spaces.
    virtual int32_t act_discrete(const float* obs) const;
    // rows observations of obs_dim() floats, one after another, into rows
    // actions.
    virtual void act_batch(const float* obs, int64_t rows, float* actions) const;

private:
    int32_t obs_dim_;
    Space action_;
};

class Env;

// Whether `policy` can act in `env`: the same observation size and action
// space (Error(shape) otherwise), and a time limit so that an episode ends
// (Error(invalid_argument)). Rolling out and evaluating check this first.
void check_policy_fits(const Policy& policy, const Env& env);

// Error(invalid_argument) naming `what` when `env` has no time limit:
// evaluating in it might never end. Learners check their evaluation env
// with it before training, not when the first evaluation comes.
void check_time_limit(const Env& env, const std::string& what);

}  // namespace pidail
