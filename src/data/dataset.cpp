#include "data/dataset.hpp"

#include <cmath>
#include <limits>
#include <new>

#include "core/checked_math.hpp"
#include "core/huge_pages.hpp"

namespace pidail {
namespace {

template <class T>
void grow(std::vector<T>& v, size_t extra) {
    const size_t needed = v.size() + extra;
    if (needed <= v.capacity()) return;
    // Geometric growth: reserving exactly `needed` on every episode would
    // copy the whole column each time.
    reserve_with_huge_pages(v, std::max(needed, v.capacity() + v.capacity() / 2));
}

const char* describe(float v) {
    return std::isnan(v) ? "NaN" : (v > 0 ? "+Inf" : "-Inf");
}

void check_finite(const float* values, uint64_t rows, uint64_t cols, const char* name, ErrorKind kind) {
    for (uint64_t r = 0; r < rows; ++r) {
        for (uint64_t c = 0; c < cols; ++c) {
            const float v = values[r * cols + c];
            if (!std::isfinite(v)) {
                if (cols == 1) fail(kind, name, "[", r, "] is ", describe(v));
                fail(kind, name, "[", r, "][", c, "] is ", describe(v));
            }
        }
    }
}

void check_flags(const uint8_t* flags, uint64_t n, const char* name, ErrorKind kind) {
    for (uint64_t i = 0; i < n; ++i) {
        if (flags[i] > 1) fail(kind, name, "[", i, "] is ", int{flags[i]}, "; flags must be 0 or 1");
    }
}

void check_actions(const DatasetShape& shape, const int32_t* actions, uint64_t n, const char* name, ErrorKind kind) {
    for (uint64_t i = 0; i < n; ++i) {
        if (actions[i] < 0 || actions[i] >= shape.action_count) {
            fail(kind, name, "[", i, "] is ", actions[i], "; discrete actions lie in [0, ", shape.action_count, ")");
        }
    }
}

template <class T>
void check_length(const std::vector<T>& v, uint64_t expected, const char* name, ErrorKind kind) {
    if (v.size() != expected) {
        fail(kind, name, " has ", v.size(), " entries; expected ", expected);
    }
}

}  // namespace

std::string describe_actions(const DatasetShape& s) {
    return s.kind == ActionKind::discrete ? "Discrete(" + std::to_string(s.action_count) + ")"
                                          : "Box(" + std::to_string(s.action_dim) + ")";
}

uint64_t DatasetShape::bytes_per_transition() const {
    const uint64_t obs_bytes = 2 * sizeof(float) * static_cast<uint64_t>(obs_dim);
    const uint64_t action_bytes =
        kind == ActionKind::discrete ? sizeof(int32_t) : sizeof(float) * static_cast<uint64_t>(action_dim);
    // rewards, terminated, truncated, episode, step, demonstrator, deviated
    const uint64_t scalar_bytes = sizeof(float) + 3 + 2 * sizeof(int64_t) + sizeof(int32_t);
    return obs_bytes + action_bytes + scalar_bytes;
}

void validate_shape(const DatasetShape& shape, ErrorKind kind) {
    if (shape.obs_dim < 1 || shape.obs_dim > kMaxDatasetDim) {
        fail(kind, "obs_dim is ", shape.obs_dim, "; it must lie in [1, ", kMaxDatasetDim, "]");
    }
    if (shape.kind == ActionKind::discrete) {
        if (shape.action_count < 1 || shape.action_count > kMaxDatasetDim) {
            fail(kind, "action count is ", shape.action_count, "; it must lie in [1, ", kMaxDatasetDim, "]");
        }
        if (shape.action_dim != 1) fail(ErrorKind::internal, "discrete shape with action_dim ", shape.action_dim);
    } else {
        if (shape.action_dim < 1 || shape.action_dim > kMaxDatasetDim) {
            fail(kind, "action dimension is ", shape.action_dim, "; it must lie in [1, ", kMaxDatasetDim, "]");
        }
        if (shape.action_count != 0)
            fail(ErrorKind::internal, "continuous shape with action_count ", shape.action_count);
    }
}

void validate_columns(const DatasetShape& shape, const DatasetColumns& c, bool has_deviated, ErrorKind kind) {
    validate_shape(shape, kind);
    const uint64_t n = c.rewards.size();
    const uint64_t d = static_cast<uint64_t>(shape.obs_dim);
    uint64_t obs_len = 0;
    if (!checked_mul(n, d, &obs_len)) fail(kind, "observations: ", n, " rows of ", d, " overflow");
    check_length(c.obs, obs_len, "obs", kind);
    check_length(c.next_obs, obs_len, "next_obs", kind);
    if (shape.kind == ActionKind::discrete) {
        check_length(c.discrete_actions, n, "actions", kind);
        check_length(c.continuous_actions, 0, "continuous actions of a discrete dataset", kind);
    } else {
        check_length(c.continuous_actions, n * static_cast<uint64_t>(shape.action_dim), "actions", kind);
        check_length(c.discrete_actions, 0, "discrete actions of a continuous dataset", kind);
    }
    check_length(c.terminated, n, "terminated", kind);
    check_length(c.truncated, n, "truncated", kind);
    check_length(c.episode, n, "episode", kind);
    check_length(c.step, n, "step", kind);
    check_length(c.demonstrator, n, "demonstrator", kind);
    check_length(c.deviated, has_deviated ? n : 0, "deviated", kind);

    check_finite(c.obs.data(), n, d, "obs", kind);
    check_finite(c.next_obs.data(), n, d, "next_obs", kind);
    check_finite(c.rewards.data(), n, 1, "rewards", kind);
    if (shape.kind == ActionKind::discrete) {
        check_actions(shape, c.discrete_actions.data(), n, "actions", kind);
    } else {
        check_finite(c.continuous_actions.data(), n, static_cast<uint64_t>(shape.action_dim), "actions", kind);
    }
    check_flags(c.terminated.data(), n, "terminated", kind);
    check_flags(c.truncated.data(), n, "truncated", kind);
    check_flags(c.deviated.data(), c.deviated.size(), "deviated", kind);

    for (uint64_t i = 0; i < n; ++i) {
        if (c.episode[i] < 0) fail(kind, "episode[", i, "] is ", c.episode[i], "; ids must be >= 0");
        if (c.step[i] < 0) fail(kind, "step[", i, "] is ", c.step[i], "; steps must be >= 0");
        if (c.demonstrator[i] < 0) {
            fail(kind, "demonstrator[", i, "] is ", c.demonstrator[i], "; ids must be >= 0");
        }
        if (c.terminated[i] && c.truncated[i]) {
            fail(kind, "transition ", i, " is both terminated and truncated");
        }
        const bool last_of_episode = i + 1 == n || c.episode[i + 1] != c.episode[i];
        if (!last_of_episode && (c.terminated[i] || c.truncated[i])) {
            fail(kind, "transition ", i, " of episode ", c.episode[i], " is marked ",
                 c.terminated[i] ? "terminated" : "truncated", " but the episode continues at step ", c.step[i + 1]);
        }
        if (i + 1 < n) {
            if (c.episode[i + 1] < c.episode[i]) {
                fail(kind, "episode[", i + 1, "] is ", c.episode[i + 1], " after ", c.episode[i],
                     "; episode ids must not decrease");
            }
            if (c.episode[i + 1] == c.episode[i] && c.step[i + 1] <= c.step[i]) {
                fail(kind, "step[", i + 1, "] is ", c.step[i + 1], " after ", c.step[i], " in episode ", c.episode[i],
                     "; steps must increase");
            }
        }
    }
}

Dataset::Dataset(const DatasetShape& shape) : shape_(shape) {
    validate_shape(shape_, ErrorKind::invalid_argument);
}

Dataset::Dataset(const DatasetShape& shape, DatasetColumns columns, bool has_deviated, ErrorKind kind) : shape_(shape) {
    validate_columns(shape, columns, has_deviated, kind);
    columns_ = std::move(columns);
    has_deviated_ = has_deviated;
    recount_episodes();
}

int64_t Dataset::next_episode_id() const {
    if (columns_.episode.empty()) return 0;
    const int64_t last = columns_.episode.back();
    if (last == std::numeric_limits<int64_t>::max()) {
        fail(ErrorKind::invalid_argument, "the last episode id is ", last, "; no id is left for another episode");
    }
    return last + 1;
}

void Dataset::recount_episodes() {
    int64_t count = 0;
    for (size_t i = 0; i < columns_.episode.size(); ++i) {
        if (i == 0 || columns_.episode[i] != columns_.episode[i - 1]) ++count;
    }
    episode_count_ = count;
}

void Dataset::reserve_more(size_t extra, bool with_deviated) {
    const size_t d = static_cast<size_t>(shape_.obs_dim);
    grow(columns_.obs, extra * d);
    grow(columns_.next_obs, extra * d);
    if (shape_.kind == ActionKind::discrete) {
        grow(columns_.discrete_actions, extra);
    } else {
        grow(columns_.continuous_actions, extra * static_cast<size_t>(shape_.action_dim));
    }
    grow(columns_.rewards, extra);
    grow(columns_.terminated, extra);
    grow(columns_.truncated, extra);
    grow(columns_.episode, extra);
    grow(columns_.step, extra);
    grow(columns_.demonstrator, extra);
    if (with_deviated) grow(columns_.deviated, extra);
}

void Dataset::add_episode(const EpisodeInput& ep, ErrorKind bad) {
    const bool discrete = shape_.kind == ActionKind::discrete;
    if (ep.steps < 1) fail(bad, "steps is ", ep.steps, "; an episode has at least one step");
    if (ep.obs == nullptr) fail(bad, "obs is NULL");
    if ((discrete ? static_cast<const void*>(ep.discrete_actions) : static_cast<const void*>(ep.continuous_actions)) ==
        nullptr) {
        fail(bad, "actions is NULL");
    }
    if (ep.rewards == nullptr) fail(bad, "rewards is NULL");
    if (ep.demonstrator < 0) fail(bad, "demonstrator_id is ", ep.demonstrator, "; ids must be >= 0");
    const bool flagged = ep.deviated != nullptr;
    if (size() > 0 && flagged != has_deviated_) {
        fail(bad, "deviated is ", flagged ? "given" : "NULL", " but the dataset's ", size(), " transitions ",
             has_deviated_ ? "carry" : "lack", " ground-truth flags; a dataset has them for every episode or for none");
    }

    const uint64_t t = static_cast<uint64_t>(ep.steps);
    const uint64_t d = static_cast<uint64_t>(shape_.obs_dim);
    uint64_t bytes = 0;
    if (!checked_mul(t + 1, shape_.bytes_per_transition(), &bytes) || bytes > std::numeric_limits<size_t>::max() / 4) {
        fail(ErrorKind::out_of_memory, "steps is ", ep.steps, "; the episode would not fit in memory");
    }
    check_finite(ep.obs, t + 1, d, "obs", bad);
    if (discrete) {
        check_actions(shape_, ep.discrete_actions, t, "actions", bad);
    } else {
        check_finite(ep.continuous_actions, t, static_cast<uint64_t>(shape_.action_dim), "actions", bad);
    }
    check_finite(ep.rewards, t, 1, "rewards", bad);
    if (flagged) check_flags(ep.deviated, t, "deviated", bad);

    const int64_t id = next_episode_id();  // may throw: before anything changes

    // Every allocation happens here, before the first element is written:
    // if one throws, the dataset still holds exactly what it held.
    reserve_more(t, flagged);
    has_deviated_ = flagged;  // an empty dataset takes the first episode's choice

    auto& c = columns_;
    c.obs.insert(c.obs.end(), ep.obs, ep.obs + t * d);
    c.next_obs.insert(c.next_obs.end(), ep.obs + d, ep.obs + (t + 1) * d);
    if (discrete) {
        c.discrete_actions.insert(c.discrete_actions.end(), ep.discrete_actions, ep.discrete_actions + t);
    } else {
        const uint64_t a = static_cast<uint64_t>(shape_.action_dim);
        c.continuous_actions.insert(c.continuous_actions.end(), ep.continuous_actions, ep.continuous_actions + t * a);
    }
    c.rewards.insert(c.rewards.end(), ep.rewards, ep.rewards + t);
    c.terminated.insert(c.terminated.end(), t, 0);
    c.truncated.insert(c.truncated.end(), t, 0);
    (ep.terminated ? c.terminated : c.truncated).back() = 1;
    c.episode.insert(c.episode.end(), t, id);
    for (uint64_t s = 0; s < t; ++s) c.step.push_back(static_cast<int64_t>(s));
    c.demonstrator.insert(c.demonstrator.end(), t, ep.demonstrator);
    if (flagged) c.deviated.insert(c.deviated.end(), ep.deviated, ep.deviated + t);
    ++episode_count_;
}

Dataset Dataset::select(const uint8_t* keep, size_t n) const {
    if (static_cast<int64_t>(n) != size()) {
        fail(ErrorKind::shape, "n is ", n, " but the dataset has ", size(), " transitions");
    }
    if (n > 0 && keep == nullptr) fail(ErrorKind::invalid_argument, "keep is NULL");
    size_t kept = 0;
    for (size_t i = 0; i < n; ++i) kept += keep[i] != 0;

    Dataset out(shape_);
    out.has_deviated_ = has_deviated_;
    out.reserve_more(kept, has_deviated_);
    const size_t d = static_cast<size_t>(shape_.obs_dim);
    const size_t a = static_cast<size_t>(shape_.action_dim);
    const auto& c = columns_;
    auto& o = out.columns_;
    for (size_t i = 0; i < n; ++i) {
        if (!keep[i]) continue;
        o.obs.insert(o.obs.end(), c.obs.begin() + i * d, c.obs.begin() + (i + 1) * d);
        o.next_obs.insert(o.next_obs.end(), c.next_obs.begin() + i * d, c.next_obs.begin() + (i + 1) * d);
        if (shape_.kind == ActionKind::discrete) {
            o.discrete_actions.push_back(c.discrete_actions[i]);
        } else {
            o.continuous_actions.insert(o.continuous_actions.end(), c.continuous_actions.begin() + i * a,
                                        c.continuous_actions.begin() + (i + 1) * a);
        }
        o.rewards.push_back(c.rewards[i]);
        o.terminated.push_back(c.terminated[i]);
        o.truncated.push_back(c.truncated[i]);
        o.episode.push_back(c.episode[i]);
        o.step.push_back(c.step[i]);
        o.demonstrator.push_back(c.demonstrator[i]);
        if (has_deviated_) o.deviated.push_back(c.deviated[i]);
    }
    out.recount_episodes();
    return out;
}

void Dataset::append(const Dataset& other) {
    if (&other == this) fail(ErrorKind::invalid_argument, "src is the same dataset as dst");
    const DatasetShape& s = other.shape_;
    if (s.obs_dim != shape_.obs_dim || s.kind != shape_.kind || s.action_dim != shape_.action_dim ||
        s.action_count != shape_.action_count) {
        fail(ErrorKind::shape, "src has obs_dim ", s.obs_dim, ", ",
             s.kind == ActionKind::discrete ? "discrete" : "continuous", " actions of ",
             s.kind == ActionKind::discrete ? "count " : "dimension ",
             s.kind == ActionKind::discrete ? s.action_count : s.action_dim, "; dst has obs_dim ", shape_.obs_dim, ", ",
             shape_.kind == ActionKind::discrete ? "discrete" : "continuous", " actions of ",
             shape_.kind == ActionKind::discrete ? "count " : "dimension ",
             shape_.kind == ActionKind::discrete ? shape_.action_count : shape_.action_dim);
    }
    if (other.size() == 0) return;
    if (size() > 0 && other.has_deviated_ != has_deviated_) {
        fail(ErrorKind::invalid_argument, "src ", other.has_deviated_ ? "carries" : "lacks",
             " ground-truth deviated flags but dst ", has_deviated_ ? "carries" : "lacks",
             " them; a dataset has them for every episode or for none");
    }
    const int64_t shift = next_episode_id();
    if (other.columns_.episode.back() > std::numeric_limits<int64_t>::max() - shift) {
        fail(ErrorKind::invalid_argument, "src's episode ids reach ", other.columns_.episode.back(),
             "; shifted past dst's ", shift - 1, " they would overflow");
    }
    reserve_more(static_cast<size_t>(other.size()), other.has_deviated_);
    has_deviated_ = other.has_deviated_;  // an empty dst takes src's choice

    auto& c = columns_;
    const auto& o = other.columns_;
    c.obs.insert(c.obs.end(), o.obs.begin(), o.obs.end());
    c.next_obs.insert(c.next_obs.end(), o.next_obs.begin(), o.next_obs.end());
    c.discrete_actions.insert(c.discrete_actions.end(), o.discrete_actions.begin(), o.discrete_actions.end());
    c.continuous_actions.insert(c.continuous_actions.end(), o.continuous_actions.begin(), o.continuous_actions.end());
    c.rewards.insert(c.rewards.end(), o.rewards.begin(), o.rewards.end());
    c.terminated.insert(c.terminated.end(), o.terminated.begin(), o.terminated.end());
    c.truncated.insert(c.truncated.end(), o.truncated.begin(), o.truncated.end());
    for (const int64_t id : o.episode) c.episode.push_back(id + shift);
    c.step.insert(c.step.end(), o.step.begin(), o.step.end());
    c.demonstrator.insert(c.demonstrator.end(), o.demonstrator.begin(), o.demonstrator.end());
    c.deviated.insert(c.deviated.end(), o.deviated.begin(), o.deviated.end());
    episode_count_ += other.episode_count_;
}

}  // namespace pidail
