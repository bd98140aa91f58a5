// Network policies through policy files, both layout versions: a
// tanh-squashed policy (SAC's) acts tanh(output) on its bounds and round-
// trips as a version-2 file with action_squash; an unsquashed one is still
// written as version 1, which older readers take; a version-1 file written
// by hand from docs/formats.md loads and acts as before; and hostile files
// (the squash where it cannot be, a version from the future, truncations,
// sizes that declare billions of parameters) are format errors naming the
// member, never crashes or huge allocations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "core/atomic_file.hpp"
#include "core/random.hpp"
#include "data/npz_archive.hpp"
#include "learn/mlp_policy.hpp"
#include "learn/policy_file.hpp"

namespace pidail {
namespace {

std::string temp_path(const char* name) {
    return ::testing::TempDir() + "pidail-network-policy-" + name + ".npz";
}

Mlp small_network(uint64_t seed) {
    Rng rng(seed, 0);
    Mlp net({3, 8, 2}, Activation::relu);
    net.initialise(Init::torch_linear, rng, 1.0f);
    return net;
}

Space bounds() {
    return Space::box({-2.0f, 0.0f}, {2.0f, 10.0f});
}

std::unique_ptr<MlpPolicy> squashed(uint64_t seed) {
    return std::make_unique<MlpPolicy>(small_network(seed), bounds(), std::vector<float>{}, std::vector<float>{},
                                       std::vector<float>{}, ActionSquash::tanh);
}

// An unsquashed Gaussian policy acts its mean clipped to the bounds where
// they are finite (stable-baselines3's predict()), the raw mean where not.
TEST(GaussianPolicy, ActsTheMeanClippedToFiniteBounds) {
    const Space tight =
        Space::box({-0.05f, -std::numeric_limits<float>::infinity()}, {0.05f, std::numeric_limits<float>::infinity()});
    const MlpPolicy clipped(small_network(3), tight, {}, {}, {0.0f, 0.0f});
    const MlpPolicy open(small_network(3), Space::box({-1e30f, -1e30f}, {1e30f, 1e30f}), {}, {}, {0.0f, 0.0f});
    int outside = 0;
    for (int i = 0; i < 50; ++i) {
        const float obs[3] = {0.4f * static_cast<float>(i % 7) - 1.2f, 0.3f * static_cast<float>(i % 5), -0.5f};
        float a[2];
        float raw[2];
        clipped.act(obs, a);
        open.act(obs, raw);
        EXPECT_EQ(a[0], std::min(std::max(raw[0], -0.05f), 0.05f));
        EXPECT_EQ(a[1], raw[1]);  // unbounded: the mean itself
        outside += raw[0] < -0.05f || raw[0] > 0.05f;
    }
    EXPECT_GT(outside, 10);  // the clip is exercised
}

TEST(SquashedPolicy, ActsTanhOfTheOutputOnTheBounds) {
    const std::unique_ptr<MlpPolicy> p = squashed(1);
    Rng rng(2, 0);
    std::vector<float> scratch(static_cast<size_t>(p->network().scratch_size()));
    for (int i = 0; i < 50; ++i) {
        // Large inputs too: the outputs saturate and the actions must stay inside the bounds.
        const float scale = i < 25 ? 1.0f : 100.0f;
        const float obs[3] = {scale * static_cast<float>(rng.uniform01() - 0.5),
                              scale * static_cast<float>(rng.uniform01() - 0.5),
                              scale * static_cast<float>(rng.uniform01() - 0.5)};
        float out[2];
        p->network().forward_one(obs, out, scratch.data());
        float action[2];
        p->act(obs, action);
        const double a0 = -2.0 + (std::tanh(static_cast<double>(out[0])) + 1.0) * 0.5 * 4.0;
        const double a1 = 0.0 + (std::tanh(static_cast<double>(out[1])) + 1.0) * 0.5 * 10.0;
        EXPECT_NEAR(action[0], a0, 1e-5);
        EXPECT_NEAR(action[1], a1, 1e-5);
        EXPECT_TRUE(p->action_space().contains(action));
    }
    // scale_to_bounds keeps the ends and the middle, and clamps rounding.
    const float unit[2] = {-1.0f, 1.0f};
    float action[2];
    scale_to_bounds(bounds(), unit, action);
    EXPECT_EQ(action[0], -2.0f);
    EXPECT_EQ(action[1], 10.0f);
    const Space odd = Space::box({0.1f, -0.3f}, {0.7f, 1e-7f});
    for (float u = -1.0f; u <= 1.0f; u += 1.0f / 64) {
        const float v[2] = {u, u};
        scale_to_bounds(odd, v, action);
        EXPECT_TRUE(odd.contains(action)) << u;
    }
}

TEST(SquashedPolicy, NeedsBoxActionsWithFiniteBounds) {
    const float inf = std::numeric_limits<float>::infinity();
    EXPECT_PIDAIL_ERROR(
        ErrorKind::invalid_argument, "needs finite action bounds; [1] is [0, inf]",
        MlpPolicy(small_network(1), Space::box({-1.0f, 0.0f}, {1.0f, inf}), {}, {}, {}, ActionSquash::tanh));
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "needs box actions",
                        MlpPolicy(small_network(1), Space::discrete(2), {}, {}, {}, ActionSquash::tanh));
}

// The members of a network file as docs/formats.md lists them; `squash` < 0
// leaves action_squash out.
struct HandWritten {
    int32_t version = 1;
    int32_t kind = 0;
    int32_t activation = 1;
    int32_t action_kind = 1;
    int32_t action_count = 0;
    std::vector<float> action_low = {-2.0f, 0.0f};
    std::vector<float> action_high = {2.0f, 10.0f};
    std::vector<int32_t> sizes = {3, 8, 2};
    std::vector<float> params = small_network(4).parameters();
    std::vector<float> log_std = {-0.5f, -0.5f};
    bool with_log_std = true;
    int32_t squash = -1;

