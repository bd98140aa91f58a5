#include "env/lunar_lander.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "env/canvas.hpp"
#include "env/options.hpp"

namespace pidail {

namespace {

// gymnasium/envs/box2d/lunar_lander.py.
constexpr double kFps = 50.0;
constexpr double kScale = 30.0;
constexpr double kMainEnginePower = 13.0;
constexpr double kSideEnginePower = 0.6;
constexpr double kInitialRandom = 1000.0;
constexpr double kLanderPoly[6][2] = {{-14, 17}, {-17, 0}, {-17, -10}, {17, -10}, {17, 0}, {14, 17}};
constexpr double kLegAway = 20.0;
constexpr double kLegDown = 18.0;
constexpr double kLegW = 2.0;
constexpr double kLegH = 8.0;
constexpr double kLegSpringTorque = 40.0;
constexpr double kSideEngineHeight = 14.0;
constexpr double kSideEngineAway = 12.0;
constexpr double kMainEngineYLocation = 4.0;
constexpr double kViewportW = 600.0;
constexpr double kViewportH = 400.0;
constexpr double kW = kViewportW / kScale;
constexpr double kH = kViewportH / kScale;
constexpr int kChunks = 11;

float f(double v) {
    return static_cast<float>(v);
}

Space lander_observation_space() {
    const auto pi2 = static_cast<float>(2 * M_PI);
    return Space::box({-2.5f, -2.5f, -10.0f, -10.0f, -pi2, -10.0f, 0.0f, 0.0f},
                      {2.5f, 2.5f, 10.0f, 10.0f, pi2, 10.0f, 1.0f, 1.0f});
}

Space lander_action_space(bool continuous) {
    return continuous ? Space::box({-1.0f, -1.0f}, {1.0f, 1.0f}) : Space::discrete(4);
}

}  // namespace

// Box2D's objects for one episode, and what Gymnasium's contact listener
// records: any contact of the lander's body ends the game; each leg knows
// whether it touches the ground.
struct LunarLander::World final : public b2ContactListener {
    explicit World(double gravity) : world(b2Vec2(0.0f, f(gravity))) { world.SetContactListener(this); }
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    void BeginContact(b2Contact* contact) override {
        b2Body* a = contact->GetFixtureA()->GetBody();
        b2Body* b = contact->GetFixtureB()->GetBody();
        if (a == lander || b == lander) game_over = true;
        for (int i = 0; i < 2; ++i) {
            if (a == legs[i] || b == legs[i]) ground_contact[i] = true;
        }
    }
    void EndContact(b2Contact* contact) override {
        b2Body* a = contact->GetFixtureA()->GetBody();
        b2Body* b = contact->GetFixtureB()->GetBody();
        for (int i = 0; i < 2; ++i) {
            if (a == legs[i] || b == legs[i]) ground_contact[i] = false;
        }
    }

