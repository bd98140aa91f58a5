#include "env/cartpole.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "env/canvas.hpp"
#include "env/options.hpp"

namespace pidail {

namespace {

// gymnasium/envs/classic_control/cartpole.py, CartPoleEnv.__init__.
constexpr double kGravity = 9.8;
constexpr double kMassCart = 1.0;
constexpr double kMassPole = 0.1;
constexpr double kTotalMass = kMassPole + kMassCart;
constexpr double kLength = 0.5;  // half the pole's length
constexpr double kPoleMassLength = kMassPole * kLength;
constexpr double kForceMag = 10.0;
constexpr double kTau = 0.02;
const double kThetaThreshold = 12 * 2 * M_PI / 360;
constexpr double kXThreshold = 2.4;

Space cartpole_observation_space() {
    const float inf = std::numeric_limits<float>::infinity();
    const auto x = static_cast<float>(kXThreshold * 2);
    const auto theta = static_cast<float>(kThetaThreshold * 2);
    return Space::box({-x, -inf, -theta, -inf}, {x, inf, theta, inf});
}

}  // namespace

CartPole::CartPole(const CartPoleOptions& options)
    : Env(cartpole_observation_space(), Space::discrete(2), options.max_episode_steps), options_(options) {}

std::unique_ptr<Env> CartPole::make(const char* text) {
    const EnvOptions o(text, "CartPole-v1", {"sutton_barto_reward", "max_episode_steps"});
    CartPoleOptions options;
    options.sutton_barto_reward = o.flag("sutton_barto_reward", false);
    options.max_episode_steps = static_cast<int32_t>(o.integer("max_episode_steps", 500, 0, INT32_MAX));
    return std::make_unique<CartPole>(options);
}

void CartPole::observe(float* obs) const {
    for (int i = 0; i < 4; ++i) obs[i] = static_cast<float>(state_[i]);
}

void CartPole::reset_model(uint64_t seed, float* obs) {
    if (seed != kSeedNone) rng_ = NumpyPcg64(seed);
    // np_random.uniform(low=-0.05, high=0.05, size=(4,)).
    for (double& v : state_) v = rng_.uniform(-0.05, 0.05);
    observe(obs);
}

StepResult CartPole::step_model(const float* /*continuous*/, int32_t action, float* obs) {
    return physics_step(action, obs);
}

void CartPole::step_copies(CartPole* const* envs, int64_t begin, int64_t end, const float* actions, float* obs,
                           double* rewards, uint8_t* terminated, uint8_t* truncated, uint8_t* needs_reset) {
    for (int64_t i = begin; i < end; ++i) {
        CartPole& e = *envs[i];
        float* o = obs + i * 4;
        if (needs_reset[i] != 0) {
            e.reset(kSeedNone, o);
            needs_reset[i] = 0;
            rewards[i] = 0.0;
            terminated[i] = 0;
            truncated[i] = 0;
            continue;
        }
        if (!e.running()) fail(ErrorKind::state, "the environment was never reset: reset it first");
        // The physics inlined here, without the virtual call and the checks
        // the caller has already made; the same arithmetic, so the same bits.
        const StepResult r = e.account_step(e.physics_step(static_cast<int32_t>(actions[i]), o));
        rewards[i] = r.reward;
        terminated[i] = r.terminated ? 1 : 0;
        truncated[i] = r.truncated ? 1 : 0;
        needs_reset[i] = r.terminated || r.truncated ? 1 : 0;
    }
}

StepResult CartPole::physics_step(int32_t action, float* obs) {
    double x = state_[0];
    double x_dot = state_[1];
    double theta = state_[2];
    double theta_dot = state_[3];
    // Gymnasium's expressions, evaluated left to right as Python does.
    const double force = action == 1 ? kForceMag : -kForceMag;
    const double costheta = std::cos(theta);
    const double sintheta = std::sin(theta);
    const double temp = (force + kPoleMassLength * (theta_dot * theta_dot) * sintheta) / kTotalMass;
    const double thetaacc = (kGravity * sintheta - costheta * temp) /
                            (kLength * (4.0 / 3.0 - kMassPole * (costheta * costheta) / kTotalMass));
    const double xacc = temp - kPoleMassLength * thetaacc * costheta / kTotalMass;
    x = x + kTau * x_dot;
    x_dot = x_dot + kTau * xacc;
    theta = theta + kTau * theta_dot;
    theta_dot = theta_dot + kTau * thetaacc;
    state_[0] = x;
    state_[1] = x_dot;
    state_[2] = theta;
    state_[3] = theta_dot;
    observe(obs);

    StepResult r;
    r.terminated = x < -kXThreshold || x > kXThreshold || theta < -kThetaThreshold || theta > kThetaThreshold;
    if (options_.sutton_barto_reward) {
        r.reward = r.terminated ? -1.0 : 0.0;
    } else {
        r.reward = 1.0;
    }
    return r;
}

void CartPole::model_state(double* out) const {
    for (int i = 0; i < 4; ++i) out[i] = state_[i];
}

void CartPole::set_model_state(const double* values, size_t len, int64_t /*elapsed*/, bool /*started*/) {
    if (len != 4) fail(ErrorKind::shape, "len is ", len + 2, " but a CartPole state has 6 values");
    for (int i = 0; i < 4; ++i) {
        if (!std::isfinite(values[i])) fail(ErrorKind::invalid_argument, "state[", i + 2, "] is ", values[i]);
    }
    for (int i = 0; i < 4; ++i) state_[i] = values[i];
}

void CartPole::check_running_state(const double* values, size_t /*len*/) const {
    // Gymnasium's termination test, on the float64 state as step() makes it.
    if (values[0] < -kXThreshold || values[0] > kXThreshold) {
        fail(ErrorKind::invalid_argument, "state[2] (x) is ", values[0],
             " with phase 1 (running), but an episode ends past ", "|x| = ", kXThreshold,
             ": give phase 2 (ended) or a position inside");
    }
    if (values[2] < -kThetaThreshold || values[2] > kThetaThreshold) {
        fail(ErrorKind::invalid_argument, "state[4] (theta) is ", values[2],
             " with phase 1 (running), but an episode ends past |theta| = ", kThetaThreshold,
             " rad (12 degrees): give phase 2 (ended) or a smaller angle");
    }
}

void CartPole::draw(uint8_t* rgb, int32_t width, int32_t height) const {
    // Gymnasium's picture: a 600 x 400 view of the track, 4.8 units wide,
    // the cart's top at 100 px, a pole as long as the real one.
    constexpr double kView[2] = {600.0, 400.0};
    const double scale = kView[0] / (kXThreshold * 2);
    Canvas canvas(width, height, kView[0], kView[1]);
    canvas.clear({255, 255, 255});
    const double cart_x = state_[0] * scale + kView[0] / 2;
    const double cart_top = 100.0;
    const double cart_w = 50.0;
    const double cart_h = 30.0;
    canvas.line(0.0, cart_top, kView[0], cart_top, {0, 0, 0}, 1.0);
    const double cart[] = {cart_x - cart_w / 2, cart_top - cart_h / 2, cart_x - cart_w / 2, cart_top + cart_h / 2,
                           cart_x + cart_w / 2, cart_top + cart_h / 2, cart_x + cart_w / 2, cart_top - cart_h / 2};
    canvas.polygon(cart, 4, {0, 0, 0});
    // The pole, rotated by -theta about the axle (theta > 0 leans right).
    const double pole_w = 10.0;
    const double pole_len = scale * (2 * kLength);
    const double axle_y = cart_top + cart_h / 4;
    const double c = std::cos(-state_[2]);
    const double s = std::sin(-state_[2]);
    const double corners[4][2] = {{-pole_w / 2, -pole_w / 2},
                                  {-pole_w / 2, pole_len - pole_w / 2},
                                  {pole_w / 2, pole_len - pole_w / 2},
                                  {pole_w / 2, -pole_w / 2}};
    double pole[8];
    for (int i = 0; i < 4; ++i) {
        // Rotating by -theta (y up) turns the pole clockwise, to the right.
        pole[2 * i] = cart_x + corners[i][0] * c - corners[i][1] * s;
        pole[2 * i + 1] = axle_y + corners[i][0] * s + corners[i][1] * c;
    }
    canvas.polygon(pole, 4, {202, 152, 101});
    canvas.circle(cart_x, axle_y, pole_w / 2, {129, 132, 203});
    canvas.read_rgb(rgb);
}

}  // namespace pidail
