// Demonstration datasets: transitions stored column by column, grouped into
// episodes. Every way of building one (add_episode, select, append, a file
// loader) goes through the checks here, so every Dataset keeps the invariants
// listed on DatasetColumns.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/strided_points.hpp"

namespace pidail {

enum class ActionKind { discrete, continuous };

// The largest observation length, action length or action count a dataset
// accepts. Values far above it are certainly mistakes (an uninitialised int),
// and keeping dimensions this small keeps every size product in range.
constexpr int32_t kMaxDatasetDim = 1 << 20;

struct DatasetShape {
    int32_t obs_dim = 0;
    ActionKind kind = ActionKind::discrete;
    int32_t action_dim = 1;    // 1 for discrete
    int32_t action_count = 0;  // 0 for continuous

    // Bytes one transition takes across all columns (with ground truth).
    uint64_t bytes_per_transition() const;
};

// The actions as a space would print them: "Discrete(n)" or "Box(dim)".
std::string describe_actions(const DatasetShape& s);

// The columns of a dataset, one entry (or one row) per transition.
// Invariants, checked by validate_columns():
// - every column has size() entries (obs and next_obs size()*obs_dim, actions
//   size()*action_dim for continuous data); deviated has size() entries when
//   the ground truth is known and none otherwise;
// - episode ids never decrease, so an episode's transitions are contiguous;
//   within an episode, steps strictly increase from a value >= 0;
// - terminated and truncated are 0 or 1, never both, and only on the last
//   transition of an episode;
// - observations, continuous actions and rewards are finite; discrete actions
//   lie in [0, action_count); demonstrator ids are >= 0; deviated is 0 or 1.
struct DatasetColumns {
    std::vector<float> obs;
    std::vector<float> next_obs;
    std::vector<int32_t> discrete_actions;
    std::vector<float> continuous_actions;
    std::vector<float> rewards;
    std::vector<uint8_t> terminated;
    std::vector<uint8_t> truncated;
    std::vector<int64_t> episode;
    std::vector<int64_t> step;
    std::vector<int32_t> demonstrator;
    std::vector<uint8_t> deviated;  // empty when the ground truth is unknown
};

// One episode as a caller hands it over: T actions, T+1 observations.
struct EpisodeInput {
    int64_t steps = 0;
    const float* obs = nullptr;                 // (T+1) x obs_dim
    const int32_t* discrete_actions = nullptr;  // T, for discrete datasets
    const float* continuous_actions = nullptr;  // T x action_dim, for continuous datasets
    const float* rewards = nullptr;             // T
    bool terminated = false;                    // else truncated
    int32_t demonstrator = 0;
    const uint8_t* deviated = nullptr;  // T flags or nullptr
};

// Checks the shape values themselves (positive, not absurdly large).
void validate_shape(const DatasetShape& shape, ErrorKind kind);

// Checks every invariant above; throws Error(kind) naming the column, the
// row and the bad value.
void validate_columns(const DatasetShape& shape, const DatasetColumns& columns, bool has_deviated, ErrorKind kind);

class Dataset {
public:
    explicit Dataset(const DatasetShape& shape);

    // Takes ownership of loaded columns after validate_columns(shape, columns,
    // kind). `has_deviated` says whether the ground truth is known (an empty
    // dataset may know it with zero flags).
    Dataset(const DatasetShape& shape, DatasetColumns columns, bool has_deviated, ErrorKind kind);

    const DatasetShape& shape() const { return shape_; }
    const DatasetColumns& columns() const { return columns_; }
    // The observations s_t as a size() x obs_dim row-major view, borrowed
    // until the dataset changes.
    StridedPoints observations() const { return StridedPoints::row_major(columns_.obs.data(), size(), shape_.obs_dim); }
    int64_t size() const { return static_cast<int64_t>(columns_.rewards.size()); }
    int64_t episode_count() const { return episode_count_; }
    bool has_deviated() const { return has_deviated_; }

    // Appends one episode with id next_episode_id(). All values are checked
    // first; on any failure (bad value: Error(bad_value); memory) the
    // dataset is unchanged.
    void add_episode(const EpisodeInput& episode, ErrorKind bad_value = ErrorKind::invalid_argument);

    // The transitions whose keep flag is non-zero; n must equal size().
    Dataset select(const uint8_t* keep, size_t n) const;

    // Appends all of `other` with its episode ids shifted past ours; on
    // failure this dataset is unchanged.
    void append(const Dataset& other);

    // The id the next added episode gets: one past the last id, 0 when
    // empty. Throws Error(invalid_argument) when the last id is INT64_MAX.
    int64_t next_episode_id() const;

    // Reserves room for `extra` more transitions in every column (deviated
    // only when `with_deviated`), growing geometrically; may throw
    // std::bad_alloc, leaving the contents intact.
    void reserve_more(size_t extra, bool with_deviated);

private:
    void recount_episodes();

    DatasetShape shape_;
    DatasetColumns columns_;
    bool has_deviated_ = false;
    int64_t episode_count_ = 0;
};

}  // namespace pidail
