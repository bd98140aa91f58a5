// The reporting side of the off-policy learners: running means of their
// losses, the evaluation schedule (the deterministic policy every
// eval_every environment steps and at the end, kept as a learning curve)
// and progress reports every hundredth of the run, which may cancel it.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "env/policy.hpp"
#include "learn/off_policy.hpp"

namespace pidail {

// The mean of the last `window` values added.
class RunningMean {
public:
    explicit RunningMean(size_t window = 1000) : window_(window) {}
    void add(double v);
    double mean() const;

private:
    size_t window_;
    size_t next_ = 0;
    std::vector<double> values_;
};

// Deterministic-policy returns measured during training.
struct LearningCurve {
    std::vector<int64_t> steps;
    std::vector<double> mean_returns;
};

class TrainingMonitor {
public:
    // `metric_names`: what every report carries (the learner's losses);
    // "eval_return" follows them in the report after an evaluation.
    TrainingMonitor(const OffPolicyOptions& o, const char* stage, std::vector<const char*> metric_names);

    // After each counted step: `done` of `total` units of the stage (from
    // its start), `env_steps` environment steps so far, `last` for the
    // final one. make_policy() gives the policy to evaluate when one is due;
    // metrics(double* out) writes the metrics' values when a report is due.
    // Error(cancelled) when the progress callback asks to stop.
    template <class MakePolicy, class Metrics>
    void after_step(int64_t done, int64_t total, int64_t env_steps, bool last, const MakePolicy& make_policy,
                    const Metrics& metrics) {
        const bool eval_due = o_.eval_env != nullptr && env_steps > 0 && (env_steps % o_.eval_every == 0 || last);
        const bool evaluate_now = eval_due && (curve_.steps.empty() || curve_.steps.back() != env_steps);
        // Kept for the report, which hands it to the host as a checkpoint.
        std::shared_ptr<const Policy> evaluated;
        if (evaluate_now) {
            evaluated = make_policy();
            record_evaluation(*evaluated, env_steps);
        }
        if (!report_due(done, total, last, evaluate_now)) return;
        metrics(values_.data());
        report(done, total, std::move(evaluated));
    }

    const LearningCurve& curve() const { return curve_; }

private:
    void record_evaluation(const Policy& policy, int64_t env_steps);
    bool report_due(int64_t done, int64_t total, bool last, bool evaluated) const;
    // `evaluated`: the policy evaluated at this step, if one was.
    void report(int64_t done, int64_t total, std::shared_ptr<const Policy> evaluated);

    const OffPolicyOptions& o_;
    const char* stage_;
    std::vector<const char*> names_;  // the metrics, then eval_return
    std::vector<double> values_;
    LearningCurve curve_;
};

}  // namespace pidail
