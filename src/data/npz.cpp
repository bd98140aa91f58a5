#include "data/npz.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zip.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/file_status.hpp"
#include "core/huge_pages.hpp"
#include "data/npy.hpp"
#include "data/npz_archive.hpp"
#include "data/zip_fd_sink.hpp"

namespace pidail {
namespace {

Dataset read_dataset(const NpzReader& r) {
    const int64_t version = r.scalar("format_version");
    if (version != kNpzFormatVersion) {
        fail(ErrorKind::format, "'", r.source(), "': format_version is ", version, "; this pidail reads version ",
             kNpzFormatVersion);
    }
    const int64_t action_count = r.scalar("action_count");
    if (action_count < 0 || action_count > kMaxDatasetDim) {
        fail(ErrorKind::format, "'", r.source(), "': action_count is ", action_count,
             "; it must be 0 (continuous actions) or a number of discrete actions up to ", kMaxDatasetDim);
    }

    const NpyHeader obs = r.header_of("obs");
    if (obs.shape.size() != 2) {
        fail(ErrorKind::format, "'", r.source(), "': 'obs' has shape ", describe_shape(obs.shape),
             "; expected (transitions, obs_dim)");
    }
    const uint64_t n = obs.shape[0];
    DatasetShape shape;
    if (obs.shape[1] < 1 || obs.shape[1] > static_cast<uint64_t>(kMaxDatasetDim)) {
        fail(ErrorKind::format, "'", r.source(), "': 'obs' has ", obs.shape[1], " columns; obs_dim must lie in [1, ",
             kMaxDatasetDim, "]");
    }
    shape.obs_dim = static_cast<int32_t>(obs.shape[1]);
    const NpyHeader actions = r.header_of("actions");
    if (action_count > 0) {
        shape.kind = ActionKind::discrete;
        shape.action_dim = 1;
        shape.action_count = static_cast<int32_t>(action_count);
        expect_shape(r, "actions", actions, {n});
    } else {
        shape.kind = ActionKind::continuous;
        shape.action_count = 0;
        if (actions.shape.size() != 2 || actions.shape[0] != n || actions.shape[1] < 1 ||
            actions.shape[1] > static_cast<uint64_t>(kMaxDatasetDim)) {
            fail(ErrorKind::format, "'", r.source(), "': 'actions' has shape ", describe_shape(actions.shape),
                 "; continuous actions (action_count 0) need (", n, ", action_dim)");
        }
        shape.action_dim = static_cast<int32_t>(actions.shape[1]);
    }
    expect_shape(r, "next_obs", r.header_of("next_obs"), obs.shape);
    for (const char* key : {"rewards", "terminated", "truncated", "episode", "step"}) {
        expect_shape(r, key, r.header_of(key), {n});
    }
    const bool has_demonstrator = r.has("demonstrator");
    const bool has_deviated = r.has("deviated");
    if (has_demonstrator) expect_shape(r, "demonstrator", r.header_of("demonstrator"), {n});
    if (has_deviated) expect_shape(r, "deviated", r.header_of("deviated"), {n});

    check_memory_plan(r.options(), shape, n, r.source().c_str());

    DatasetColumns c;
    r.read("obs", NpyTarget::float32, &c.obs);
    r.read("next_obs", NpyTarget::float32, &c.next_obs);
    if (shape.kind == ActionKind::discrete) {
        r.read("actions", NpyTarget::int32, &c.discrete_actions);
    } else {
        r.read("actions", NpyTarget::float32, &c.continuous_actions);
    }
    r.read("rewards", NpyTarget::float32, &c.rewards);
    r.read("terminated", NpyTarget::flag, &c.terminated);
    r.read("truncated", NpyTarget::flag, &c.truncated);
    r.read("episode", NpyTarget::int64, &c.episode);
    r.read("step", NpyTarget::int64, &c.step);
    if (has_demonstrator) {
        r.read("demonstrator", NpyTarget::int32, &c.demonstrator);
    } else {
        c.demonstrator.assign(n, 0);
    }
    if (has_deviated) r.read("deviated", NpyTarget::flag, &c.deviated);
    return Dataset(shape, std::move(c), has_deviated, ErrorKind::format);
}
}  // namespace

void save_npz(const Dataset& ds, const std::string& path) {
    const auto& c = ds.columns();
    const DatasetShape& s = ds.shape();
    const uint64_t n = static_cast<uint64_t>(ds.size());
    const uint64_t d = static_cast<uint64_t>(s.obs_dim);
    const int32_t version = kNpzFormatVersion;
    const int32_t action_count = s.kind == ActionKind::discrete ? s.action_count : 0;

    std::vector<PlannedMember> plan;
    plan.push_back(PlannedMember{"format_version", dtype_of<int32_t>(), {}, &version});
    plan.push_back(PlannedMember{"action_count", dtype_of<int32_t>(), {}, &action_count});
    plan.push_back(column("obs", c.obs, {n, d}));
    plan.push_back(column("next_obs", c.next_obs, {n, d}));
    if (s.kind == ActionKind::discrete) {
        plan.push_back(column("actions", c.discrete_actions, {n}));
    } else {
        plan.push_back(column("actions", c.continuous_actions, {n, static_cast<uint64_t>(s.action_dim)}));
    }
    plan.push_back(column("rewards", c.rewards, {n}));
    plan.push_back(column("terminated", c.terminated, {n}));
    plan.push_back(column("truncated", c.truncated, {n}));
    plan.push_back(column("episode", c.episode, {n}));
    plan.push_back(column("step", c.step, {n}));
    plan.push_back(column("demonstrator", c.demonstrator, {n}));
    if (ds.has_deviated()) plan.push_back(column("deviated", c.deviated, {n}));

    replace_file_atomically(path, [&](const std::string& tmp) { write_archive(tmp, plan); });
}

Dataset load_npz(const std::string& path, const LoadOptions& options) {
    return read_dataset(NpzReader(open_npz_archive(path), path, options));
}

Dataset load_npz_from_memory(const void* data, size_t size, const LoadOptions& options) {
    zip_error_t error;
    zip_error_init(&error);
    zip_source_t* src = zip_source_buffer_create(data, size, 0, &error);
    if (src == nullptr) {
        zip_error_fini(&error);
        throw std::bad_alloc();
    }
    Archive za(zip_open_from_source(src, ZIP_RDONLY | ZIP_CHECKCONS, &error));
    if (!za) {
        const int code = zip_error_code_zip(&error);
        zip_error_fini(&error);
        zip_source_free(src);
        fail_open("<memory>", code);
    }
    zip_error_fini(&error);
    return read_dataset(NpzReader(std::move(za), "<memory>", options));
}

}  // namespace pidail
