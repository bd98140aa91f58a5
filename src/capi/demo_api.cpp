// C shims for pidail/demo.h: built-in experts and collecting demonstrations.
#include <memory>

#include "capi/barrier.hpp"
#include "capi/defs.hpp"
#include "capi/handles.hpp"
#include "demo/collect.hpp"
#include "demo/experts.hpp"
#include "pidail/demo.h"

namespace pidail::capi {

template <>
struct DefTraits<pidail_noise_def> {
    static constexpr const char* name = "pidail_noise_def";
    static pidail_noise_def defaults() {
        const NoiseOptions o;
        pidail_noise_def d{};
        d.struct_size = sizeof d;
        d.kind = PIDAIL_NOISE_NONE;
        d.epsilon = o.epsilon;
        d.sigma = o.sigma;
        d.region_fraction = o.region_fraction;
        d.regions = o.regions;
        d.seed = o.seed;
        d.deviation_norm = o.deviation_norm;
        d.region_episodes = o.region_episodes;
        return d;
    }
};

namespace {

NoiseOptions noise_options(const pidail_noise_def& d) {
    NoiseOptions o;
    const int32_t kind = enum_value(d.kind);
    switch (kind) {
        case PIDAIL_NOISE_NONE: o.kind = NoiseKind::none; break;
        case PIDAIL_NOISE_EPSILON: o.kind = NoiseKind::epsilon; break;
        case PIDAIL_NOISE_GAUSSIAN: o.kind = NoiseKind::gaussian; break;
        case PIDAIL_NOISE_INDECISIVE: o.kind = NoiseKind::indecisive; break;
        default:
            fail(ErrorKind::invalid_argument, "noise->kind is ", kind,
                 "; expected PIDAIL_NOISE_NONE, _EPSILON, _GAUSSIAN or _INDECISIVE (0..3)");
    }
    o.epsilon = d.epsilon;
    o.sigma = d.sigma;
    o.region_fraction = d.region_fraction;
    o.regions = d.regions;
    o.seed = d.seed;
    o.deviation_norm = d.deviation_norm;
    o.region_episodes = d.region_episodes;
    return o;
}

}  // namespace
}  // namespace pidail::capi

using pidail::capi::guarded;
using pidail::capi::require_non_null;

PIDAIL_DEFINE_DEF_INIT(noise);

extern "C" {

PIDAIL_API pidail_status pidail_expert_make(const char* env_id, const char* options, pidail_policy** out) {
    return guarded(__func__, [&] {
        require_non_null(env_id, "env_id");
        require_non_null(out, "out");
        *out = new pidail_policy(pidail::make_expert(env_id, options));
    });
}

PIDAIL_API pidail_status pidail_collect(pidail_env* env, const pidail_policy* demonstrator,
                                        const pidail_noise_def* noise, int32_t episodes, uint64_t seed,
                                        int32_t demonstrator_id, pidail_dataset** out) {
    return guarded(__func__, [&] {
        require_non_null(env, "env");
        require_non_null(demonstrator, "demonstrator");
        require_non_null(out, "out");
        const pidail_noise_def d = pidail::capi::read_def(noise);
        const pidail::NoiseOptions o = pidail::capi::noise_options(d);
        auto ds = std::make_unique<pidail_dataset>(
            pidail::collect(*env->value, demonstrator->get(), o, episodes, seed, demonstrator_id, pidail::Progress(),
                            noise == nullptr ? "noise (NULL, so none)" : "noise"));
        *out = ds.release();
    });
}

}  // extern "C"
