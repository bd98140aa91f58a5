// C shims for pidail/dataset.h: check arguments, call pidail::Dataset and the
// loaders, and convert between C and C++ types. Nothing else lives here.
#include <cstring>
#include <memory>

#include "capi/barrier.hpp"
#include "capi/defs.hpp"
#include "capi/handles.hpp"
#include "capi/matrix_views.hpp"
#include "capi/outputs.hpp"
#include "data/load.hpp"
#include "data/npz.hpp"
#include "pidail/dataset.h"

namespace pidail::capi {

template <>
struct DefTraits<pidail_dataset_load_def> {
    static constexpr const char* name = "pidail_dataset_load_def";
    static pidail_dataset_load_def defaults() {
        const LoadOptions o;
        pidail_dataset_load_def d{};
        d.struct_size = sizeof d;
        d.format = PIDAIL_FORMAT_AUTO;
        d.memory_limit = o.memory_limit;
        d.max_episode_steps = o.max_episode_steps;
        return d;
    }
};

namespace {

LoadOptions to_options(const pidail_dataset_load_def& d) {
    LoadOptions o;
    const int32_t format = enum_value(d.format);
    switch (format) {
        case PIDAIL_FORMAT_AUTO: o.format = FileFormat::automatic; break;
        case PIDAIL_FORMAT_NPZ: o.format = FileFormat::npz; break;
        case PIDAIL_FORMAT_MINARI: o.format = FileFormat::minari; break;
        case PIDAIL_FORMAT_D4RL: o.format = FileFormat::d4rl; break;
        default:
            fail(ErrorKind::invalid_argument, "def->format is ", format,
                 "; expected PIDAIL_FORMAT_AUTO, _NPZ, _MINARI or _D4RL (0..3)");
    }
    if (d.max_episode_steps < 0) {
        fail(ErrorKind::invalid_argument, "def->max_episode_steps is ", d.max_episode_steps, "; it must be >= 0");
    }
    o.memory_limit = d.memory_limit;
    o.max_episode_steps = d.max_episode_steps;
    return o;
}

}  // namespace
}  // namespace pidail::capi

using pidail::ErrorKind;
using pidail::fail;
using pidail::capi::guarded;
using pidail::capi::require_non_null;

PIDAIL_DEFINE_DEF_INIT(dataset_load);

