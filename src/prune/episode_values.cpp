#include "prune/episode_values.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pidail {

namespace {

// Calls visit(begin, end) for each episode's run of transitions.
template <class Visit>
void for_each_episode(const Dataset& ds, Visit&& visit) {
    const std::vector<int64_t>& episode = ds.columns().episode;
    const int64_t n = ds.size();
    int64_t begin = 0;
    while (begin < n) {
        int64_t end = begin + 1;
        while (end < n && episode[static_cast<size_t>(end)] == episode[static_cast<size_t>(begin)]) ++end;
        visit(begin, end);
        begin = end;
    }
}

}  // namespace

std::vector<double> returns_to_go(const Dataset& ds, double gamma) {
    const DatasetColumns& c = ds.columns();
    std::vector<double> q(static_cast<size_t>(ds.size()));
    for_each_episode(ds, [&](int64_t begin, int64_t end) {
        double later = 0.0;
        for (int64_t i = end - 1; i >= begin; --i) {
            const auto at = static_cast<size_t>(i);
            double discount = gamma;
            if (i + 1 < end) {
                const int64_t gap = c.step[at + 1] - c.step[at];
                discount = gap == 1 ? gamma : std::pow(gamma, static_cast<double>(gap));
            }
            later = static_cast<double>(c.rewards[at]) + (i + 1 < end ? discount * later : 0.0);
            q[at] = later;
        }
    });
    return q;
}

std::vector<const float*> outcome_observations(const Dataset& ds, int32_t horizon) {
    const DatasetColumns& c = ds.columns();
    const auto dim = static_cast<size_t>(ds.shape().obs_dim);
    std::vector<const float*> out(static_cast<size_t>(ds.size()));
    for_each_episode(ds, [&](int64_t begin, int64_t end) {
        const auto first = c.step.begin() + begin;
        const auto last = c.step.begin() + end;
        for (int64_t i = begin; i < end; ++i) {
            const int64_t step = c.step[static_cast<size_t>(i)];
            if (step > std::numeric_limits<int64_t>::max() - horizon) {
                out[static_cast<size_t>(i)] = c.next_obs.data() + static_cast<size_t>(end - 1) * dim;
                continue;  // no step can lie that far ahead: past the end
            }
            const int64_t target = step + horizon;
            // j: the first stored transition at or after the target step.
            const auto j = static_cast<int64_t>(std::lower_bound(first, last, target) - c.step.begin());
            const float* chosen = nullptr;
            if (j < end && c.step[static_cast<size_t>(j)] == target) {
                chosen = c.obs.data() + static_cast<size_t>(j) * dim;
            } else if (c.step[static_cast<size_t>(j - 1)] + 1 == target) {
                // s_{t+H} is the successor of the transition just before.
                chosen = c.next_obs.data() + static_cast<size_t>(j - 1) * dim;
            } else if (j < end) {
                chosen = c.obs.data() + static_cast<size_t>(j) * dim;  // a gap: the next stored one
            } else {
                chosen = c.next_obs.data() + static_cast<size_t>(end - 1) * dim;  // past the end
            }
            out[static_cast<size_t>(i)] = chosen;
        }
    });
    return out;
}

}  // namespace pidail
