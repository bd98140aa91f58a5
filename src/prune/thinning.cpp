#include "prune/thinning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "prune/thresholds.hpp"

namespace pidail {

double wanted_by_value(const int64_t* counts, const double* q_sums, int32_t actions, uint8_t* wanted) {
    double best = -std::numeric_limits<double>::infinity();
    for (int32_t a = 0; a < actions; ++a) {
        if (counts[a] > 0) best = std::max(best, q_sums[a] / static_cast<double>(counts[a]));
    }
    for (int32_t a = 0; a < actions; ++a) {
        wanted[a] = counts[a] > 0 && q_sums[a] / static_cast<double>(counts[a]) == best ? 1 : 0;
    }
    return best;
}

double wanted_by_frequency(const int64_t* counts, int32_t actions, std::optional<double> keep_percent,
                           uint8_t* wanted) {
    std::fill(wanted, wanted + actions, uint8_t{0});
    int64_t total = 0;
    for (int32_t a = 0; a < actions; ++a) total += counts[a];
    int64_t smallest_kept = 0;
    if (!keep_percent) {
        std::vector<double> present;
        for (int32_t a = 0; a < actions; ++a) {
            if (counts[a] > 0) present.push_back(static_cast<double>(counts[a]));
        }
        const std::optional<double> split = otsu_threshold(present);
        for (int32_t a = 0; a < actions; ++a) {
            const bool kept = counts[a] > 0 && (!split || static_cast<double>(counts[a]) > *split);
            wanted[a] = kept ? 1 : 0;
            if (kept && (smallest_kept == 0 || counts[a] < smallest_kept)) smallest_kept = counts[a];
        }
        return static_cast<double>(smallest_kept);
    }
    // Actions by decreasing count; ties by index only to make the order
    // definite, since tied actions are decided together.
    std::vector<int32_t> order(static_cast<size_t>(actions));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int32_t a, int32_t b) { return counts[a] > counts[b]; });
    const double wanted_share = *keep_percent / 100.0;
    int64_t taken = 0;
    for (size_t at = 0; at < order.size() && counts[order[at]] > 0;) {
        if (taken > 0 && static_cast<double>(taken) / static_cast<double>(total) >= wanted_share) break;
        const int64_t c = counts[order[at]];
        for (; at < order.size() && counts[order[at]] == c; ++at) {
            wanted[order[at]] = 1;
            taken += c;
        }
        smallest_kept = c;
    }
    return static_cast<double>(smallest_kept);
}

double thin_continuous_by_value(const int64_t* members, int64_t count, const std::vector<double>& q,
                                std::optional<double> keep_percent, uint8_t* keep) {
    std::vector<double> values(static_cast<size_t>(count));
    for (int64_t i = 0; i < count; ++i) values[static_cast<size_t>(i)] = q[static_cast<size_t>(members[i])];
    if (!keep_percent) {
        const std::optional<double> split = otsu_threshold(values);
        if (!split) return std::numeric_limits<double>::quiet_NaN();
        for (int64_t i = 0; i < count; ++i) {
            if (values[static_cast<size_t>(i)] <= *split) keep[members[i]] = 0;
        }
        return *split;
    }
    const double cut = percentile(values, 100.0 - *keep_percent);
    for (int64_t i = 0; i < count; ++i) {
        if (values[static_cast<size_t>(i)] < cut) keep[members[i]] = 0;
    }
    return cut;
}

double thin_continuous_by_frequency(const Dataset& ds, const int64_t* members, int64_t count,
                                    std::optional<double> keep_percent, uint8_t* keep) {
    const int32_t dim = ds.shape().action_dim;
    const float* actions = ds.columns().continuous_actions.data();
    auto row = [&](int64_t i) { return actions + static_cast<size_t>(members[i]) * static_cast<size_t>(dim); };
    std::vector<double> mean(static_cast<size_t>(dim), 0.0);
    for (int64_t i = 0; i < count; ++i) {
        for (int32_t j = 0; j < dim; ++j) mean[static_cast<size_t>(j)] += static_cast<double>(row(i)[j]);
    }
    for (double& m : mean) m /= static_cast<double>(count);
    std::vector<double> distance(static_cast<size_t>(count));
    for (int64_t i = 0; i < count; ++i) {
        double s = 0.0;
        for (int32_t j = 0; j < dim; ++j) {
            const double e = static_cast<double>(row(i)[j]) - mean[static_cast<size_t>(j)];
            s += e * e;
        }
        distance[static_cast<size_t>(i)] = std::sqrt(s);
    }
    double cut = 0.0;
    if (!keep_percent) {
        const std::optional<double> split = otsu_threshold(distance);
        if (!split) return *std::max_element(distance.begin(), distance.end());
        cut = *split;
    } else {
        cut = percentile(distance, *keep_percent);
    }
    for (int64_t i = 0; i < count; ++i) {
        if (distance[static_cast<size_t>(i)] > cut) keep[members[i]] = 0;
    }
    return cut;
}

}  // namespace pidail
