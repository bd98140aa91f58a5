// Tabular policies through policy files: every discretisation (k-means with
// and without standardisation, agglomerative L1 and cosine, a grid, a
// continuous table) saves and loads back to a policy that acts identically;
// a file written by hand from the layout in docs/formats.md loads; and
// damaged values in it are format errors naming the member.
#include "learn/policy_file.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "core/atomic_file.hpp"
#include "core/random.hpp"
#include "data/npz_archive.hpp"
#include "demo/collect.hpp"
#include "demo/experts.hpp"
#include "env/registry.hpp"
#include "learn/mlp_policy.hpp"
#include "learn/tabular.hpp"

namespace pidail {
namespace {

std::string temp_path(const char* name) {
    return ::testing::TempDir() + "pidail-policy-file-" + name + ".npz";
}

StridedPoints observations(const Dataset& ds, int64_t rows) {
    return StridedPoints{ds.columns().obs.data(), rows, ds.shape().obs_dim, ds.shape().obs_dim, 1};
}

// The demonstrations' observations plus noisy copies, to reach states both
// near and away from the centres.
std::vector<float> probe_observations(const Dataset& ds) {
    const int32_t d = ds.shape().obs_dim;
    std::vector<float> out(ds.columns().obs.begin(), ds.columns().obs.begin() + 300 * d);
    Rng rng(9, 0);
    for (int i = 0; i < 300 * d; ++i)
        out.push_back(out[static_cast<size_t>(i)] + static_cast<float>(rng.uniform01() - 0.5));
    return out;
}

void expect_same_actions(const Policy& a, const Policy& b, const Dataset& ds, const std::string& what) {
    const std::vector<float> probes = probe_observations(ds);
    const int32_t d = ds.shape().obs_dim;
    const int32_t m = a.action_space().size();
    ASSERT_EQ(b.obs_dim(), d) << what;
    ASSERT_EQ(b.action_space().size(), m) << what;
    std::vector<float> x(static_cast<size_t>(m));
    std::vector<float> y(static_cast<size_t>(m));
    for (size_t i = 0; i * static_cast<size_t>(d) < probes.size(); ++i) {
        a.act(&probes[i * static_cast<size_t>(d)], x.data());
        b.act(&probes[i * static_cast<size_t>(d)], y.data());
        ASSERT_EQ(x, y) << what << ", probe " << i;
    }
}

void expect_round_trip(const TabularPolicy& p, const Dataset& ds, const char* name) {
    const std::string path = temp_path(name);
    save_policy(p, path);
    const std::unique_ptr<Policy> back = load_policy(path);
    const auto* table = dynamic_cast<const TabularPolicy*>(back.get());
    ASSERT_NE(table, nullptr) << name;
    EXPECT_EQ(table->table(), p.table()) << name;
    EXPECT_EQ(table->action_space().describe(), p.action_space().describe()) << name;
    expect_same_actions(p, *back, ds, name);
    std::remove(path.c_str());
}

// The loader refuses non-finite weights, so the saver does too: a file that
// could never be read back is never written, and an old file stays.
TEST(MlpPolicyFile, NonFiniteWeightsAreNotSaved) {
    Mlp net({4, 8, 2}, Activation::tanh);
    Rng rng(1, 0);
    net.initialise(Init::orthogonal, rng, 1.0f);
    const std::string path = ::testing::TempDir() + "pidail-nan-policy.npz";
    save_policy(MlpPolicy(net, Space::discrete(2), {}, {}, {}), path);
    net.parameters()[5] = std::nanf("");
    EXPECT_PIDAIL_ERROR(ErrorKind::numeric, "the policy's network diverged: parameter 5 of 58 is nan",
                        save_policy(MlpPolicy(net, Space::discrete(2), {}, {}, {}), path));
    EXPECT_NO_THROW(load_policy(path));
}

TEST(TabularPolicyFile, EveryDiscretisationRoundTripsToTheSameActions) {
    const std::unique_ptr<Env> env = make_env("CartPole-v1", nullptr);
    const std::unique_ptr<Policy> expert = make_expert("CartPole-v1", nullptr);
    const Dataset demos = collect(*env, *expert, NoiseOptions{}, 5, 0, 0);
    TabularOptions o;
    KMeansOptions km;
    km.k = 40;
    km.n_init = 1;
    km.seed = 3;
    for (const bool standardize : {true, false}) {
        auto c =
            std::make_shared<Clustering>(Clustering::fit_kmeans(observations(demos, demos.size()), km, standardize));
        expect_round_trip(*train_tabular(demos, c, o, nullptr), demos, standardize ? "kmeans-standardized" : "kmeans");
    }
    for (const Metric metric : {Metric::l1, Metric::cosine}) {
        AgglomerativeOptions ag;
        ag.metric = metric;
        ag.linkage = Linkage::average;
        CutRequest cut;
        cut.n_clusters = 25;
        auto c = std::make_shared<Clustering>(
            Clustering::fit_agglomerative(observations(demos, 400), ag, metric == Metric::l1, cut));
        expect_round_trip(*train_tabular(demos, c, o, nullptr), demos, metric_name(metric));
    }
    o.grid_bins = 5;
    expect_round_trip(*train_tabular(demos, nullptr, o, nullptr), demos, "grid");

    const std::unique_ptr<Env> lander = make_env("LunarLander-v3", "continuous=1");
    const std::unique_ptr<Policy> pilot = make_expert("LunarLander-v3", "continuous=1");
    const Dataset flights = collect(*lander, *pilot, NoiseOptions{}, 2, 0, 0);
    TabularOptions grid;
    grid.grid_bins = 2;
    expect_round_trip(*train_tabular(flights, nullptr, grid, lander.get()), flights, "continuous");
}

// A tabular file as docs/formats.md describes it: a 2-bin grid over two
// features (4 states) and Discrete(3) actions. `change` edits the members
// before writing.
struct HandWritten {
    int32_t version = kPolicyFormatVersion;
    int32_t kind = 1;
    int32_t obs_dim = 2;
    int32_t action_kind = 0;
    int32_t action_count = 3;
    int32_t states_kind = 0;
    int32_t grid_bins = 2;
    int32_t centre_metric = 0;
    std::vector<float> grid_low = {0.0f, 0.0f};
    std::vector<float> grid_high = {1.0f, 1.0f};
    std::vector<float> table = {0.0f, 1.0f, 2.0f, 1.0f};
    std::vector<uint64_t> table_shape = {4, 1};
    std::vector<float> centres;
    std::vector<double> scaling_scale;
    std::vector<double> scaling_offset;

