// Progress reports from long computations, and the cancel request a report
// may answer with. The C API adapts a pidail_progress_fn to this; the
// algorithms only ever see Progress.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <utility>

#include "core/error.hpp"

namespace pidail {

struct ProgressReport {
    const char* stage = "";
    int64_t done = 0;
    int64_t total = 0;
    int32_t n_metrics = 0;
    const char* const* metric_names = nullptr;
    const double* metric_values = nullptr;
    // The policy just evaluated, in a report that carries its evaluation
    // (learners set it; hosts may keep or save it as a checkpoint); else null.
    std::shared_ptr<const class Policy> policy;
};

class Progress {
public:
    // Returns true to go on, false to cancel.
    using Callback = std::function<bool(const ProgressReport&)>;

    Progress() = default;
    explicit Progress(Callback callback) : callback_(std::move(callback)) {}

    bool enabled() const { return static_cast<bool>(callback_); }

    // Reports and throws Error(cancelled) when the callback asks to stop;
    // `what` says where, for the message.
    void report(const ProgressReport& r, const char* what) const {
        if (callback_ && !callback_(r)) {
            fail(ErrorKind::cancelled, "the progress callback cancelled ", what, " at ", r.done, " of ", r.total);
        }
    }

private:
    Callback callback_;
};

}  // namespace pidail
