#include "learn/policy_file.hpp"

#include <cmath>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "data/npz_archive.hpp"
#include "learn/mlp_policy.hpp"

namespace pidail {

namespace {

constexpr int32_t kMlpPolicy = 0;

std::vector<float> read_floats(const NpzReader& r, const std::string& key, uint64_t count) {
    const NpyHeader h = r.header_of(key);
    expect_shape(r, key, h, {count});
    std::vector<float> v;
    r.read(key, NpyTarget::float32, &v);
    for (size_t i = 0; i < v.size(); ++i) {
        if (!std::isfinite(v[i])) fail(ErrorKind::format, "'", r.source(), "': ", key, "[", i, "] is ", v[i]);
    }
    return v;
}

int64_t read_scalar(const NpzReader& r, const std::string& key) {
    if (!r.has(key)) fail(ErrorKind::format, "'", r.source(), "' has no '", key, "': not a pidail policy file");
    return r.scalar(key);
}

}  // namespace

void save_policy(const Policy& policy, const std::string& path) {
    const auto* mlp = dynamic_cast<const MlpPolicy*>(&policy);
    if (mlp == nullptr) {
        fail(ErrorKind::unsupported,
             "only trained networks are saved so far: a built-in expert is made again with pidail_expert_make, "
             "and tabular policies cannot be saved yet");
    }
    const Mlp& net = mlp->network();
    const Space& space = mlp->action_space();
    const int32_t version = kPolicyFormatVersion;
    const int32_t kind = kMlpPolicy;
    const int32_t activation = net.activation() == Activation::tanh ? 0 : 1;
    const int32_t action_kind = space.kind == SpaceKind::discrete ? 0 : 1;
    const int32_t action_count = space.kind == SpaceKind::discrete ? space.n : 0;
    const std::vector<int32_t>& sizes = net.sizes();
    std::vector<PlannedMember> plan;
    plan.push_back(PlannedMember{"policy_format_version", dtype_of<int32_t>(), {}, &version});
    plan.push_back(PlannedMember{"kind", dtype_of<int32_t>(), {}, &kind});
    plan.push_back(PlannedMember{"activation", dtype_of<int32_t>(), {}, &activation});
    plan.push_back(PlannedMember{"action_kind", dtype_of<int32_t>(), {}, &action_kind});
    plan.push_back(PlannedMember{"action_count", dtype_of<int32_t>(), {}, &action_count});
    plan.push_back(column("sizes", sizes, {sizes.size()}));
    plan.push_back(column("params", net.parameters(), {net.parameters().size()}));
    if (!mlp->obs_mean().empty()) {
        plan.push_back(column("obs_mean", mlp->obs_mean(), {mlp->obs_mean().size()}));
        plan.push_back(column("obs_std", mlp->obs_std(), {mlp->obs_std().size()}));
    }
    if (space.kind == SpaceKind::box) {
        plan.push_back(column("action_low", space.low, {space.low.size()}));
        plan.push_back(column("action_high", space.high, {space.high.size()}));
        plan.push_back(column("log_std", mlp->log_std(), {mlp->log_std().size()}));
    }
    replace_file_atomically(path, [&](const std::string& tmp) { write_archive(tmp, plan); });
}

std::unique_ptr<Policy> load_policy(const std::string& path, const LoadOptions& options) {
    const NpzReader r(open_npz_archive(path), path, options);
    const int64_t version = read_scalar(r, "policy_format_version");
    if (version != kPolicyFormatVersion) {
        fail(ErrorKind::format, "'", path, "' has policy_format_version ", version, "; this pidail reads ",
             kPolicyFormatVersion);
    }
    if (read_scalar(r, "kind") != kMlpPolicy) fail(ErrorKind::format, "'", path, "': unknown policy kind");
    const int64_t activation = read_scalar(r, "activation");
    const int64_t action_kind = read_scalar(r, "action_kind");
    const int64_t action_count = read_scalar(r, "action_count");
    if (activation != 0 && activation != 1) {
        fail(ErrorKind::format, "'", path, "': activation is ", activation, "; expected 0 (tanh) or 1 (relu)");
    }
    if (action_kind != 0 && action_kind != 1) {
        fail(ErrorKind::format, "'", path, "': action_kind is ", action_kind, "; expected 0 or 1");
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
    expect_shape(r, "params", r.header_of("params"), {count});
    Mlp net = [&] {
        try {
            return Mlp(sizes, activation == 0 ? Activation::tanh : Activation::relu);
        } catch (const Error& e) {
            fail(ErrorKind::format, "'", path, "': ", e.what());
        }
    }();
    const std::vector<float> params = read_floats(r, "params", static_cast<uint64_t>(net.parameter_count()));
    net.parameters() = params;
    const int32_t outputs = net.outputs();
    std::vector<float> mean;
    std::vector<float> sd;
    if (r.has("obs_mean")) {
        mean = read_floats(r, "obs_mean", static_cast<uint64_t>(net.inputs()));
        sd = read_floats(r, "obs_std", static_cast<uint64_t>(net.inputs()));
        for (size_t i = 0; i < sd.size(); ++i) {
            if (!(sd[i] > 0.0f)) fail(ErrorKind::format, "'", path, "': obs_std[", i, "] is ", sd[i], "; expected > 0");
        }
    }
    Space space;
    std::vector<float> log_std;
    if (action_kind == 0) {
        if (action_count != outputs) {
            fail(ErrorKind::format, "'", path, "': action_count is ", action_count, " but the network has ", outputs,
                 " outputs");
        }
        space = Space::discrete(outputs);
    } else {
        const auto dim = static_cast<uint64_t>(outputs);
        std::vector<float> low;
        std::vector<float> high;
        r.read("action_low", NpyTarget::float32, &low);
        r.read("action_high", NpyTarget::float32, &high);
        if (low.size() != dim || high.size() != dim) {
            fail(ErrorKind::format, "'", path, "': action bounds of ", low.size(), " and ", high.size(), " values for ",
                 dim, " outputs");
        }
        for (uint64_t i = 0; i < dim; ++i) {
            if (std::isnan(low[i]) || std::isnan(high[i]) || low[i] > high[i]) {
                fail(ErrorKind::format, "'", path, "': action bounds [", i, "] are [", low[i], ", ", high[i], "]");
            }
        }
        space = Space::box(std::move(low), std::move(high));
        log_std = read_floats(r, "log_std", dim);
    }
    return std::make_unique<MlpPolicy>(std::move(net), std::move(space), std::move(mean), std::move(sd),
                                       std::move(log_std));
}

}  // namespace pidail
