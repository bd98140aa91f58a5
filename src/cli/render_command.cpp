// pidail render: play one episode of a built-in environment and write every
// frame as a PNG file (through Cairo, which the library draws with too). The
// actions come from the environment's built-in expert, or from a seeded
// uniform random policy, or are zero (--policy; the default is the expert
// where there is one, else random).
#include <cairo.h>
#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "pidail/pidail.h"

namespace pidail::cli {

namespace {

struct RenderArgs {
    std::string id;
    std::string options;
    std::string out = "frames";
    uint64_t seed = 0;
    int32_t width = 600;
    int32_t height = 400;
    int64_t max_frames = 1001;
    std::string policy;  // "expert", "random", "zero"; empty: expert if any, else random
};

// A uniform random policy from a seeded stream (splitmix64), inside the
// action space (infinite bounds read as +-1).
class RandomPolicy {
public:
    explicit RandomPolicy(uint64_t seed) : state_(seed) {}
    void act(const pidail_space& space, std::vector<float>& action) {
        if (space.kind == PIDAIL_SPACE_DISCRETE) {
            action[0] = static_cast<float>(next() % static_cast<uint64_t>(space.n));
            return;
        }
        for (size_t i = 0; i < action.size(); ++i) {
            const double lo = std::isfinite(space.low[i]) ? static_cast<double>(space.low[i]) : -1.0;
            const double hi = std::isfinite(space.high[i]) ? static_cast<double>(space.high[i]) : 1.0;
            action[i] = static_cast<float>(lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53);
        }
    }

private:
    uint64_t next() {
        uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    uint64_t state_;
};

bool parse_number(const std::string& text, long long min, long long max, long long& out) {
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (errno != 0 || end == text.c_str() || *end != '\0' || v < min || v > max) return false;
    out = v;
    return true;
}

int usage_error(const std::string& message) {
    std::fprintf(stderr,
                 "pidail render: %s\nusage: pidail render ENV_ID [--options \"k=v ...\"] [--seed S] "
                 "[--size WxH] [--frames N] [--policy expert|random|zero] [--out DIR]\n",
                 message.c_str());
    return 2;
}

// Writes packed RGB24 pixels as a PNG.
bool write_png(const std::string& path, const std::vector<uint8_t>& rgb, int32_t width, int32_t height) {
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(s);
        return false;
    }
    cairo_surface_flush(s);
    unsigned char* data = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    for (int32_t y = 0; y < height; ++y) {
        auto* row = reinterpret_cast<uint32_t*>(data + static_cast<ptrdiff_t>(y) * stride);
        for (int32_t x = 0; x < width; ++x) {
            const uint8_t* p = &rgb[(static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 3];
            row[x] = (static_cast<uint32_t>(p[0]) << 16) | (static_cast<uint32_t>(p[1]) << 8) | p[2];
        }
    }
    cairo_surface_mark_dirty(s);
    const bool ok = cairo_surface_write_to_png(s, path.c_str()) == CAIRO_STATUS_SUCCESS;
    cairo_surface_destroy(s);
    return ok;
}

}  // namespace

int run_render(const Args& args) {
    RenderArgs a;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        const bool has_value = i + 1 < args.size();
        long long n = 0;
        if (arg == "--help" || arg == "-h") {
            std::printf(
                "usage: pidail render ENV_ID [--options \"k=v ...\"] [--seed S] [--size WxH] [--frames N] "
                "[--policy expert|random|zero] [--out DIR]\n"
                "Plays one episode and writes DIR/frame_00000.png, ... (DIR defaults to frames; N counts the "
                "reset's frame, default 1001). Actions: the built-in expert where there is one, else seeded "
                "uniform random (--policy).\n");
            return 0;
        }
        if (arg == "--options" && has_value) {
            a.options = args[++i];
        } else if (arg == "--policy" && has_value) {
            a.policy = args[++i];
            if (a.policy != "expert" && a.policy != "random" && a.policy != "zero") {
                return usage_error("--policy is '" + a.policy + "'; it takes expert, random or zero");
            }
        } else if (arg == "--out" && has_value) {
            a.out = args[++i];
        } else if (arg == "--seed" && has_value) {
            if (!parse_number(args[++i], 0, INT64_MAX, n)) return usage_error("--seed takes a number >= 0");
            a.seed = static_cast<uint64_t>(n);
        } else if (arg == "--frames" && has_value) {
            if (!parse_number(args[++i], 1, 100000, n)) return usage_error("--frames takes 1 .. 100000");
            a.max_frames = n;
        } else if (arg == "--size" && has_value) {
            const std::string v = args[++i];
            const size_t x = v.find('x');
            long long w = 0;
            long long h = 0;
            if (x == std::string::npos || !parse_number(v.substr(0, x), 1, 8192, w) ||
                !parse_number(v.substr(x + 1), 1, 8192, h)) {
                return usage_error("--size takes WxH, each 1 .. 8192");
            }
            a.width = static_cast<int32_t>(w);
            a.height = static_cast<int32_t>(h);
        } else if (!arg.empty() && arg[0] != '-' && a.id.empty()) {
            a.id = arg;
        } else if (!has_value && (arg == "--options" || arg == "--out" || arg == "--seed" || arg == "--frames" ||
                                  arg == "--size" || arg == "--policy")) {
            return usage_error(arg + " needs a value");
        } else {
            return usage_error("unexpected argument '" + arg + "'");
        }
    }
    if (a.id.empty()) {
        return usage_error(
            "which environment? CartPole-v1, Pendulum-v1, LunarLander-v3, HopperODE-v0, Walker2dODE-v0, "
            "HalfCheetahODE-v0 or AntODE-v0");
    }

