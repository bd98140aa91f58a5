// What every learner's C shim does around its training run: `out` checked,
// the def read (the defaults for NULL) and turned into options, the run,
// and the policy handed out only once the run succeeded (so a failure
// leaves *out untouched). `name` tells the learner how to name the def in
// messages.
#pragma once

#include <memory>
#include <utility>

#include "capi/barrier.hpp"
#include "capi/defs.hpp"
#include "capi/handles.hpp"

namespace pidail::capi {

template <class Def, class ToOptions, class Run>
void train_into(const Def* def, pidail_policy** out, const ToOptions& to_options, const Run& run) {
    require_non_null(out, "out");
    const Def d = read_def(def);
    const auto options = to_options(d);
    auto result = run(options, def == nullptr ? "def (NULL, so the default)" : "def");
    *out = std::make_unique<pidail_policy>(std::move(result.policy)).release();
}

}  // namespace pidail::capi
