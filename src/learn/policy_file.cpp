#include "learn/policy_file.hpp"

#include <cmath>
#include <type_traits>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "data/npz_archive.hpp"
#include "learn/mlp_policy.hpp"
#include "learn/tabular.hpp"

namespace pidail {

namespace {

constexpr int32_t kMlpPolicy = 0;
constexpr int32_t kTabularPolicy = 1;
constexpr int32_t kGridStates = 0;
constexpr int32_t kCentreStates = 1;
// Centre metrics as stored: the C API's order.
constexpr int32_t kMetricL2 = 0;
constexpr int32_t kMetricL1 = 1;
constexpr int32_t kMetricCosine = 2;
// action_squash as stored.
constexpr int32_t kSquashNone = 0;
constexpr int32_t kSquashTanh = 1;

// A member of the given shape, every value finite, as float or double.
template <class T>
std::vector<T> read_finite(const NpzReader& r, const std::string& key, const std::vector<uint64_t>& shape) {
    expect_shape(r, key, r.header_of(key), shape);
    std::vector<T> v;
    r.read(key, std::is_same_v<T, float> ? NpyTarget::float32 : NpyTarget::float64, &v);
    for (size_t i = 0; i < v.size(); ++i) {
        if (!std::isfinite(v[i])) fail(ErrorKind::format, "'", r.source(), "': ", key, "[", i, "] is ", v[i]);
    }
    return v;
}

std::vector<float> read_floats(const NpzReader& r, const std::string& key, const std::vector<uint64_t>& shape) {
    return read_finite<float>(r, key, shape);
}

int64_t read_scalar(const NpzReader& r, const std::string& key) {
    if (!r.has(key)) fail(ErrorKind::format, "'", r.source(), "' has no '", key, "': not a pidail policy file");
    return r.scalar(key);
}

std::vector<double> read_doubles(const NpzReader& r, const std::string& key, uint64_t count) {
    return read_finite<double>(r, key, {count});
}

// The members every policy file has: format version, kind, action space.
struct ActionMembers {
    int32_t kind = 0;
    int32_t count = 0;
};

void plan_action_space(const Space& space, const ActionMembers& members, std::vector<PlannedMember>& plan) {
    plan.push_back(PlannedMember{"action_kind", dtype_of<int32_t>(), {}, &members.kind});
    plan.push_back(PlannedMember{"action_count", dtype_of<int32_t>(), {}, &members.count});
    if (space.kind == SpaceKind::box) {
        plan.push_back(column("action_low", space.low, {space.low.size()}));
        plan.push_back(column("action_high", space.high, {space.high.size()}));
    }
}

ActionMembers action_members(const Space& space) {
    return ActionMembers{space.kind == SpaceKind::discrete ? 0 : 1, space.kind == SpaceKind::discrete ? space.n : 0};
}

// The stored action space: Discrete(action_count), or a box of `box_dim`
// values (the size its policy's other members imply).
Space read_action_space(const NpzReader& r, const std::string& path, int64_t box_dim_or_count) {
    const int64_t action_kind = read_scalar(r, "action_kind");
    const int64_t action_count = read_scalar(r, "action_count");
    if (action_kind != 0 && action_kind != 1) {
        fail(ErrorKind::format, "'", path, "': action_kind is ", action_kind, "; expected 0 or 1");
    }
    if (action_kind == 0) {
        if (action_count != box_dim_or_count) {
            fail(ErrorKind::format, "'", path, "': action_count is ", action_count, " but the policy has ",
                 box_dim_or_count, " action outputs");
        }
        return Space::discrete(static_cast<int32_t>(action_count));
    }
    const auto dim = static_cast<uint64_t>(box_dim_or_count);
    expect_shape(r, "action_low", r.header_of("action_low"), {dim});
    expect_shape(r, "action_high", r.header_of("action_high"), {dim});
    std::vector<float> low;
    std::vector<float> high;
    r.read("action_low", NpyTarget::float32, &low);
    r.read("action_high", NpyTarget::float32, &high);
    for (uint64_t i = 0; i < dim; ++i) {
        if (std::isnan(low[i]) || std::isnan(high[i]) || low[i] > high[i]) {
            fail(ErrorKind::format, "'", path, "': action bounds [", i, "] are [", low[i], ", ", high[i], "]");
        }
    }
    return Space::box(std::move(low), std::move(high));
}

void save_mlp(const MlpPolicy& mlp, const std::string& path) {
    const Mlp& net = mlp.network();
    const bool squashed = mlp.squash() == ActionSquash::tanh;
    const int32_t version = squashed ? 2 : 1;
    const int32_t squash = kSquashTanh;
    const int32_t kind = kMlpPolicy;
    const int32_t activation = net.activation() == Activation::tanh ? 0 : 1;
    const ActionMembers actions = action_members(mlp.action_space());
    const std::vector<int32_t>& sizes = net.sizes();
    std::vector<PlannedMember> plan;
    plan.push_back(PlannedMember{"policy_format_version", dtype_of<int32_t>(), {}, &version});
    plan.push_back(PlannedMember{"kind", dtype_of<int32_t>(), {}, &kind});
    plan.push_back(PlannedMember{"activation", dtype_of<int32_t>(), {}, &activation});
    plan_action_space(mlp.action_space(), actions, plan);
    plan.push_back(column("sizes", sizes, {sizes.size()}));
    plan.push_back(column("params", net.parameters(), {net.parameters().size()}));
    if (!mlp.obs_mean().empty()) {
        plan.push_back(column("obs_mean", mlp.obs_mean(), {mlp.obs_mean().size()}));
        plan.push_back(column("obs_std", mlp.obs_std(), {mlp.obs_std().size()}));
    }
    if (mlp.action_space().kind == SpaceKind::box && !mlp.log_std().empty()) {
        plan.push_back(column("log_std", mlp.log_std(), {mlp.log_std().size()}));
    }
    if (squashed) plan.push_back(PlannedMember{"action_squash", dtype_of<int32_t>(), {}, &squash});
    replace_file_atomically(path, [&](const std::string& tmp) { write_archive(tmp, plan); });
}

int32_t metric_code(Metric m) {
    switch (m) {
        case Metric::l2: return kMetricL2;
        case Metric::l1: return kMetricL1;
        case Metric::cosine: return kMetricCosine;
    }
    return kMetricL2;
}

void save_tabular(const TabularPolicy& policy, const std::string& path) {
    const int32_t version = 1;  // nothing of version 2's
    const int32_t kind = kTabularPolicy;
    const int32_t obs_dim = policy.obs_dim();
    const ActionMembers actions = action_members(policy.action_space());
    const auto columns = static_cast<uint64_t>(policy.action_space().size());
    const Discretizer& states = policy.discretizer();
    std::vector<PlannedMember> plan;
    plan.push_back(PlannedMember{"policy_format_version", dtype_of<int32_t>(), {}, &version});
    plan.push_back(PlannedMember{"kind", dtype_of<int32_t>(), {}, &kind});
    plan.push_back(PlannedMember{"obs_dim", dtype_of<int32_t>(), {}, &obs_dim});
    plan_action_space(policy.action_space(), actions, plan);
    plan.push_back(column("table", policy.table(), {policy.table().size() / columns, columns}));
    int32_t states_kind = 0;
    int32_t bins = 0;
    int32_t metric = 0;
    if (const auto* grid = dynamic_cast<const GridDiscretizer*>(&states)) {
        states_kind = kGridStates;
        bins = grid->bins();
        plan.push_back(PlannedMember{"grid_bins", dtype_of<int32_t>(), {}, &bins});
        plan.push_back(column("grid_low", grid->low(), {grid->low().size()}));
        plan.push_back(column("grid_high", grid->high(), {grid->high().size()}));
    } else {
        const NearestCentre& model = dynamic_cast<const ClusterDiscretizer&>(states).model();
        states_kind = kCentreStates;
        metric = metric_code(model.metric());
        plan.push_back(PlannedMember{"centre_metric", dtype_of<int32_t>(), {}, &metric});
        plan.push_back(column("centres", model.centres(),
                              {static_cast<uint64_t>(model.count()), static_cast<uint64_t>(model.cols())}));
        if (!model.scaling().identity()) {
            plan.push_back(column("scaling_offset", model.scaling().offset, {model.scaling().offset.size()}));
            plan.push_back(column("scaling_scale", model.scaling().scale, {model.scaling().scale.size()}));
        }
    }
    plan.push_back(PlannedMember{"states_kind", dtype_of<int32_t>(), {}, &states_kind});
    replace_file_atomically(path, [&](const std::string& tmp) { write_archive(tmp, plan); });
}

// A network file's action squash: absent (version 1 files never have it)
// or 0 is none.
ActionSquash read_squash(const NpzReader& r, const std::string& path, int64_t version) {
    if (!r.has("action_squash")) return ActionSquash::none;
    if (version < 2) {
        fail(ErrorKind::format, "'", path, "' has action_squash, which needs policy_format_version 2, but says ",
             version);
    }
    const int64_t squash = r.scalar("action_squash");
    if (squash == kSquashNone) return ActionSquash::none;
    if (squash == kSquashTanh) return ActionSquash::tanh;
    fail(ErrorKind::format, "'", path, "': action_squash is ", squash, "; expected 0 (none) or 1 (tanh)");
}

// Policy files hold at most kMaxNetworkParameters values in any one array
// (512 MB of floats), checked on the declared shape before anything is
// allocated: a small file of deflated zeros may declare gigabytes.
void check_declared_values(const std::string& path, const char* member, uint64_t values) {
    if (values > static_cast<uint64_t>(kMaxNetworkParameters)) {
        fail(ErrorKind::format, "'", path, "': '", member, "' declares ", values,
             " values; a policy file holds at most ", kMaxNetworkParameters, " (2^27) in one array");
    }
}

std::unique_ptr<Policy> load_mlp(const NpzReader& r, const std::string& path, int64_t version) {
    const ActionSquash squash = read_squash(r, path, version);
    const int64_t activation = read_scalar(r, "activation");
    if (activation != 0 && activation != 1) {
        fail(ErrorKind::format, "'", path, "': activation is ", activation, "; expected 0 (tanh) or 1 (relu)");
    }
    const NpyHeader sh = r.header_of("sizes");
    if (sh.shape.size() != 1 || sh.shape[0] < 2 || sh.shape[0] > 10) {
        fail(ErrorKind::format, "'", path, "': 'sizes' has shape ", describe_shape(sh.shape),
             "; expected (L,) with 2 <= L <= 10");
    }
    std::vector<int32_t> sizes;
    r.read("sizes", NpyTarget::int32, &sizes);
    // The parameter count the sizes imply, checked against the params
    // member before anything that large is allocated.
    uint64_t count = 0;
    for (size_t i = 0; i + 1 < sizes.size(); ++i) {
        if (sizes[i] < 1 || sizes[i + 1] < 1 || sizes[i] > (1 << 16) || sizes[i + 1] > (1 << 16)) {
            fail(ErrorKind::format, "'", path, "': sizes[", i, "..", i + 1, "] are ", sizes[i], ", ", sizes[i + 1],
                 "; expected 1 .. 65536");
        }
        count += static_cast<uint64_t>(sizes[i + 1]) * (static_cast<uint64_t>(sizes[i]) + 1);
    }
    check_declared_values(path, "params", count);
    expect_shape(r, "params", r.header_of("params"), {count});
    Mlp net = [&] {
        try {
            return Mlp(sizes, activation == 0 ? Activation::tanh : Activation::relu);
        } catch (const Error& e) {
            fail(ErrorKind::format, "'", path, "': ", e.what());
        }
    }();
    const std::vector<float> params = read_floats(r, "params", {static_cast<uint64_t>(net.parameter_count())});
    net.parameters() = params;
    const int32_t outputs = net.outputs();
    std::vector<float> mean;
    std::vector<float> sd;
    if (r.has("obs_mean")) {
        mean = read_floats(r, "obs_mean", {static_cast<uint64_t>(net.inputs())});
        sd = read_floats(r, "obs_std", {static_cast<uint64_t>(net.inputs())});
        for (size_t i = 0; i < sd.size(); ++i) {
            if (!(sd[i] > 0.0f)) fail(ErrorKind::format, "'", path, "': obs_std[", i, "] is ", sd[i], "; expected > 0");
        }
    }
    Space space = read_action_space(r, path, outputs);
    if (squash != ActionSquash::none && space.kind != SpaceKind::box) {
        fail(ErrorKind::format, "'", path, "': action_squash is 1 but the actions are ", space.describe(),
             "; only box actions are squashed");
    }
    // A squashed policy's log-std depends on the state and is not kept.
    std::vector<float> log_std;
    if (space.kind == SpaceKind::box && (squash == ActionSquash::none || r.has("log_std"))) {
        log_std = read_floats(r, "log_std", {static_cast<uint64_t>(outputs)});
    }
    try {
        return std::make_unique<MlpPolicy>(std::move(net), std::move(space), std::move(mean), std::move(sd),
                                           std::move(log_std), squash);
    } catch (const Error& e) {
        fail(ErrorKind::format, "'", path, "': ", e.what());
    }
}

Metric metric_of_code(int64_t code, const std::string& path) {
    if (code == kMetricL2) return Metric::l2;
    if (code == kMetricL1) return Metric::l1;
    if (code == kMetricCosine) return Metric::cosine;
    fail(ErrorKind::format, "'", path, "': centre_metric is ", code, "; expected 0 (L2), 1 (L1) or 2 (cosine)");
}

std::shared_ptr<const Discretizer> load_states(const NpzReader& r, const std::string& path, int32_t obs_dim) {
    const int64_t kind = read_scalar(r, "states_kind");
    const auto d = static_cast<uint64_t>(obs_dim);
    if (kind == kGridStates) {
        const int64_t bins = read_scalar(r, "grid_bins");
        if (bins < 1 || bins > (1 << 20)) {
            fail(ErrorKind::format, "'", path, "': grid_bins is ", bins, "; expected 1 .. 2^20");
        }
        std::vector<float> low = read_floats(r, "grid_low", {d});
        std::vector<float> high = read_floats(r, "grid_high", {d});
        try {
            return std::make_shared<GridDiscretizer>(std::move(low), std::move(high), static_cast<int32_t>(bins));
        } catch (const Error& e) {
            fail(ErrorKind::format, "'", path, "': ", e.what());
        }
    }
    if (kind != kCentreStates) {
        fail(ErrorKind::format, "'", path, "': states_kind is ", kind, "; expected 0 (grid) or 1 (centres)");
    }
    const Metric metric = metric_of_code(read_scalar(r, "centre_metric"), path);
    const NpyHeader ch = r.header_of("centres");
    if (ch.shape.size() != 2 || ch.shape[0] < 1 || ch.shape[0] > (1u << 24) || ch.shape[1] != d) {
        fail(ErrorKind::format, "'", path, "': 'centres' has shape ", describe_shape(ch.shape), "; expected (k, ", d,
             ") with 1 <= k <= 2^24");
    }
    check_declared_values(path, "centres", ch.shape[0] * d);
    std::vector<float> centres = read_floats(r, "centres", {ch.shape[0], d});
    FeatureScaling scaling;
    if (r.has("scaling_offset") || r.has("scaling_scale")) {
        scaling.offset = read_doubles(r, "scaling_offset", d);
        scaling.scale = read_doubles(r, "scaling_scale", d);
        for (size_t i = 0; i < scaling.scale.size(); ++i) {
            if (!(scaling.scale[i] > 0.0)) {
                fail(ErrorKind::format, "'", path, "': scaling_scale[", i, "] is ", scaling.scale[i], "; expected > 0");
            }
        }
    }
    return std::make_shared<ClusterDiscretizer>(NearestCentre(std::move(scaling), std::move(centres), obs_dim, metric));
}

std::unique_ptr<Policy> load_tabular(const NpzReader& r, const std::string& path) {
    const int64_t obs_dim = read_scalar(r, "obs_dim");
    if (obs_dim < 1 || obs_dim > (1 << 16)) {
        fail(ErrorKind::format, "'", path, "': obs_dim is ", obs_dim, "; expected 1 .. 65536");
    }
    const std::shared_ptr<const Discretizer> states = load_states(r, path, static_cast<int32_t>(obs_dim));
    const NpyHeader th = r.header_of("table");
    if (th.shape.size() != 2 || th.shape[0] != static_cast<uint64_t>(states->states()) || th.shape[1] < 1 ||
        th.shape[1] > (1 << 16)) {
        fail(ErrorKind::format, "'", path, "': 'table' has shape ", describe_shape(th.shape), "; expected (",
             states->states(), ", m): a row per state");
    }
    const int64_t action_kind = read_scalar(r, "action_kind");
    const int64_t columns = static_cast<int64_t>(th.shape[1]);
    if (action_kind == 0 && columns != 1) {
        fail(ErrorKind::format, "'", path, "': a discrete policy's table has one column, not ", columns);
    }
    const int64_t count = action_kind == 0 ? read_scalar(r, "action_count") : columns;
    if (action_kind == 0 && (count < 1 || count > (1 << 24))) {
        fail(ErrorKind::format, "'", path, "': action_count is ", count, "; expected 1 .. 2^24");
    }
    Space space = read_action_space(r, path, count);
    check_declared_values(path, "table", th.shape[0] * th.shape[1]);
    std::vector<float> table = read_floats(r, "table", {th.shape[0], th.shape[1]});
    if (space.kind == SpaceKind::discrete) {
        for (size_t i = 0; i < table.size(); ++i) {
            if (table[i] < 0.0f || table[i] >= static_cast<float>(space.n) || table[i] != std::floor(table[i])) {
                fail(ErrorKind::format, "'", path, "': table[", i, "] is ", table[i], "; expected an action 0 .. ",
                     space.n - 1);
            }
        }
    }
    return std::make_unique<TabularPolicy>(states, std::move(space), static_cast<int32_t>(obs_dim), std::move(table));
}

}  // namespace

void save_policy(const Policy& policy, const std::string& path) {
    if (const auto* mlp = dynamic_cast<const MlpPolicy*>(&policy)) {
        // The loader refuses them, so a file holding them could never be read.
        check_finite_parameters(mlp->network().parameters(), "the policy's network");
        return save_mlp(*mlp, path);
    }
    if (const auto* table = dynamic_cast<const TabularPolicy*>(&policy)) return save_tabular(*table, path);
    fail(ErrorKind::unsupported,
         "only trained networks and tabular policies are saved: a built-in expert is made again by name with "
         "pidail_expert_make, and a host's policy lives in the host");
}

namespace {

std::unique_ptr<Policy> read_policy(const NpzReader& r, const std::string& path) {
    const int64_t version = read_scalar(r, "policy_format_version");
    if (version < 1 || version > kPolicyFormatVersion) {
        fail(ErrorKind::format, "'", path, "' has policy_format_version ", version, "; this pidail reads 1 .. ",
             kPolicyFormatVersion);
    }
    const int64_t kind = read_scalar(r, "kind");
    if (kind == kMlpPolicy) return load_mlp(r, path, version);
    if (kind == kTabularPolicy) return load_tabular(r, path);
    fail(ErrorKind::format, "'", path, "': policy kind ", kind, " is unknown; expected 0 (network) or 1 (tabular)");
}

}  // namespace

std::unique_ptr<Policy> load_policy(const std::string& path, const LoadOptions& options) {
    return read_policy(NpzReader(open_npz_archive(path), path, options), path);
}

std::unique_ptr<Policy> load_policy_from_memory(const void* data, size_t size, const std::string& name) {
    return read_policy(NpzReader(open_npz_buffer(data, size, name), name, LoadOptions()), name);
}

}  // namespace pidail
