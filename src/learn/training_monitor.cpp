#include "learn/training_monitor.hpp"

#include <algorithm>
#include <numeric>

#include "learn/evaluate.hpp"

namespace pidail {

void RunningMean::add(double v) {
    if (values_.size() < window_) {
        values_.push_back(v);
    } else {
        values_[next_] = v;
    }
    next_ = (next_ + 1) % window_;
}

double RunningMean::mean() const {
    if (values_.empty()) return 0.0;
    return std::accumulate(values_.begin(), values_.end(), 0.0) / static_cast<double>(values_.size());
}

TrainingMonitor::TrainingMonitor(const OffPolicyOptions& o, const char* stage, std::vector<const char*> metric_names)
    : o_(o), stage_(stage), names_(std::move(metric_names)) {
    names_.push_back("eval_return");
    values_.assign(names_.size(), 0.0);
}

void TrainingMonitor::record_evaluation(const Policy& policy, int64_t env_steps) {
    const double r = evaluate(policy, *o_.eval_env, o_.eval_episodes, o_.eval_seed).mean_return;
    curve_.steps.push_back(env_steps);
    curve_.mean_returns.push_back(r);
}

bool TrainingMonitor::report_due(int64_t done, int64_t total, bool last, bool evaluated) const {
    const int64_t every = std::max<int64_t>(1, total / 100);
    return o_.progress.enabled() && (done % every == 0 || last || evaluated);
}

void TrainingMonitor::report(int64_t done, int64_t total, std::shared_ptr<const Policy> evaluated) {
    // The last evaluation's return, carried only in the report right after it.
    values_.back() = curve_.mean_returns.empty() ? 0.0 : curve_.mean_returns.back();
    const auto n = static_cast<int32_t>(names_.size()) - (evaluated != nullptr ? 0 : 1);
    o_.progress.report(ProgressReport{stage_, done, total, n, names_.data(), values_.data(), std::move(evaluated)},
                       stage_);
}

}  // namespace pidail
