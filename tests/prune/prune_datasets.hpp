// Small datasets built by hand for the pruner tests: every value is chosen
// so that the right answer can be worked out on paper.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "data/dataset.hpp"

namespace pidail::testing {

// One episode: actions (discrete ids, or rows of a continuous action),
// rewards (default 1 per step), observations (default s_t = (t), one
// feature; T + 1 rows) and optional deviated flags.
struct HandEpisode {
    HandEpisode() = default;
    // Positional, in field order (a constructor rather than aggregate
    // initialisation, which -Wextra wants spelled out to the last field).
    explicit HandEpisode(std::vector<int32_t> d, std::vector<std::vector<float>> c = {}, std::vector<float> r = {},
                         std::vector<std::vector<float>> o = {}, std::vector<uint8_t> dev = {}, bool term = true)
        : discrete(std::move(d)),
          continuous(std::move(c)),
          rewards(std::move(r)),
          obs(std::move(o)),
          deviated(std::move(dev)),
          terminated(term) {}

    std::vector<int32_t> discrete;
    std::vector<std::vector<float>> continuous;
    std::vector<float> rewards;
    std::vector<std::vector<float>> obs;
    std::vector<uint8_t> deviated;
    bool terminated = true;
};

inline int64_t steps_of(const HandEpisode& e) {
    return static_cast<int64_t>(e.discrete.empty() ? e.continuous.size() : e.discrete.size());
}

inline Dataset hand_dataset(const DatasetShape& shape, const std::vector<HandEpisode>& episodes) {
    Dataset ds(shape);
    for (const HandEpisode& e : episodes) {
        const int64_t steps = steps_of(e);
        std::vector<float> obs;
        for (int64_t t = 0; t <= steps; ++t) {
            for (int32_t j = 0; j < shape.obs_dim; ++j) {
                obs.push_back(e.obs.empty() ? static_cast<float>(t) + 0.5f * static_cast<float>(j)
                                            : e.obs[static_cast<size_t>(t)][static_cast<size_t>(j)]);
            }
        }
        std::vector<float> actions;
        for (const auto& row : e.continuous) actions.insert(actions.end(), row.begin(), row.end());
        std::vector<float> rewards = e.rewards;
        if (rewards.empty()) rewards.assign(static_cast<size_t>(steps), 1.0f);
        EpisodeInput in;
        in.steps = steps;
        in.obs = obs.data();
        in.discrete_actions = shape.kind == ActionKind::discrete ? e.discrete.data() : nullptr;
        in.continuous_actions = shape.kind == ActionKind::continuous ? actions.data() : nullptr;
        in.rewards = rewards.data();
        in.terminated = e.terminated;
        in.deviated = e.deviated.empty() ? nullptr : e.deviated.data();
        ds.add_episode(in);
    }
    return ds;
}

inline DatasetShape discrete(int32_t actions, int32_t obs_dim = 1) {
    DatasetShape s;
    s.obs_dim = obs_dim;
    s.kind = ActionKind::discrete;
    s.action_dim = 1;
    s.action_count = actions;
    return s;
}

inline DatasetShape continuous(int32_t action_dim, int32_t obs_dim = 1) {
    DatasetShape s;
    s.obs_dim = obs_dim;
    s.kind = ActionKind::continuous;
    s.action_dim = action_dim;
    s.action_count = 0;
    return s;
}

}  // namespace pidail::testing
