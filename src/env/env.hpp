// An environment with Gymnasium's semantics. The base class does what
// Gymnasium's wrappers do around every env — order enforcing (reset before
// the first step, and after an episode ends), action checks, the time limit
// that truncates an episode — and leaves the dynamics to a model
// (reset_model, step_model) that the built-in and host-defined
// environments implement.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "env/space.hpp"

namespace pidail {

// reset(kSeedNone) continues the environment's random stream instead of
// reseeding it (Gymnasium's reset(seed=None)).
constexpr uint64_t kSeedNone = std::numeric_limits<uint64_t>::max();

// Runs that reset from seed + 0 .. seed + count - 1 (vector copies, collected
// or evaluated episodes): Error(invalid_argument) when those seeds would wrap
// into kSeedNone. `what` names the runs ("copies", "episodes").
void check_seed_range(uint64_t seed, uint64_t count, const char* what, const std::string& field = "seed");

struct StepResult {
    double reward = 0.0;
    bool terminated = false;  // a terminal state: no future reward
    bool truncated = false;   // cut off (time limit): the state is not terminal
};

class Env {
public:
    // max_episode_steps: the time limit (0: none).
    Env(Space observation, Space action, int32_t max_episode_steps);
    virtual ~Env() = default;
    Env(const Env&) = delete;
    Env& operator=(const Env&) = delete;

    const Space& observation_space() const { return observation_; }
    const Space& action_space() const { return action_; }
    int32_t obs_dim() const { return observation_.dim; }
    int32_t max_episode_steps() const { return max_episode_steps_; }
    int64_t elapsed_steps() const { return elapsed_; }
    bool episode_over() const { return phase_ != Phase::running; }

    // Starts an episode; writes obs_dim() floats. The first reset of an env
    // that was never seeded seeds it with 0.
    void reset(uint64_t seed, float* obs);

    // One step. Error(state) before the first reset or after the episode
    // ended; Error(invalid_argument) for an action outside the action space
    // (a discrete action may be passed as one float holding its index).
    // These checks change nothing; a model that fails inside its step (a
    // host's callback) leaves the episode ended.
    StepResult step(const float* action, size_t len, float* obs);
    // The action checks of step(), alone; `name` names the action in messages.
    void check_action(const float* action, size_t len, const char* name = "action") const;
    // Whether an action of the space's size lies in the space (no message).
    bool action_valid(const float* action) const;
    // step() for an action the caller has already found action_valid():
    // the vector env's hot path, which checks every copy's action first.
    StepResult step_checked(const float* action, float* obs);
    StepResult step_discrete(int32_t action, float* obs);

    // The whole dynamic state: the elapsed steps, the phase (0 before the
    // first reset, 1 running, 2 ended), then the model's values (how many
    // depends on the model, and for some on the episode so far).
    // Error(unsupported) for environments whose state pidail cannot see (a
    // host's callbacks).
    std::vector<double> state() const;
    void set_state(const double* values, size_t len);
    virtual bool has_state() const { return true; }
    // About how long one step takes, in seconds: how the vector env decides
    // whether a second thread is worth its hand-over cost. The default suits
    // cheap models (CartPole) and host callbacks of unknown cost.
    virtual double step_seconds() const { return 2e-7; }

    // Draws the current state into width x height pixels of packed RGB24
    // (3 bytes per pixel, rows top to bottom), as Gymnasium's rgb_array
    // rendering shows it. Error(state) before the first reset;
    // Error(unsupported) for environments that draw nothing.
    void render(uint8_t* rgb, int32_t width, int32_t height) const;
    size_t state_size() const { return model_state_size() + 2; }

    // Named values the environment reports beside the reward (Gymnasium's
    // info dict, as numbers): the names are fixed for the environment, the
    // values those of the last reset or step. The default has none.
    virtual const std::vector<std::string>& info_names() const;
    // Writes info_names().size() values.
    virtual void info(double* out) const;

protected:
    // For models that step many copies in a batch (the vector env's fast
    // path): whether an episode is running, and the bookkeeping every step
    // ends with (elapsed steps, the time limit, the phase).
    bool running() const { return phase_ == Phase::running; }
    StepResult account_step(StepResult r);

    virtual void reset_model(uint64_t seed, float* obs) = 0;
    // `continuous` is the action for box spaces (dim values), `discrete` the
    // index for discrete spaces; both already checked against the space.
    virtual StepResult step_model(const float* continuous, int32_t discrete, float* obs) = 0;
    virtual size_t model_state_size() const = 0;
    virtual void model_state(double* out) const = 0;
    // Checks the values (Error(invalid_argument) naming the index, counted
    // in the whole state: the model's start at 2; Error(shape) for a wrong
    // count) before changing anything. `elapsed` is the state's step count,
    // `started` whether its phase says an episode was begun (running or ended).
    virtual void set_model_state(const double* values, size_t len, int64_t elapsed, bool started) = 0;
    // Called before set_model_state for a state whose phase says running:
    // Error(invalid_argument) when the model's values (already checked for
    // count and finiteness) are ones the episode would have ended at, since
    // a running episode there could not be. The default accepts any.
    virtual void check_running_state(const double* /*values*/, size_t /*len*/) const {}
    // The drawing itself; the default draws nothing (Error(unsupported)).
    virtual void draw(uint8_t* rgb, int32_t width, int32_t height) const;

private:
    enum class Phase { not_reset = 0, running = 1, ended = 2 };
    StepResult run_model(const float* continuous, int32_t discrete, float* obs);
    void require_running() const;

    Space observation_;
    Space action_;
    int32_t max_episode_steps_ = 0;
    int64_t elapsed_ = 0;
    Phase phase_ = Phase::not_reset;
    bool seeded_ = false;
};

}  // namespace pidail