    void write(const std::string& path) const {
        std::vector<PlannedMember> plan;
        plan.push_back(PlannedMember{"policy_format_version", dtype_of<int32_t>(), {}, &version});
        plan.push_back(PlannedMember{"kind", dtype_of<int32_t>(), {}, &kind});
        plan.push_back(PlannedMember{"obs_dim", dtype_of<int32_t>(), {}, &obs_dim});
        plan.push_back(PlannedMember{"action_kind", dtype_of<int32_t>(), {}, &action_kind});
        plan.push_back(PlannedMember{"action_count", dtype_of<int32_t>(), {}, &action_count});
        plan.push_back(PlannedMember{"states_kind", dtype_of<int32_t>(), {}, &states_kind});
        plan.push_back(column("table", table, table_shape));
        if (states_kind == 0) {
            plan.push_back(PlannedMember{"grid_bins", dtype_of<int32_t>(), {}, &grid_bins});
            plan.push_back(column("grid_low", grid_low, {grid_low.size()}));
            plan.push_back(column("grid_high", grid_high, {grid_high.size()}));
        } else {
            plan.push_back(PlannedMember{"centre_metric", dtype_of<int32_t>(), {}, &centre_metric});
            plan.push_back(column("centres", centres, {centres.size() / 2, 2}));
            if (!scaling_scale.empty()) {
                plan.push_back(column("scaling_offset", scaling_offset, {scaling_offset.size()}));
                plan.push_back(column("scaling_scale", scaling_scale, {scaling_scale.size()}));
            }
        }
        replace_file_atomically(path, [&](const std::string& tmp) { write_archive(tmp, plan); });
    }
};

TEST(TabularPolicyFile, TheDocumentedLayoutLoadsAndActs) {
    const std::string path = temp_path("hand");
    HandWritten h;
    h.write(path);
    std::unique_ptr<Policy> p = load_policy(path);
    // Grid state index = bin0 * bins + bin1.
    const float cells[4][2] = {{0.2f, 0.2f}, {0.2f, 0.8f}, {0.8f, 0.2f}, {0.8f, 0.8f}};
    for (int s = 0; s < 4; ++s)
        EXPECT_EQ(p->act_discrete(cells[s]), static_cast<int32_t>(h.table[static_cast<size_t>(s)]));

    // Centres with standardisation: (x - offset) / scale, then the nearest centre.
    h.states_kind = 1;
    h.centres = {0.0f, 0.0f, 10.0f, 0.0f, 0.0f, 10.0f, 10.0f, 10.0f};
    h.scaling_offset = {1.0, 1.0};
    h.scaling_scale = {0.1, 0.1};
    h.write(path);
    p = load_policy(path);
    const float near[4][2] = {{1.0f, 1.0f}, {2.0f, 1.1f}, {0.9f, 2.0f}, {2.1f, 1.9f}};
    for (int s = 0; s < 4; ++s)
        EXPECT_EQ(p->act_discrete(near[s]), static_cast<int32_t>(h.table[static_cast<size_t>(s)]));
    std::remove(path.c_str());
}

TEST(TabularPolicyFile, DamagedValuesAreFormatErrorsNamingTheMember) {
    const std::string path = temp_path("damaged");
    const std::vector<std::pair<std::function<void(HandWritten&)>, std::string>> cases = {
        {[](HandWritten& h) { h.table[2] = 3.0f; }, "table[2] is 3; expected an action 0 .. 2"},
        {[](HandWritten& h) { h.table[1] = 0.5f; }, "table[1] is 0.5"},
        {[](HandWritten& h) {
             h.table.push_back(0.0f);
             h.table_shape = {5, 1};
         },
         "'table' has shape (5, 1); expected (4, m)"},
        {[](HandWritten& h) { h.grid_bins = 0; }, "grid_bins is 0"},
        {[](HandWritten& h) { h.grid_low[1] = std::numeric_limits<float>::quiet_NaN(); }, "grid_low[1] is nan"},
        {[](HandWritten& h) { h.states_kind = 7; }, "states_kind is 7"},
        {[](HandWritten& h) { h.kind = 5; }, "policy kind 5 is unknown"},
        {[](HandWritten& h) { h.obs_dim = 0; }, "obs_dim is 0"},
        {[](HandWritten& h) { h.action_count = 0; }, "action_count is 0"},
        {[](HandWritten& h) {
             h.states_kind = 1;
             h.centres = {0.0f, 0.0f, 1.0f, 1.0f, 2.0f, 2.0f, 3.0f, 3.0f};
             h.centre_metric = 4;
         },
         "centre_metric is 4"},
        {[](HandWritten& h) {
             h.states_kind = 1;
             h.centres = {0.0f, 0.0f, 1.0f, 1.0f, 2.0f, 2.0f, 3.0f, 3.0f};
             h.scaling_offset = {0.0, 0.0};
             h.scaling_scale = {1.0, 0.0};
         },
         "scaling_scale[1] is 0; expected > 0"},
        {[](HandWritten& h) {
             h.states_kind = 1;
             h.centres = {0.0f, 0.0f, 1.0f, 1.0f};  // 2 centres for a 4-row table
         },
         "'table' has shape (4, 1); expected (2, m)"},
    };
    for (const auto& [change, message] : cases) {
        HandWritten h;
        change(h);
        h.write(path);
        EXPECT_PIDAIL_ERROR(ErrorKind::format, message, load_policy(path));
    }
    std::remove(path.c_str());
}

}  // namespace
}  // namespace pidail
