#include "env/pendulum.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "env/canvas.hpp"
#include "env/options.hpp"

namespace pidail {

namespace {

// gymnasium/envs/classic_control/pendulum.py.
constexpr double kMaxSpeed = 8.0;
constexpr float kMaxTorque = 2.0f;
constexpr double kDt = 0.05;
constexpr double kMass = 1.0;
constexpr double kLength = 1.0;

// ((x + pi) % (2 pi)) - pi with Python's floored modulo, as numpy's float64
// % computes it (fmod, then the divisor's sign).
double angle_normalize(double x) {
    const double period = 2 * M_PI;
    double r = std::fmod(x + M_PI, period);
    if (r != 0.0 && (r < 0.0) != (period < 0.0)) r += period;
    if (r == 0.0) r = std::copysign(0.0, period);
    return r - M_PI;
}

}  // namespace

Pendulum::Pendulum(const PendulumOptions& options)
    : Env(Space::box({-1.0f, -1.0f, -8.0f}, {1.0f, 1.0f, 8.0f}), Space::box({-kMaxTorque}, {kMaxTorque}),
          options.max_episode_steps),
      options_(options) {}

std::unique_ptr<Env> Pendulum::make(const char* text) {
    const EnvOptions o(text, "Pendulum-v1", {"g", "max_episode_steps"});
    PendulumOptions options;
    options.g = o.real("g", 10.0, -1e3, 1e3);
    options.max_episode_steps = static_cast<int32_t>(o.integer("max_episode_steps", 200, 0, INT32_MAX));
    return std::make_unique<Pendulum>(options);
}

void Pendulum::observe(float* obs) const {
    obs[0] = static_cast<float>(std::cos(state_[0]));
    obs[1] = static_cast<float>(std::sin(state_[0]));
    obs[2] = static_cast<float>(state_[1]);
}

void Pendulum::reset_model(uint64_t seed, float* obs) {
    if (seed != kSeedNone) rng_ = NumpyPcg64(seed);
    // np_random.uniform(low=[-pi, -1], high=[pi, 1]).
    state_[0] = rng_.uniform(-M_PI, M_PI);
    state_[1] = rng_.uniform(-1.0, 1.0);
    observe(obs);
}

StepResult Pendulum::step_model(const float* action, int32_t /*discrete*/, float* obs) {
    const double th = state_[0];
    const double thdot = state_[1];
    // The torque is float32 as Gymnasium clips it; every product with it is
    // float64 (NumPy 1.24 promotes a float32 scalar met by a Python number
    // to float64: tested with the recording, which the float32 products fail).
    const double u = static_cast<double>(std::clamp(action[0], -kMaxTorque, kMaxTorque));
    const double a = angle_normalize(th);
    const double costs = a * a + 0.1 * (thdot * thdot) + 0.001 * (u * u);
    const double gravity_term = 3 * options_.g / (2 * kLength) * std::sin(th);
    const double torque_term = 3.0 / (kMass * kLength * kLength) * u;
    double newthdot = thdot + (gravity_term + torque_term) * kDt;
    newthdot = std::clamp(newthdot, -kMaxSpeed, kMaxSpeed);
    state_[0] = th + newthdot * kDt;
    state_[1] = newthdot;
    observe(obs);
    StepResult r;
    r.reward = -costs;
    return r;
}

void Pendulum::model_state(double* out) const {
    out[0] = state_[0];
    out[1] = state_[1];
}

void Pendulum::set_model_state(const double* values, size_t len, int64_t /*elapsed*/, bool /*started*/) {
    if (len != 2) fail(ErrorKind::shape, "len is ", len + 2, " but a Pendulum state has 4 values");
    for (int i = 0; i < 2; ++i) {
        if (!std::isfinite(values[i])) fail(ErrorKind::invalid_argument, "state[", i + 2, "] is ", values[i]);
    }
    state_[0] = values[0];
    state_[1] = values[1];
}

void Pendulum::draw(uint8_t* rgb, int32_t width, int32_t height) const {
    // Gymnasium's picture: a 500 x 500 view 4.4 units across, the red rod
    // from the centre (theta = 0 points up, positive turns anticlockwise),
    // a red disc at its end, a black axle. Gymnasium's torque arrow (an
    // image file) is left out.
    constexpr double kView = 500.0;
    constexpr double kBound = 2.2;
    constexpr double scale = kView / (2 * kBound);
    const double c = kView / 2;
    Canvas canvas(width, height, kView, kView);
    canvas.clear({255, 255, 255});
    const double angle = state_[0] + M_PI / 2;
    const double dx = std::cos(angle);
    const double dy = std::sin(angle);
    const double half = 0.1 * scale;  // half the rod's width
    const double len = kLength * scale;
    const double rod[] = {c - dy * half,
                          c + dx * half,
                          c + dx * len - dy * half,
                          c + dy * len + dx * half,
                          c + dx * len + dy * half,
                          c + dy * len - dx * half,
                          c + dy * half,
                          c - dx * half};
    const Rgb red = {204, 77, 77};
    canvas.polygon(rod, 4, red);
    canvas.circle(c, c, half, red);
    canvas.circle(c + dx * len, c + dy * len, half, red);
    canvas.circle(c, c, 0.05 * scale, {0, 0, 0});
    canvas.read_rgb(rgb);
}

}  // namespace pidail
