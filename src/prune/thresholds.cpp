#include "prune/thresholds.hpp"

#include <algorithm>
#include <cmath>

namespace pidail {

double percentile(std::vector<double> values, double p) {
    std::sort(values.begin(), values.end());
    const double rank = p / 100.0 * static_cast<double>(values.size() - 1);
    const auto below = static_cast<size_t>(std::floor(rank));
    const size_t above = std::min(below + 1, values.size() - 1);
    const double fraction = rank - static_cast<double>(below);
    // numpy's _lerp, rounding for rounding: interpolate from the nearer
    // end, so the result is exact at both ranks and monotone in p.
    const double a = values[below];
    const double b = values[above];
    const double diff = b - a;
    return fraction >= 0.5 ? b - diff * (1.0 - fraction) : a + diff * fraction;
}

std::optional<double> otsu_threshold(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const size_t n = values.size();
    if (n < 2 || values.front() == values.back()) return std::nullopt;
    double total = 0.0;
    for (const double v : values) total += v;
    double best_score = -1.0;
    double best_cut = values.front();
    double lower_sum = 0.0;
    for (size_t i = 0; i + 1 < n; ++i) {
        lower_sum += values[i];
        // Only cut between distinct values: equal scores share a class.
        if (values[i] == values[i + 1]) continue;
        const double w0 = static_cast<double>(i + 1);
        const double w1 = static_cast<double>(n - i - 1);
        const double mu0 = lower_sum / w0;
        const double mu1 = (total - lower_sum) / w1;
        const double score = w0 * w1 * (mu0 - mu1) * (mu0 - mu1);
        if (score > best_score) {
            best_score = score;
            best_cut = values[i];
        }
    }
    return best_cut;
}

}  // namespace pidail