    void write(const std::string& path) const {
        std::vector<PlannedMember> plan;
        plan.push_back(PlannedMember{"policy_format_version", dtype_of<int32_t>(), {}, &version});
        plan.push_back(PlannedMember{"kind", dtype_of<int32_t>(), {}, &kind});
        plan.push_back(PlannedMember{"activation", dtype_of<int32_t>(), {}, &activation});
        plan.push_back(PlannedMember{"action_kind", dtype_of<int32_t>(), {}, &action_kind});
        plan.push_back(PlannedMember{"action_count", dtype_of<int32_t>(), {}, &action_count});
        plan.push_back(column("action_low", action_low, {action_low.size()}));
        plan.push_back(column("action_high", action_high, {action_high.size()}));
        plan.push_back(column("sizes", sizes, {sizes.size()}));
        plan.push_back(column("params", params, {params.size()}));
        if (with_log_std) plan.push_back(column("log_std", log_std, {log_std.size()}));
        if (squash >= 0) plan.push_back(PlannedMember{"action_squash", dtype_of<int32_t>(), {}, &squash});
        replace_file_atomically(path, [&](const std::string& tmp) { write_archive(tmp, plan); });
    }
};

int64_t stored_version(const std::string& path) {
    const NpzReader r(open_npz_archive(path), path, LoadOptions());
    return r.scalar("policy_format_version");
}

TEST(NetworkPolicyFile, SquashedPoliciesRoundTripAsVersionTwo) {
    const std::string path = temp_path("squashed");
    const std::unique_ptr<MlpPolicy> p = squashed(5);
    save_policy(*p, path);
    EXPECT_EQ(stored_version(path), 2);
    {
        const NpzReader r(open_npz_archive(path), path, LoadOptions());
        EXPECT_EQ(r.scalar("action_squash"), 1);
        EXPECT_FALSE(r.has("log_std"));  // a squashed policy's log-std depends on the state: not kept
    }
    const std::unique_ptr<Policy> loaded = load_policy(path);
    const auto* mlp = dynamic_cast<const MlpPolicy*>(loaded.get());
    ASSERT_NE(mlp, nullptr);
    EXPECT_EQ(mlp->squash(), ActionSquash::tanh);
    EXPECT_EQ(mlp->network().parameters(), p->network().parameters());
    Rng rng(6, 0);
    for (int i = 0; i < 20; ++i) {
        const float obs[3] = {static_cast<float>(rng.uniform01()), static_cast<float>(rng.uniform01()), -1.0f};
        float a[2];
        float b[2];
        p->act(obs, a);
        loaded->act(obs, b);
        EXPECT_EQ(a[0], b[0]);
        EXPECT_EQ(a[1], b[1]);
    }
    std::remove(path.c_str());
}

TEST(NetworkPolicyFile, UnsquashedPoliciesStayVersionOne) {
    const std::string path = temp_path("plain");
    const MlpPolicy plain(small_network(7), bounds(), {}, {}, {-1.0f, -1.0f});
    save_policy(plain, path);
    EXPECT_EQ(stored_version(path), 1);
    {
        const NpzReader r(open_npz_archive(path), path, LoadOptions());
        EXPECT_FALSE(r.has("action_squash"));
    }
    const std::unique_ptr<Policy> loaded = load_policy(path);
    EXPECT_EQ(dynamic_cast<const MlpPolicy&>(*loaded).squash(), ActionSquash::none);
    std::remove(path.c_str());
}

// A file of the first layout, as pidail 0.2 wrote it: acts on its outputs.
TEST(NetworkPolicyFile, VersionOneFilesLoadAndActAsBefore) {
    const std::string path = temp_path("v1");
    HandWritten h;
    h.write(path);
    const std::unique_ptr<Policy> p = load_policy(path);
    const Mlp net = small_network(4);
    std::vector<float> scratch(static_cast<size_t>(net.scratch_size()));
    const float obs[3] = {0.3f, -0.2f, 0.9f};
    float expected[2];
    net.forward_one(obs, expected, scratch.data());
    float action[2];
    p->act(obs, action);
    // The mean, clipped to the bounds [-2, 2] x [0, 10].
    EXPECT_EQ(action[0], std::min(std::max(expected[0], -2.0f), 2.0f));
    EXPECT_EQ(action[1], std::min(std::max(expected[1], 0.0f), 10.0f));
    EXPECT_EQ(dynamic_cast<const MlpPolicy&>(*p).log_std(), h.log_std);
    // Version 2 with the squash written by hand: tanh onto the bounds.
    h.version = 2;
    h.squash = 1;
    h.with_log_std = false;
    h.write(path);
    load_policy(path)->act(obs, action);
    EXPECT_NEAR(action[0], -2.0 + (std::tanh(static_cast<double>(expected[0])) + 1.0) * 2.0, 1e-6);
    // ... and action_squash 0 is no squash.
    h.squash = 0;
    h.with_log_std = true;
    h.write(path);
    load_policy(path)->act(obs, action);
    EXPECT_EQ(action[0], std::min(std::max(expected[0], -2.0f), 2.0f));
    std::remove(path.c_str());
}

TEST(NetworkPolicyFile, HostileFilesAreFormatErrorsNamingTheMember) {
    const std::string path = temp_path("hostile");
    const float inf = std::numeric_limits<float>::infinity();
    const std::vector<std::pair<std::function<void(HandWritten&)>, std::string>> cases = {
        {[](HandWritten& h) { h.squash = 1; }, "has action_squash, which needs policy_format_version 2, but says 1"},
        {[](HandWritten& h) {
             h.version = 2;
             h.squash = 2;
         },
         "action_squash is 2; expected 0 (none) or 1 (tanh)"},
        {[](HandWritten& h) {
             h.version = 2;
             h.squash = 1;
             h.action_kind = 0;
             h.action_count = 2;
         },
         "action_squash is 1 but the actions are Discrete(2)"},
        {[&](HandWritten& h) {
             h.version = 2;
             h.squash = 1;
             h.action_high[1] = inf;
         },
         "needs finite action bounds; [1] is [0, inf]"},
        {[](HandWritten& h) { h.version = 3; }, "has policy_format_version 3; this pidail reads 1 .. 2"},
        {[](HandWritten& h) { h.version = 0; }, "has policy_format_version 0"},
        {[](HandWritten& h) { h.with_log_std = false; }, "has no member 'log_std"},  // unsquashed box policies need it
        {[](HandWritten& h) {
             h.version = 2;
             h.squash = 1;
             h.log_std = {0.0f};
         },
         "'log_std' has shape (1,)"},
        // Four billion parameters declared: refused before anything is allocated, whatever the params
        // member says (a small file of deflated zeros can declare a params member of gigabytes).
        {[](HandWritten& h) {
             h.sizes = {65536, 65536, 2};
         },
         "'params' declares 4295163906 values; a policy file holds at most 134217728 (2^27) in one array"},
        // Within the bound, the params member must hold what the sizes declare.
        {[](HandWritten& h) {
             h.sizes = {3, 4096, 2};
         },
         "'params' has shape (50,); expected (24578,)"},
        {[](HandWritten& h) {
             h.sizes = {3, 65537, 2};
         },
         "sizes[0..1] are 3, 65537; expected 1 .. 65536"},
        {[](HandWritten& h) { h.params[5] = std::numeric_limits<float>::quiet_NaN(); }, "params[5] is nan"},
    };
    for (const auto& [change, message] : cases) {
        HandWritten h;
        change(h);
        h.write(path);
        EXPECT_PIDAIL_ERROR(ErrorKind::format, message, load_policy(path));
    }
    std::remove(path.c_str());
}

TEST(NetworkPolicyFile, TruncatedSquashedFilesAreFormatErrors) {
    const std::string path = temp_path("whole");
    const std::string cut = temp_path("cut");
    save_policy(*squashed(8), path);
    std::ifstream in(path, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 500u);
    for (size_t n = 0; n < bytes.size(); n += 37) {
        {
            std::ofstream out(cut, std::ios::binary | std::ios::trunc);
            out.write(bytes.data(), static_cast<std::streamsize>(n));
        }
        try {
            load_policy(cut);
            ADD_FAILURE() << "a file cut to " << n << " of " << bytes.size() << " bytes loaded";
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), ErrorKind::format) << n << ": " << e.what();
        }
    }
    std::remove(path.c_str());
    std::remove(cut.c_str());
}

}  // namespace
}  // namespace pidail
