// Turns a C progress callback (pidail_progress_fn + user_data) into the
// library's Progress: each report becomes a pidail_progress struct, and a
// non-zero return cancels the work.
#pragma once

#include <memory>
#include <vector>

#include "capi/handles.hpp"
#include "core/progress.hpp"
#include "pidail/base.h"

namespace pidail::capi {

inline Progress progress_from(pidail_progress_fn fn, void* user_data) {
    if (fn == nullptr) return Progress();
    // The handles lent so far, emptied after their callbacks: they live as
    // long as the Progress, that is until the learner's call returns.
    auto spent = std::make_shared<std::vector<std::unique_ptr<pidail_policy>>>();
    return Progress([fn, user_data, spent](const ProgressReport& r) {
        pidail_progress p{};
        p.struct_size = sizeof p;
        p.stage = r.stage;
        p.done = r.done;
        p.total = r.total;
        p.n_metrics = r.n_metrics;
        p.metric_names = r.metric_names;
        p.metric_values = r.metric_values;
        // A snapshot handle lent for the callback, whatever the host does with it.
        std::unique_ptr<pidail_policy> lent;
        if (r.policy != nullptr) lent = std::make_unique<pidail_policy>(r.policy, true);
        p.policy = lent.get();
        const bool go_on = fn(&p, user_data) == 0;
        if (lent != nullptr) {
            lent->value.reset();
            spent->push_back(std::move(lent));
        }
        return go_on;
    });
}

}  // namespace pidail::capi