    pidail_env* env = nullptr;
    pidail_status s = pidail_env_make(a.id.c_str(), a.options.c_str(), &env);
    if (s != PIDAIL_OK) return report_failure("render", s);
    pidail_policy* expert = nullptr;
    if (a.policy != "random" && a.policy != "zero") {
        s = pidail_expert_make(a.id.c_str(),
                               a.options.find("continuous=1") != std::string::npos ? "continuous=1" : nullptr, &expert);
        if (s == PIDAIL_ENOTFOUND && a.policy.empty()) {
            a.policy = "random";  // no built-in expert for this environment
        } else if (s != PIDAIL_OK) {
            pidail_env_free(env);
            return report_failure("render", s);
        } else {
            a.policy = "expert";
        }
    }
    if (mkdir(a.out.c_str(), 0777) != 0 && errno != EEXIST) {
        std::fprintf(stderr, "pidail render: cannot create directory '%s': %s\n", a.out.c_str(), std::strerror(errno));
        pidail_policy_free(expert);
        pidail_env_free(env);
        return 1;
    }
    pidail_space obs_space{};
    obs_space.struct_size = sizeof obs_space;
    pidail_space act_space{};
    act_space.struct_size = sizeof act_space;
    pidail_env_observation_space(env, &obs_space);
    pidail_env_action_space(env, &act_space);
    std::vector<float> obs(static_cast<size_t>(obs_space.dim));
    std::vector<float> action(static_cast<size_t>(act_space.dim));
    std::vector<uint8_t> rgb(static_cast<size_t>(a.width) * static_cast<size_t>(a.height) * 3);
    pidail_step_result r{};
    r.struct_size = sizeof r;
    RandomPolicy random(a.seed);
    double total = 0.0;
    int64_t frame = 0;
    int rc = 0;
    s = pidail_env_reset(env, a.seed, obs.data(), obs.size());
    while (s == PIDAIL_OK && frame < a.max_frames) {
        s = pidail_env_render(env, rgb.data(), rgb.size(), a.width, a.height);
        if (s != PIDAIL_OK) break;
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%05lld.png", static_cast<long long>(frame));
        if (!write_png(a.out + name, rgb, a.width, a.height)) {
            std::fprintf(stderr, "pidail render: could not write %s%s\n", a.out.c_str(), name);
            rc = 1;
            break;
        }
        ++frame;
        if (r.terminated || r.truncated || frame >= a.max_frames) break;
        if (expert != nullptr) {
            s = pidail_policy_act(expert, obs.data(), obs.size(), action.data(), action.size());
        } else if (a.policy == "random") {
            random.act(act_space, action);
        }  // zero: the action stays all zeros
        if (s == PIDAIL_OK) s = pidail_env_step(env, action.data(), action.size(), obs.data(), obs.size(), &r);
        total += r.reward;
    }
    if (s != PIDAIL_OK) rc = report_failure("render", s);
    if (rc == 0) {
        std::printf("wrote %lld frames (%d x %d) of %s, seed %llu, %s actions, to %s/ (return %.1f)\n",
                    static_cast<long long>(frame), a.width, a.height, a.id.c_str(),
                    static_cast<unsigned long long>(a.seed), a.policy.c_str(), a.out.c_str(), total);
    }
    pidail_policy_free(expert);
    pidail_env_free(env);
    return rc;
}

}  // namespace pidail::cli