extern "C" {

PIDAIL_API pidail_status pidail_dataset_create(pidail_dataset** out, int32_t obs_dim, pidail_action_kind kind,
                                               int32_t action_dim_or_count) {
    return guarded(__func__, [&] {
        require_non_null(out, "out");
        pidail::DatasetShape shape;
        shape.obs_dim = obs_dim;
        const int32_t kind_value = pidail::capi::enum_value(kind);
        if (kind_value == PIDAIL_ACTION_DISCRETE) {
            shape.kind = pidail::ActionKind::discrete;
            shape.action_count = action_dim_or_count;
        } else if (kind_value == PIDAIL_ACTION_CONTINUOUS) {
            shape.kind = pidail::ActionKind::continuous;
            shape.action_dim = action_dim_or_count;
        } else {
            fail(ErrorKind::invalid_argument, "kind is ", kind_value,
                 "; expected PIDAIL_ACTION_DISCRETE (0) or PIDAIL_ACTION_CONTINUOUS (1)");
        }
        if (obs_dim < 1 || obs_dim > pidail::kMaxDatasetDim) {
            fail(ErrorKind::invalid_argument, "obs_dim is ", obs_dim, "; it must lie in [1, ", pidail::kMaxDatasetDim,
                 "]");
        }
        if (action_dim_or_count < 1 || action_dim_or_count > pidail::kMaxDatasetDim) {
            fail(ErrorKind::invalid_argument, "action_dim_or_count is ", action_dim_or_count, "; it must lie in [1, ",
                 pidail::kMaxDatasetDim, "]");
        }
        *out = new pidail_dataset(pidail::Dataset(shape));
    });
}

PIDAIL_API pidail_status pidail_dataset_add_episode(pidail_dataset* ds, int64_t steps, const float* obs,
                                                    const void* actions, const float* rewards, bool terminated,
                                                    int32_t demonstrator_id, const uint8_t* deviated) {
    return guarded(__func__, [&] {
        require_non_null(ds, "ds");
        pidail::EpisodeInput ep;
        ep.steps = steps;
        ep.obs = obs;
        if (ds->value.shape().kind == pidail::ActionKind::discrete) {
            ep.discrete_actions = static_cast<const int32_t*>(actions);
        } else {
            ep.continuous_actions = static_cast<const float*>(actions);
        }
        ep.rewards = rewards;
        ep.terminated = terminated;
        ep.demonstrator = demonstrator_id;
        ep.deviated = deviated;
        ds->value.add_episode(ep);
    });
}

PIDAIL_API pidail_status pidail_dataset_view_get(const pidail_dataset* ds, pidail_dataset_view* out) {
    return guarded(__func__, [&] {
        require_non_null(ds, "ds");
        require_non_null(out, "out");
        pidail::capi::check_out_size(out, "pidail_dataset_view");
        const pidail::Dataset& d = ds->value;
        const auto& c = d.columns();
        const bool discrete = d.shape().kind == pidail::ActionKind::discrete;
        pidail_dataset_view v{};
        v.size = d.size();
        v.obs_dim = d.shape().obs_dim;
        v.action_dim = d.shape().action_dim;
        v.action_count = d.shape().action_count;
        v.kind = discrete ? PIDAIL_ACTION_DISCRETE : PIDAIL_ACTION_CONTINUOUS;
        v.obs = c.obs.data();
        v.next_obs = c.next_obs.data();
        v.discrete_actions = discrete ? c.discrete_actions.data() : nullptr;
        v.continuous_actions = discrete ? nullptr : c.continuous_actions.data();
        v.rewards = c.rewards.data();
        v.terminated = c.terminated.data();
        v.truncated = c.truncated.data();
        v.episode = c.episode.data();
        v.step = c.step.data();
        v.demonstrator = c.demonstrator.data();
        v.deviated = d.has_deviated() ? c.deviated.data() : nullptr;
        v.episode_count = d.episode_count();
        pidail::capi::write_out(out, v);
    });
}

PIDAIL_API pidail_status pidail_dataset_select(const pidail_dataset* ds, const uint8_t* keep, size_t n,
                                               pidail_dataset** out) {
    return guarded(__func__, [&] {
        require_non_null(ds, "ds");
        require_non_null(out, "out");
        *out = new pidail_dataset(ds->value.select(keep, n));
    });
}

PIDAIL_API pidail_status pidail_dataset_append(pidail_dataset* dst, const pidail_dataset* src) {
    return guarded(__func__, [&] {
        require_non_null(dst, "dst");
        require_non_null(src, "src");
        if (dst == src) fail(ErrorKind::invalid_argument, "src and dst are the same dataset");
        dst->value.append(src->value);
    });
}

PIDAIL_API pidail_status pidail_dataset_save(const pidail_dataset* ds, const char* path) {
    return guarded(__func__, [&] {
        require_non_null(ds, "ds");
        pidail::save_npz(ds->value, pidail::capi::require_path(path, "path"));
    });
}

PIDAIL_API pidail_status pidail_dataset_load(const char* path, const pidail_dataset_load_def* def,
                                             pidail_dataset** out) {
    return guarded(__func__, [&] {
        const std::string p = pidail::capi::require_path(path, "path");
        require_non_null(out, "out");
        const pidail::LoadOptions options = pidail::capi::to_options(pidail::capi::read_def(def));
        *out = new pidail_dataset(pidail::load_dataset(p, options));
    });
}

PIDAIL_API pidail_status pidail_dataset_observations(const pidail_dataset* ds, pidail_matrix_view* out) {
    return guarded(__func__, [&] {
        require_non_null(ds, "ds");
        require_non_null(out, "out");
        *out = pidail::capi::view_of(ds->value.observations());
    });
}

PIDAIL_API void pidail_dataset_free(pidail_dataset* ds) {
    delete ds;
}

}  // extern "C"