    b2World world;
    b2Body* moon = nullptr;
    b2Body* lander = nullptr;
    b2Body* legs[2] = {nullptr, nullptr};
    bool ground_contact[2] = {false, false};
    bool game_over = false;
    bool has_prev_shaping = false;
    double prev_shaping = 0.0;
    double helipad_y = 0.0;
    double terrain[kChunks][2] = {};  // the surface's points, for drawing
    int64_t wind_idx = 0;
    int64_t torque_idx = 0;
};

LunarLander::LunarLander(const LunarLanderOptions& options)
    : Env(lander_observation_space(), lander_action_space(options.continuous), options.max_episode_steps),
      options_(options),
      episode_start_(rng_.state()) {}

LunarLander::~LunarLander() = default;

std::unique_ptr<Env> LunarLander::make(const char* text) {
    const EnvOptions o(text, "LunarLander-v3",
                       {"continuous", "gravity", "enable_wind", "wind_power", "turbulence_power", "max_episode_steps"});
    LunarLanderOptions options;
    options.continuous = o.flag("continuous", false);
    // Gymnasium asserts -12 < gravity < 0.
    options.gravity = o.real("gravity", -10.0, -12.0, 0.0);
    if (options.gravity <= -12.0 || options.gravity >= 0.0) {
        fail(ErrorKind::invalid_argument, "options: gravity=", options.gravity, " must lie strictly between -12 and 0");
    }
    options.enable_wind = o.flag("enable_wind", false);
    options.wind_power = o.real("wind_power", 15.0, 0.0, 20.0);
    options.turbulence_power = o.real("turbulence_power", 1.5, 0.0, 2.0);
    options.max_episode_steps = static_cast<int32_t>(o.integer("max_episode_steps", 1000, 0, INT32_MAX));
    return std::make_unique<LunarLander>(options);
}

void LunarLander::reset_model(uint64_t seed, float* obs) {
    if (seed != kSeedNone) rng_ = NumpyPcg64(seed);
    episode_start_ = rng_.state();
    actions_.clear();
    started_ = true;
    world_ = std::make_unique<World>(options_.gravity);
    World& w = *world_;

    // Terrain: 12 heights, the helipad chunks flattened, smoothed by 0.33
    // (not 1/3) with height[-1] wrapping to the last one as Python does.
    double height[kChunks + 1];
    for (double& h : height) h = rng_.uniform(0.0, kH / 2);
    double chunk_x[kChunks];
    for (int i = 0; i < kChunks; ++i) chunk_x[i] = kW / (kChunks - 1) * i;
    w.helipad_y = kH / 4;
    for (int i = kChunks / 2 - 2; i <= kChunks / 2 + 2; ++i) height[i] = w.helipad_y;
    double smooth_y[kChunks];
    for (int i = 0; i < kChunks; ++i) {
        const double before = i == 0 ? height[kChunks] : height[i - 1];
        smooth_y[i] = 0.33 * (before + height[i] + height[i + 1]);
        w.terrain[i][0] = chunk_x[i];
        w.terrain[i][1] = smooth_y[i];
    }
    b2BodyDef moon_def;
    w.moon = w.world.CreateBody(&moon_def);
    {
        b2EdgeShape bottom;
        bottom.SetTwoSided(b2Vec2(0.0f, 0.0f), b2Vec2(f(kW), 0.0f));
        b2FixtureDef fd;
        fd.shape = &bottom;  // pybox2d's defaults: friction 0.2, density 0
        w.moon->CreateFixture(&fd);
    }
    for (int i = 0; i < kChunks - 1; ++i) {
        b2EdgeShape edge;
        edge.SetTwoSided(b2Vec2(f(chunk_x[i]), f(smooth_y[i])), b2Vec2(f(chunk_x[i + 1]), f(smooth_y[i + 1])));
        b2FixtureDef fd;
        fd.shape = &edge;
        fd.density = 0.0f;
        fd.friction = 0.1f;
        w.moon->CreateFixture(&fd);
    }

    // The lander, pushed by a random force during the first step.
    const double initial_x = kViewportW / kScale / 2;
    const double initial_y = kViewportH / kScale;
    b2BodyDef lander_def;
    lander_def.type = b2_dynamicBody;
    lander_def.position.Set(f(initial_x), f(initial_y));
    lander_def.angle = 0.0f;
    w.lander = w.world.CreateBody(&lander_def);
    {
        b2Vec2 vertices[6];
        for (int i = 0; i < 6; ++i) vertices[i].Set(f(kLanderPoly[i][0] / kScale), f(kLanderPoly[i][1] / kScale));
        b2PolygonShape poly;
        poly.Set(vertices, 6);
        b2FixtureDef fd;
        fd.shape = &poly;
        fd.density = 5.0f;
        fd.friction = 0.1f;
        fd.filter.categoryBits = 0x0010;
        fd.filter.maskBits = 0x001;
        fd.restitution = 0.0f;
        w.lander->CreateFixture(&fd);
    }
    const double push_x = rng_.uniform(-kInitialRandom, kInitialRandom);
    const double push_y = rng_.uniform(-kInitialRandom, kInitialRandom);
    w.lander->ApplyForceToCenter(b2Vec2(f(push_x), f(push_y)), true);
    if (options_.enable_wind) {
        w.wind_idx = rng_.integers(-9999, 9999);
        w.torque_idx = rng_.integers(-9999, 9999);
    }

    // The legs, on spring-loaded revolute joints (legs[0] is i = -1).
    for (int k = 0; k < 2; ++k) {
        const double i = k == 0 ? -1.0 : 1.0;
        b2BodyDef leg_def;
        leg_def.type = b2_dynamicBody;
        leg_def.position.Set(f(kViewportW / kScale / 2 - i * kLegAway / kScale), f(initial_y));
        leg_def.angle = f(i * 0.05);
        b2Body* leg = w.world.CreateBody(&leg_def);
        b2PolygonShape box;
        box.SetAsBox(f(kLegW / kScale), f(kLegH / kScale));
        b2FixtureDef fd;
        fd.shape = &box;
        fd.density = 1.0f;
        fd.restitution = 0.0f;
        fd.filter.categoryBits = 0x0020;
        fd.filter.maskBits = 0x001;
        leg->CreateFixture(&fd);
        b2RevoluteJointDef rjd;
        rjd.bodyA = w.lander;
        rjd.bodyB = leg;
        rjd.localAnchorA.Set(0.0f, 0.0f);
        rjd.localAnchorB.Set(f(i * kLegAway / kScale), f(kLegDown / kScale));
        rjd.enableMotor = true;
        rjd.enableLimit = true;
        rjd.maxMotorTorque = f(kLegSpringTorque);
        rjd.motorSpeed = f(0.3 * i);
        if (k == 0) {
            rjd.lowerAngle = f(0.9 - 0.5);
            rjd.upperAngle = f(0.9);
        } else {
            rjd.lowerAngle = f(-0.9);
            rjd.upperAngle = f(-0.9 + 0.5);
        }
        w.world.CreateJoint(&rjd);
        w.legs[k] = leg;
    }
    // Gymnasium's reset returns the observation of one no-op step.
    (void)physics_step(0.0, 0.0, options_.continuous, obs);
}

StepResult LunarLander::step_model(const float* continuous, int32_t discrete, float* obs) {
    // Every action is recorded: the state is the episode's history.
    if (options_.continuous) {
        actions_.insert(actions_.end(), continuous, continuous + 2);
        const double main = std::clamp(static_cast<double>(continuous[0]), -1.0, 1.0);
        const double lateral = std::clamp(static_cast<double>(continuous[1]), -1.0, 1.0);
        return physics_step(main, lateral, true, obs);
    }
    actions_.push_back(static_cast<float>(discrete));
    // Discrete actions as the throttles they stand for: 2 main, 1 left, 3 right.
    return physics_step(discrete == 2 ? 1.0 : 0.0, discrete == 1 ? -1.0 : (discrete == 3 ? 1.0 : 0.0), false, obs);
}

StepResult LunarLander::physics_step(double main, double lateral, bool continuous_action, float* obs) {
    World& w = *world_;
    b2Body* lander = w.lander;
    if (options_.enable_wind && !(w.ground_contact[0] || w.ground_contact[1])) {
        const auto wi = static_cast<double>(w.wind_idx);
        const double wind_mag = std::tanh(std::sin(0.02 * wi) + std::sin(M_PI * 0.01 * wi)) * options_.wind_power;
        ++w.wind_idx;
        lander->ApplyForceToCenter(b2Vec2(f(wind_mag), 0.0f), true);
        const auto ti = static_cast<double>(w.torque_idx);
        const double torque_mag =
            std::tanh(std::sin(0.02 * ti) + std::sin(M_PI * 0.01 * ti)) * options_.turbulence_power;
        ++w.torque_idx;
        lander->ApplyTorque(f(torque_mag), true);
    }

    const double angle = static_cast<double>(lander->GetAngle());
    const double tip[2] = {std::sin(angle), std::cos(angle)};
    const double side[2] = {-tip[1], tip[0]};
    double dispersion[2];
    for (double& d : dispersion) d = rng_.uniform(-1.0, 1.0) / kScale;

    double m_power = 0.0;
    if (main > 0.0) {
        m_power = continuous_action ? (std::clamp(main, 0.0, 1.0) + 1.0) * 0.5 : 1.0;
        const double ox = tip[0] * (kMainEngineYLocation / kScale + 2 * dispersion[0]) + side[0] * dispersion[1];
        const double oy = -tip[1] * (kMainEngineYLocation / kScale + 2 * dispersion[0]) - side[1] * dispersion[1];
        const b2Vec2 pos = lander->GetPosition();
        const b2Vec2 at(f(static_cast<double>(pos.x) + ox), f(static_cast<double>(pos.y) + oy));
        lander->ApplyLinearImpulse(b2Vec2(f(-ox * kMainEnginePower * m_power), f(-oy * kMainEnginePower * m_power)), at,
                                   true);
    }
    double s_power = 0.0;
    const bool side_engine = continuous_action ? std::fabs(lateral) > 0.5 : lateral != 0.0;
    if (side_engine) {
        const double direction = lateral > 0.0 ? 1.0 : -1.0;
        s_power = continuous_action ? std::clamp(std::fabs(lateral), 0.5, 1.0) : 1.0;
        const double ox = tip[0] * dispersion[0] + side[0] * (3 * dispersion[1] + direction * kSideEngineAway / kScale);
        const double oy =
            -tip[1] * dispersion[0] - side[1] * (3 * dispersion[1] + direction * kSideEngineAway / kScale);
        const b2Vec2 pos = lander->GetPosition();
        // Gymnasium's 17 where SIDE_ENGINE_HEIGHT (14) was meant, kept: it
        // is part of the dynamics every published result used.
        const b2Vec2 at(f(static_cast<double>(pos.x) + ox - tip[0] * 17 / kScale),
                        f(static_cast<double>(pos.y) + oy + tip[1] * kSideEngineHeight / kScale));
        lander->ApplyLinearImpulse(b2Vec2(f(-ox * kSideEnginePower * s_power), f(-oy * kSideEnginePower * s_power)), at,
                                   true);
    }

    w.world.Step(f(1.0 / kFps), 6 * 30, 2 * 30);

    const b2Vec2 pos = lander->GetPosition();
    const b2Vec2 vel = lander->GetLinearVelocity();
    const double state[8] = {
        (static_cast<double>(pos.x) - kViewportW / kScale / 2) / (kViewportW / kScale / 2),
        (static_cast<double>(pos.y) - (w.helipad_y + kLegDown / kScale)) / (kViewportH / kScale / 2),
        static_cast<double>(vel.x) * (kViewportW / kScale / 2) / kFps,
        static_cast<double>(vel.y) * (kViewportH / kScale / 2) / kFps,
        static_cast<double>(lander->GetAngle()),
        20.0 * static_cast<double>(lander->GetAngularVelocity()) / kFps,
        w.ground_contact[0] ? 1.0 : 0.0,
        w.ground_contact[1] ? 1.0 : 0.0,
    };
    for (int i = 0; i < 8; ++i) obs[i] = static_cast<float>(state[i]);

    StepResult r;
    const double shaping = -100 * std::sqrt(state[0] * state[0] + state[1] * state[1]) -
                           100 * std::sqrt(state[2] * state[2] + state[3] * state[3]) - 100 * std::fabs(state[4]) +
                           10 * state[6] + 10 * state[7];
    r.reward = w.has_prev_shaping ? shaping - w.prev_shaping : 0.0;
    w.prev_shaping = shaping;
    w.has_prev_shaping = true;
    r.reward -= m_power * 0.30;
    r.reward -= s_power * 0.03;
    if (w.game_over || std::fabs(state[0]) >= 1.0) {
        r.terminated = true;
        r.reward = -100;
    }
    if (!lander->IsAwake()) {
        r.terminated = true;
        r.reward = +100;
    }
    return r;
}

void LunarLander::draw(uint8_t* rgb, int32_t width, int32_t height) const {
    // Gymnasium's picture: black sky over white ground, the pad's two
    // flags, the lander and legs in its purple and grey.
    const World& w = *world_;
    Canvas canvas(width, height, kW, kH);
    canvas.clear({255, 255, 255});
    for (int i = 0; i + 1 < kChunks; ++i) {
        const double sky[] = {w.terrain[i][0],     w.terrain[i][1],
                              w.terrain[i + 1][0], w.terrain[i + 1][1],
                              w.terrain[i + 1][0], kH,
                              w.terrain[i][0],     kH};
        canvas.polygon(sky, 4, {0, 0, 0});
    }
    const double pixel = kW / kViewportW;  // world units per pixel of the 600 px view
    for (const double x : {w.terrain[kChunks / 2 - 1][0], w.terrain[kChunks / 2 + 1][0]}) {
        const double top = w.helipad_y + 50 * pixel;
        canvas.line(x, w.helipad_y, x, top, {255, 255, 255}, pixel);
        const double flag[] = {x, top, x, top - 10 * pixel, x + 25 * pixel, top - 5 * pixel};
        canvas.polygon(flag, 3, {204, 204, 0});
    }
    for (const b2Body* body : {w.lander, w.legs[0], w.legs[1]}) {
        for (const b2Fixture* fx = body->GetFixtureList(); fx != nullptr; fx = fx->GetNext()) {
            const auto* poly = static_cast<const b2PolygonShape*>(fx->GetShape());
            double xy[2 * b2_maxPolygonVertices];
            for (int v = 0; v < poly->m_count; ++v) {
                const b2Vec2 p = b2Mul(body->GetTransform(), poly->m_vertices[v]);
                xy[2 * v] = static_cast<double>(p.x);
                xy[2 * v + 1] = static_cast<double>(p.y);
            }
            canvas.polygon(xy, poly->m_count, {128, 102, 230});
            canvas.polygon_outline(xy, poly->m_count, {77, 77, 128}, pixel);
        }
    }
    canvas.read_rgb(rgb);
}

namespace {

constexpr size_t kStateHeader = 11;  // 8 half-words, has_u32, buffered_u32, started

void put_u64(uint64_t v, double* out) {
    out[0] = static_cast<double>(v >> 32);
    out[1] = static_cast<double>(v & 0xFFFFFFFFu);
}

uint64_t get_u64(const double* in, size_t at) {
    for (size_t k = 0; k < 2; ++k) {
        const double v = in[k];
        if (!(v >= 0.0 && v <= 4294967295.0) || std::floor(v) != v) {
            fail(ErrorKind::invalid_argument, "state[", at + 2 + k, "] is ", v,
                 "; the random stream's words are whole numbers 0 .. 2^32 - 1");
        }
    }
    return (static_cast<uint64_t>(in[0]) << 32) | static_cast<uint64_t>(in[1]);
}

}  // namespace

size_t LunarLander::model_state_size() const {
    return kStateHeader + actions_.size();
}

void LunarLander::model_state(double* out) const {
    put_u64(episode_start_.state_high, out);
    put_u64(episode_start_.state_low, out + 2);
    put_u64(episode_start_.inc_high, out + 4);
    put_u64(episode_start_.inc_low, out + 6);
    out[8] = episode_start_.has_u32 ? 1.0 : 0.0;
    out[9] = static_cast<double>(episode_start_.buffered_u32);
    out[10] = started_ ? 1.0 : 0.0;
    for (size_t i = 0; i < actions_.size(); ++i) out[kStateHeader + i] = static_cast<double>(actions_[i]);
}

void LunarLander::set_model_state(const double* values, size_t len, int64_t elapsed, bool begun) {
    const auto per_step = static_cast<size_t>(action_space().size());
    if (len < kStateHeader || (len - kStateHeader) % per_step != 0 ||
        (len - kStateHeader) / per_step != static_cast<size_t>(elapsed)) {
        fail(ErrorKind::shape, "len is ", len + 2, " but a LunarLander state after ", elapsed, " steps has ",
             kStateHeader + 2 + per_step * static_cast<size_t>(elapsed), " values");
    }
    NumpyPcg64::State start;
    start.state_high = get_u64(values, 0);
    start.state_low = get_u64(values + 2, 2);
    start.inc_high = get_u64(values + 4, 4);
    start.inc_low = get_u64(values + 6, 6);
    if ((start.inc_low & 1u) == 0) {
        fail(ErrorKind::invalid_argument, "state[9] is ", values[7], "; a PCG64 increment is odd");
    }
    if (values[8] != 0.0 && values[8] != 1.0)
        fail(ErrorKind::invalid_argument, "state[10] is ", values[8], "; expected 0 or 1");
    if (!(values[9] >= 0.0 && values[9] <= 4294967295.0) || std::floor(values[9]) != values[9]) {
        fail(ErrorKind::invalid_argument, "state[11] is ", values[9], "; expected a whole number 0 .. 2^32 - 1");
    }
    if (values[10] != 0.0 && values[10] != 1.0)
        fail(ErrorKind::invalid_argument, "state[12] is ", values[10], "; expected 0 or 1");
    start.has_u32 = values[8] != 0.0;
    start.buffered_u32 = static_cast<uint32_t>(values[9]);
    const bool started = values[10] != 0.0;
    if (started != begun) {
        // A running or ended episode needs its reset replayed, and a state
        // before any reset cannot claim one.
        fail(ErrorKind::invalid_argument, "state[12] (reset happened) is ", values[10], " but state[1] (phase) says ",
             begun ? "an episode was begun" : "no reset yet");
    }
    std::vector<float> actions(len - kStateHeader);
    for (size_t i = 0; i < actions.size(); ++i) {
        const double v = values[kStateHeader + i];
        const auto a = static_cast<float>(v);
        const bool ok = options_.continuous ? std::isfinite(v) : (v >= 0.0 && v < 4.0 && std::floor(v) == v);
        if (!ok) fail(ErrorKind::invalid_argument, "state[", kStateHeader + 2 + i, "] (an action) is ", v);
        actions[i] = a;
    }
    // Replay into a fresh lander, then take its world: on any failure this
    // one is unchanged.
    LunarLander replay(options_);
    replay.rng_.set_state(start);
    float obs[8];
    if (started) {
        replay.reset_model(kSeedNone, obs);
        for (size_t i = 0; i < actions.size(); i += per_step) {
            (void)replay.step_model(&actions[i], static_cast<int32_t>(actions[i]), obs);
        }
    }
    rng_ = replay.rng_;
    world_ = std::move(replay.world_);
    episode_start_ = start;
    actions_ = std::move(replay.actions_);
    started_ = started;
}

}  // namespace pidail
