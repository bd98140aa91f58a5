// pidail::Dataset: shape limits, the column layout add_episode builds, every
// rejection (with the dataset left byte for byte as it was), select, append,
// validate_columns and the strong guarantee under allocation failure.
#include "data/dataset.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"

// ---------------------------------------------------------------------------
// A replaceable global operator new that can be told to fail: the strong
// guarantee tests make the k-th allocation throw std::bad_alloc for every k
// until the operation succeeds. This file is its own test executable, so the
// replacement affects nothing else.
namespace {
std::atomic<long> g_allocations_before_failure{-1};  // -1: never fail
}  // namespace

// GCC 12 cannot see that the replaced new and delete below form a
// malloc/free pair and warns at every inlined delete; they do match.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

void* operator new(std::size_t size) {
    long left = g_allocations_before_failure.load();
    while (left >= 0) {
        if (left == 0) throw std::bad_alloc();
        if (g_allocations_before_failure.compare_exchange_weak(left, left - 1)) break;
    }
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}

namespace pidail {
namespace {

using ::testing::ElementsAre;
using ::testing::ElementsAreArray;
using ::testing::HasSubstr;

constexpr int64_t kInt64Max = std::numeric_limits<int64_t>::max();
constexpr int32_t kMaxDim = 1 << 20;
const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

// Arms the failing operator new for the lifetime of the object.
class FailingAllocations {
public:
    explicit FailingAllocations(long after) { g_allocations_before_failure = after; }
    ~FailingAllocations() { g_allocations_before_failure = -1; }
    FailingAllocations(const FailingAllocations&) = delete;
    FailingAllocations& operator=(const FailingAllocations&) = delete;
};

DatasetShape discrete_shape(int32_t obs_dim = 2, int32_t action_count = 3) {
    DatasetShape s;
    s.obs_dim = obs_dim;
    s.kind = ActionKind::discrete;
    s.action_dim = 1;
    s.action_count = action_count;
    return s;
}

DatasetShape continuous_shape(int32_t obs_dim = 2, int32_t action_dim = 2) {
    DatasetShape s;
    s.obs_dim = obs_dim;
    s.kind = ActionKind::continuous;
    s.action_dim = action_dim;
    s.action_count = 0;
    return s;
}

// One episode's caller-side buffers; input() points an EpisodeInput at them.
struct EpisodeData {
    DatasetShape shape;
    int64_t steps = 0;
    std::vector<float> obs;         // (T+1) x obs_dim
    std::vector<int32_t> discrete;  // T
    std::vector<float> continuous;  // T x action_dim
    std::vector<float> rewards;     // T
    std::vector<uint8_t> deviated;  // T, or empty
    bool terminated = true;
    int32_t demonstrator = 0;

    EpisodeInput input() const {
        EpisodeInput in;
        in.steps = steps;
        in.obs = obs.data();
        in.discrete_actions = shape.kind == ActionKind::discrete ? discrete.data() : nullptr;
        in.continuous_actions = shape.kind == ActionKind::continuous ? continuous.data() : nullptr;
        in.rewards = rewards.data();
        in.terminated = terminated;
        in.demonstrator = demonstrator;
        in.deviated = deviated.empty() ? nullptr : deviated.data();
        return in;
    }
};

// Values are distinct per row and column (offset by `base`), so any misplaced
// copy shows up.
EpisodeData make_episode(const DatasetShape& shape, int64_t steps, float base, bool with_deviated,
                         bool terminated = true, int32_t demonstrator = 0) {
    EpisodeData e;
    e.shape = shape;
    e.steps = steps;
    e.terminated = terminated;
    e.demonstrator = demonstrator;
    const auto t = static_cast<size_t>(steps);
    const auto d = static_cast<size_t>(shape.obs_dim);
    for (size_t r = 0; r <= t; ++r) {
        for (size_t c = 0; c < d; ++c) e.obs.push_back(base + 10.0f * static_cast<float>(r) + static_cast<float>(c));
    }
    for (size_t r = 0; r < t; ++r) {
        if (shape.kind == ActionKind::discrete) {
            e.discrete.push_back(
                static_cast<int32_t>((r + static_cast<size_t>(base)) % static_cast<size_t>(shape.action_count)));
        } else {
            for (int32_t j = 0; j < shape.action_dim; ++j) {
                e.continuous.push_back(base / 100.0f + static_cast<float>(r) + 0.5f * static_cast<float>(j));
            }
        }
        e.rewards.push_back(base + 0.25f * static_cast<float>(r));
        if (with_deviated) e.deviated.push_back(static_cast<uint8_t>((r + 1) % 2));
    }
    return e;
}

// Three episodes: 3 steps terminated (demonstrator 0), 2 steps truncated
// (demonstrator 1), 4 steps terminated (demonstrator 2).
Dataset populated(const DatasetShape& shape, bool with_deviated) {
    Dataset ds(shape);
    ds.add_episode(make_episode(shape, 3, 1.0f, with_deviated, true, 0).input());
    ds.add_episode(make_episode(shape, 2, 50.0f, with_deviated, false, 1).input());
    ds.add_episode(make_episode(shape, 4, 200.0f, with_deviated, true, 2).input());
    return ds;
}

template <class T>
::testing::AssertionResult same_bytes(const char* name, const std::vector<T>& a, const std::vector<T>& b) {
    if (a.size() != b.size()) {
        return ::testing::AssertionFailure() << name << " has " << b.size() << " entries, was " << a.size();
    }
    if (!a.empty() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) != 0) {
        return ::testing::AssertionFailure() << name << "'s bytes changed";
    }
    return ::testing::AssertionSuccess();
}

void expect_same_columns(const DatasetColumns& a, const DatasetColumns& b) {
    EXPECT_TRUE(same_bytes("obs", a.obs, b.obs));
    EXPECT_TRUE(same_bytes("next_obs", a.next_obs, b.next_obs));
    EXPECT_TRUE(same_bytes("discrete_actions", a.discrete_actions, b.discrete_actions));
    EXPECT_TRUE(same_bytes("continuous_actions", a.continuous_actions, b.continuous_actions));
    EXPECT_TRUE(same_bytes("rewards", a.rewards, b.rewards));
    EXPECT_TRUE(same_bytes("terminated", a.terminated, b.terminated));
    EXPECT_TRUE(same_bytes("truncated", a.truncated, b.truncated));
    EXPECT_TRUE(same_bytes("episode", a.episode, b.episode));
    EXPECT_TRUE(same_bytes("step", a.step, b.step));
    EXPECT_TRUE(same_bytes("demonstrator", a.demonstrator, b.demonstrator));
    EXPECT_TRUE(same_bytes("deviated", a.deviated, b.deviated));
}

// Everything observable about a dataset, to compare before and after a
// failed operation.
struct Snapshot {
    DatasetShape shape;
    DatasetColumns columns;
    int64_t size = 0;
    int64_t episode_count = 0;
    bool has_deviated = false;
};

Snapshot snapshot(const Dataset& ds) {
    return Snapshot{ds.shape(), ds.columns(), ds.size(), ds.episode_count(), ds.has_deviated()};
}

void expect_unchanged(const Snapshot& before, const Dataset& ds) {
    EXPECT_EQ(ds.shape().obs_dim, before.shape.obs_dim);
    EXPECT_EQ(ds.shape().kind, before.shape.kind);
    EXPECT_EQ(ds.shape().action_dim, before.shape.action_dim);
    EXPECT_EQ(ds.shape().action_count, before.shape.action_count);
    EXPECT_EQ(ds.size(), before.size);
    EXPECT_EQ(ds.episode_count(), before.episode_count);
    EXPECT_EQ(ds.has_deviated(), before.has_deviated);
    expect_same_columns(before.columns, ds.columns());
}

std::optional<Error> thrown_error(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e;
    }
    return std::nullopt;
}

// ---------------------------------------------------------------------------
// Shapes

TEST(DatasetShape, EmptyDatasetOfAValidShape) {
    const Dataset ds(discrete_shape(4, 5));
    EXPECT_EQ(ds.size(), 0);
    EXPECT_EQ(ds.episode_count(), 0);
    EXPECT_EQ(ds.next_episode_id(), 0);
    EXPECT_FALSE(ds.has_deviated());
    EXPECT_EQ(ds.shape().obs_dim, 4);
    EXPECT_EQ(ds.shape().action_count, 5);
    expect_same_columns(DatasetColumns{}, ds.columns());
}

TEST(DatasetShape, LimitsAreInclusive) {
    EXPECT_NO_THROW(Dataset(discrete_shape(1, 1)));
    EXPECT_NO_THROW(Dataset(discrete_shape(kMaxDim, kMaxDim)));
    EXPECT_NO_THROW(Dataset(continuous_shape(1, 1)));
    EXPECT_NO_THROW(Dataset(continuous_shape(kMaxDim, kMaxDim)));
}

TEST(DatasetShape, OutOfRangeValuesAreRejected) {
    struct Case {
        DatasetShape shape;
        const char* message;
    };
    const std::vector<Case> cases = {
        {discrete_shape(0, 3), "obs_dim is 0"},
        {discrete_shape(-4, 3), "obs_dim is -4"},
        {discrete_shape(kMaxDim + 1, 3), "obs_dim is 1048577"},
        {continuous_shape(0, 2), "obs_dim is 0"},
        {discrete_shape(2, 0), "action count is 0"},
        {discrete_shape(2, -1), "action count is -1"},
        {discrete_shape(2, kMaxDim + 1), "action count is 1048577"},
        {continuous_shape(2, 0), "action dimension is 0"},
        {continuous_shape(2, -3), "action dimension is -3"},
        {continuous_shape(2, kMaxDim + 1), "action dimension is 1048577"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.message);
        auto e = thrown_error([&] { Dataset ds(c.shape); });
        ASSERT_TRUE(e.has_value());
        EXPECT_EQ(e->kind(), ErrorKind::invalid_argument);
        EXPECT_THAT(e->what(), HasSubstr(c.message));
        for (const ErrorKind kind : {ErrorKind::format, ErrorKind::invalid_argument}) {
            e = thrown_error([&] { validate_shape(c.shape, kind); });
            ASSERT_TRUE(e.has_value());
            EXPECT_EQ(e->kind(), kind);
            EXPECT_THAT(e->what(), HasSubstr(c.message));
        }
    }
}

TEST(DatasetShape, InconsistentKindFieldsAreInternalErrors) {
    DatasetShape discrete = discrete_shape();
    discrete.action_dim = 2;
    auto e = thrown_error([&] { validate_shape(discrete, ErrorKind::format); });
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->kind(), ErrorKind::internal);

    DatasetShape continuous = continuous_shape();
    continuous.action_count = 3;
    e = thrown_error([&] { Dataset ds(continuous); });
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->kind(), ErrorKind::internal);
}

TEST(DatasetShape, BytesPerTransitionSumsTheColumns) {
    const DatasetColumns c;
    const uint64_t scalars = sizeof(c.rewards[0]) + sizeof(c.terminated[0]) + sizeof(c.truncated[0]) +
                             sizeof(c.episode[0]) + sizeof(c.step[0]) + sizeof(c.demonstrator[0]) +
                             sizeof(c.deviated[0]);
    EXPECT_EQ(discrete_shape(3, 7).bytes_per_transition(),
              2 * 3 * sizeof(c.obs[0]) + sizeof(c.discrete_actions[0]) + scalars);
    EXPECT_EQ(continuous_shape(5, 4).bytes_per_transition(),
              2 * 5 * sizeof(c.obs[0]) + 4 * sizeof(c.continuous_actions[0]) + scalars);
    EXPECT_EQ(discrete_shape(kMaxDim, 2).bytes_per_transition(),
              2 * uint64_t{kMaxDim} * sizeof(float) + sizeof(int32_t) + scalars);
}

template <class T>
uint64_t bytes_of(const std::vector<T>& v) {
    return v.size() * sizeof(T);
}

TEST(DatasetShape, BytesPerTransitionMatchesAFullDataset) {
    for (const DatasetShape& shape : {discrete_shape(3, 4), continuous_shape(2, 5)}) {
        const Dataset ds = populated(shape, true);
        const auto& c = ds.columns();
        const uint64_t total = bytes_of(c.obs) + bytes_of(c.next_obs) + bytes_of(c.discrete_actions) +
                               bytes_of(c.continuous_actions) + bytes_of(c.rewards) + bytes_of(c.terminated) +
                               bytes_of(c.truncated) + bytes_of(c.episode) + bytes_of(c.step) +
                               bytes_of(c.demonstrator) + bytes_of(c.deviated);
        EXPECT_EQ(total, static_cast<uint64_t>(ds.size()) * shape.bytes_per_transition());
    }
}

// ---------------------------------------------------------------------------
// add_episode: the layout it builds

TEST(DatasetAddEpisode, DiscreteColumnLayout) {
    Dataset ds(discrete_shape(2, 3));
    const EpisodeData first = make_episode(ds.shape(), 3, 1.0f, false, true, 4);
    ds.add_episode(first.input());
    ASSERT_EQ(ds.size(), 3);
    EXPECT_EQ(ds.episode_count(), 1);
    EXPECT_EQ(ds.next_episode_id(), 1);
    const auto& c = ds.columns();
    // obs rows s_0..s_{T-1}, next_obs rows s_1..s_T
    EXPECT_THAT(c.obs, ElementsAre(1, 2, 11, 12, 21, 22));
    EXPECT_THAT(c.next_obs, ElementsAre(11, 12, 21, 22, 31, 32));
    EXPECT_THAT(c.discrete_actions, ElementsAreArray(first.discrete));
    EXPECT_TRUE(c.continuous_actions.empty());
    EXPECT_THAT(c.rewards, ElementsAreArray(first.rewards));
    EXPECT_THAT(c.step, ElementsAre(0, 1, 2));
    EXPECT_THAT(c.episode, ElementsAre(0, 0, 0));
    EXPECT_THAT(c.terminated, ElementsAre(0, 0, 1));
    EXPECT_THAT(c.truncated, ElementsAre(0, 0, 0));
    EXPECT_THAT(c.demonstrator, ElementsAre(4, 4, 4));
    EXPECT_TRUE(c.deviated.empty());
    EXPECT_FALSE(ds.has_deviated());

    const EpisodeData second = make_episode(ds.shape(), 2, 100.0f, false, false, 7);
    ds.add_episode(second.input());
    ASSERT_EQ(ds.size(), 5);
    EXPECT_EQ(ds.episode_count(), 2);
    EXPECT_EQ(ds.next_episode_id(), 2);
    EXPECT_THAT(c.obs, ElementsAre(1, 2, 11, 12, 21, 22, 100, 101, 110, 111));
    EXPECT_THAT(c.next_obs, ElementsAre(11, 12, 21, 22, 31, 32, 110, 111, 120, 121));
    EXPECT_THAT(c.discrete_actions, ElementsAre(first.discrete[0], first.discrete[1], first.discrete[2],
                                                second.discrete[0], second.discrete[1]));
    EXPECT_THAT(c.rewards, ElementsAre(1.0f, 1.25f, 1.5f, 100.0f, 100.25f));
    EXPECT_THAT(c.step, ElementsAre(0, 1, 2, 0, 1));
    EXPECT_THAT(c.episode, ElementsAre(0, 0, 0, 1, 1));
    EXPECT_THAT(c.terminated, ElementsAre(0, 0, 1, 0, 0));
    EXPECT_THAT(c.truncated, ElementsAre(0, 0, 0, 0, 1));
    EXPECT_THAT(c.demonstrator, ElementsAre(4, 4, 4, 7, 7));
    EXPECT_NO_THROW(validate_columns(ds.shape(), c, false, ErrorKind::internal));
}

TEST(DatasetAddEpisode, ContinuousColumnLayoutWithGroundTruth) {
    Dataset ds(continuous_shape(1, 2));
    EpisodeData ep = make_episode(ds.shape(), 2, 3.0f, true, false, 9);
    ep.deviated = {1, 0};
    ds.add_episode(ep.input());
    ASSERT_EQ(ds.size(), 2);
    EXPECT_TRUE(ds.has_deviated());
    const auto& c = ds.columns();
    EXPECT_THAT(c.obs, ElementsAre(3, 13));
    EXPECT_THAT(c.next_obs, ElementsAre(13, 23));
    EXPECT_THAT(c.continuous_actions, ElementsAreArray(ep.continuous));
    EXPECT_EQ(c.continuous_actions.size(), 4u);
    EXPECT_TRUE(c.discrete_actions.empty());
    EXPECT_THAT(c.step, ElementsAre(0, 1));
    EXPECT_THAT(c.terminated, ElementsAre(0, 0));
    EXPECT_THAT(c.truncated, ElementsAre(0, 1));
    EXPECT_THAT(c.deviated, ElementsAre(1, 0));
    EXPECT_THAT(c.demonstrator, ElementsAre(9, 9));
}

TEST(DatasetAddEpisode, SingleStepEpisodes) {
    Dataset ds(discrete_shape(1, 2));
    ds.add_episode(make_episode(ds.shape(), 1, 0.0f, false, true).input());
    ds.add_episode(make_episode(ds.shape(), 1, 5.0f, false, false).input());
    const auto& c = ds.columns();
    EXPECT_THAT(c.obs, ElementsAre(0, 5));
    EXPECT_THAT(c.next_obs, ElementsAre(10, 15));
    EXPECT_THAT(c.episode, ElementsAre(0, 1));
    EXPECT_THAT(c.step, ElementsAre(0, 0));
    EXPECT_THAT(c.terminated, ElementsAre(1, 0));
    EXPECT_THAT(c.truncated, ElementsAre(0, 1));
    EXPECT_EQ(ds.episode_count(), 2);
}

TEST(DatasetAddEpisode, ManyEpisodesKeepTheirIdsAndSteps) {
    Dataset ds(discrete_shape(2, 3));
    int64_t expected_size = 0;
    for (int64_t e = 0; e < 40; ++e) {
        ds.add_episode(make_episode(ds.shape(), 1 + e % 7, static_cast<float>(e), false).input());
        expected_size += 1 + e % 7;
    }
    ASSERT_EQ(ds.size(), expected_size);
    EXPECT_EQ(ds.episode_count(), 40);
    EXPECT_EQ(ds.next_episode_id(), 40);
    size_t row = 0;
    for (int64_t e = 0; e < 40; ++e) {
        for (int64_t s = 0; s < 1 + e % 7; ++s, ++row) {
            EXPECT_EQ(ds.columns().episode[row], e);
            EXPECT_EQ(ds.columns().step[row], s);
        }
    }
    EXPECT_NO_THROW(validate_columns(ds.shape(), ds.columns(), false, ErrorKind::internal));
}

TEST(DatasetAddEpisode, EmptyDatasetTakesTheFirstEpisodesGroundTruthChoice) {
    Dataset with(discrete_shape());
    with.add_episode(make_episode(with.shape(), 2, 0.0f, true).input());
    EXPECT_TRUE(with.has_deviated());

    // An empty dataset that was told it knows the ground truth still takes
    // the first episode's choice.
    Dataset told(discrete_shape(), DatasetColumns{}, true, ErrorKind::format);
    EXPECT_TRUE(told.has_deviated());
    told.add_episode(make_episode(told.shape(), 2, 0.0f, false).input());
    EXPECT_FALSE(told.has_deviated());
    EXPECT_TRUE(told.columns().deviated.empty());
}

// ---------------------------------------------------------------------------
// add_episode: rejections

struct Rejection {
    const char* name;
    std::function<void(EpisodeData&, EpisodeInput&)> mutate;
    const char* message;
};

// Runs each case against a populated and an empty dataset, with the default
// bad-value kind and with ErrorKind::format, and checks that the dataset is
// unchanged and still usable.
void check_rejections(const DatasetShape& shape, bool with_deviated, const std::vector<Rejection>& cases,
                      bool also_empty = true) {
    for (const Rejection& c : cases) {
        for (const bool empty : {false, true}) {
            if (empty && !also_empty) continue;
            for (const std::optional<ErrorKind> param :
                 {std::optional<ErrorKind>{}, std::optional{ErrorKind::format}}) {
                SCOPED_TRACE(std::string(c.name) + (empty ? ", empty dataset" : ", populated dataset") +
                             (param ? ", kind format" : ", default kind"));
                Dataset ds = empty ? Dataset(shape) : populated(shape, with_deviated);
                const Snapshot before = snapshot(ds);
                EpisodeData data = make_episode(shape, 4, 300.0f, with_deviated);
                EpisodeInput in = data.input();
                c.mutate(data, in);
                const auto e = thrown_error([&] {
                    if (param) {
                        ds.add_episode(in, *param);
                    } else {
                        ds.add_episode(in);
                    }
                });
                ASSERT_TRUE(e.has_value()) << "the episode was accepted";
                EXPECT_EQ(e->kind(), param.value_or(ErrorKind::invalid_argument));
                EXPECT_THAT(e->what(), HasSubstr(c.message));
                expect_unchanged(before, ds);
                // Still usable: a good episode goes in after the bad one.
                ds.add_episode(make_episode(shape, 2, 7.0f, with_deviated).input());
                EXPECT_EQ(ds.size(), before.size + 2);
                EXPECT_EQ(ds.columns().episode.back(), empty ? 0 : 3);
            }
        }
    }
}

std::vector<Rejection> common_rejections() {
    return {
        {"zero steps", [](EpisodeData&, EpisodeInput& in) { in.steps = 0; }, "steps is 0"},
        {"negative steps", [](EpisodeData&, EpisodeInput& in) { in.steps = -5; }, "steps is -5"},
        {"NULL obs", [](EpisodeData&, EpisodeInput& in) { in.obs = nullptr; }, "obs is NULL"},
        {"NULL rewards", [](EpisodeData&, EpisodeInput& in) { in.rewards = nullptr; }, "rewards is NULL"},
        {"NaN in the last obs row", [](EpisodeData& d, EpisodeInput&) { d.obs[4 * 2 + 1] = kNaN; }, "obs[4][1] is NaN"},
        {"+Inf in the first obs row", [](EpisodeData& d, EpisodeInput&) { d.obs[0] = kInf; }, "obs[0][0] is +Inf"},
        {"-Inf in obs", [](EpisodeData& d, EpisodeInput&) { d.obs[2 * 2 + 1] = -kInf; }, "obs[2][1] is -Inf"},
        {"NaN reward", [](EpisodeData& d, EpisodeInput&) { d.rewards[2] = kNaN; }, "rewards[2] is NaN"},
        {"-Inf reward", [](EpisodeData& d, EpisodeInput&) { d.rewards[0] = -kInf; }, "rewards[0] is -Inf"},
        {"+Inf reward", [](EpisodeData& d, EpisodeInput&) { d.rewards[3] = kInf; }, "rewards[3] is +Inf"},
        {"negative demonstrator", [](EpisodeData&, EpisodeInput& in) { in.demonstrator = -1; },
         "demonstrator_id is -1"},
        {"very negative demonstrator",
         [](EpisodeData&, EpisodeInput& in) { in.demonstrator = std::numeric_limits<int32_t>::min(); },
         "demonstrator_id is -2147483648"},
    };
}

TEST(DatasetAddEpisode, DiscreteRejections) {
    std::vector<Rejection> cases = common_rejections();
    cases.push_back({"NULL actions",
                     [](EpisodeData& d, EpisodeInput& in) {
                         in.discrete_actions = nullptr;
                         in.continuous_actions = d.rewards.data();  // the wrong kind does not count
                     },
                     "actions is NULL"});
    cases.push_back({"negative action", [](EpisodeData& d, EpisodeInput&) { d.discrete[1] = -1; },
                     "actions[1] is -1; discrete actions lie in [0, 3)"});
    cases.push_back({"action == count", [](EpisodeData& d, EpisodeInput&) { d.discrete[3] = 3; },
                     "actions[3] is 3; discrete actions lie in [0, 3)"});
    check_rejections(discrete_shape(2, 3), false, cases);
}

TEST(DatasetAddEpisode, ContinuousRejections) {
    std::vector<Rejection> cases = common_rejections();
    cases.push_back({"NULL actions",
                     [](EpisodeData& d, EpisodeInput& in) {
                         in.continuous_actions = nullptr;
                         d.discrete.assign(4, 0);
                         in.discrete_actions = d.discrete.data();  // the wrong kind does not count
                     },
                     "actions is NULL"});
    cases.push_back(
        {"NaN action", [](EpisodeData& d, EpisodeInput&) { d.continuous[1 * 2 + 1] = kNaN; }, "actions[1][1] is NaN"});
    cases.push_back(
        {"+Inf action", [](EpisodeData& d, EpisodeInput&) { d.continuous[3 * 2] = kInf; }, "actions[3][0] is +Inf"});
    check_rejections(continuous_shape(2, 2), true, cases);
}

TEST(DatasetAddEpisode, BadDeviatedFlagsAreRejected) {
    const std::vector<Rejection> cases = {
        {"flag 2", [](EpisodeData& d, EpisodeInput&) { d.deviated[3] = 2; }, "deviated[3] is 2; flags must be 0 or 1"},
        {"flag 255", [](EpisodeData& d, EpisodeInput&) { d.deviated[0] = 255; }, "deviated[0] is 255"},
    };
    check_rejections(discrete_shape(2, 3), true, cases);
    check_rejections(continuous_shape(3, 1), true, cases);
}

TEST(DatasetAddEpisode, MixingDeviatedAndNotIsRejected) {
    // A dataset with flags given an episode without, and the reverse.
    check_rejections(
        discrete_shape(2, 3), true,
        {{"NULL deviated into a flagged dataset", [](EpisodeData&, EpisodeInput& in) { in.deviated = nullptr; },
          "deviated is NULL but the dataset's 9 transitions carry ground-truth flags"}},
        false);
    check_rejections(discrete_shape(2, 3), false,
                     {{"deviated into an unflagged dataset",
                       [](EpisodeData& d, EpisodeInput& in) {
                           d.deviated.assign(4, 0);
                           in.deviated = d.deviated.data();
                       },
                       "deviated is given but the dataset's 9 transitions lack ground-truth flags"}},
                     false);
}

TEST(DatasetAddEpisode, TooManyStepsIsOutOfMemoryWhateverTheKind) {
    // The size check comes before any buffer is read, so the small buffers of
    // a 4-step episode are never overrun.
    for (const int64_t steps : {kInt64Max, int64_t{1} << 60, int64_t{1} << 57}) {
        for (const std::optional<ErrorKind> param : {std::optional<ErrorKind>{}, std::optional{ErrorKind::format}}) {
            SCOPED_TRACE(steps);
            Dataset ds = populated(discrete_shape(2, 3), false);
            const Snapshot before = snapshot(ds);
            const EpisodeData data = make_episode(ds.shape(), 4, 0.0f, false);
            EpisodeInput in = data.input();
            in.steps = steps;
            const auto e = thrown_error([&] {
                if (param) {
                    ds.add_episode(in, *param);
                } else {
                    ds.add_episode(in);
                }
            });
            ASSERT_TRUE(e.has_value());
            EXPECT_EQ(e->kind(), ErrorKind::out_of_memory);
            EXPECT_THAT(e->what(), HasSubstr("steps is " + std::to_string(steps)));
            expect_unchanged(before, ds);
        }
    }
}

TEST(DatasetAddEpisode, AllocationFailureLeavesTheDatasetUnchanged) {
    for (const bool with_deviated : {false, true}) {
        for (const bool empty : {false, true}) {
            for (const DatasetShape& shape : {discrete_shape(3, 4), continuous_shape(2, 3)}) {
                SCOPED_TRACE(std::string(empty ? "empty" : "populated") + (with_deviated ? ", flagged" : ""));
                const EpisodeData big = make_episode(shape, 64, 9.0f, with_deviated);  // outgrows every column
                long failures = 0;
                for (long k = 0;; ++k) {
                    ASSERT_LT(k, 1000) << "add_episode never succeeded";
                    // A fresh dataset each time, so that columns grown by an
                    // earlier attempt do not hide later allocations. The empty
                    // one was told the opposite ground-truth choice, so that a
                    // failed attempt that adopts the episode's choice shows.
                    Dataset ds = empty ? Dataset(shape, DatasetColumns{}, !with_deviated, ErrorKind::internal)
                                       : populated(shape, with_deviated);
                    const Snapshot before = snapshot(ds);
                    bool threw = false;
                    try {
                        const FailingAllocations arm(k);
                        ds.add_episode(big.input());
                    } catch (const std::bad_alloc&) {
                        threw = true;
                    }
                    if (!threw) {
                        EXPECT_EQ(ds.size(), before.size + 64);
                        EXPECT_EQ(ds.episode_count(), empty ? 1 : 4);
                        EXPECT_EQ(ds.has_deviated(), with_deviated);
                        EXPECT_NO_THROW(validate_columns(shape, ds.columns(), with_deviated, ErrorKind::internal));
                        break;
                    }
                    ++failures;
                    SCOPED_TRACE("allocation " + std::to_string(k) + " failed");
                    expect_unchanged(before, ds);
                }
                // Every column (9, or 10 with ground truth) must grow.
                EXPECT_GE(failures, with_deviated ? 10 : 9);
            }
        }
    }
}

// ---------------------------------------------------------------------------
// select

TEST(DatasetSelect, LengthMismatchIsAShapeError) {
    const Dataset ds = populated(discrete_shape(), false);  // 9 transitions
    const std::vector<uint8_t> keep(10, 1);
    for (const size_t n : {size_t{0}, size_t{8}, size_t{10}, std::numeric_limits<size_t>::max()}) {
        SCOPED_TRACE(n);
        const auto e = thrown_error([&] { (void)ds.select(keep.data(), n); });
        ASSERT_TRUE(e.has_value());
        EXPECT_EQ(e->kind(), ErrorKind::shape);
        EXPECT_THAT(e->what(), HasSubstr("the dataset has 9 transitions"));
    }
}

TEST(DatasetSelect, NullKeepIsInvalidUnlessEmpty) {
    const Dataset ds = populated(discrete_shape(), false);
    const auto e = thrown_error([&] { (void)ds.select(nullptr, 9); });
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->kind(), ErrorKind::invalid_argument);
    EXPECT_THAT(e->what(), HasSubstr("keep is NULL"));

    const Dataset empty(discrete_shape());
    const Dataset out = empty.select(nullptr, 0);
    EXPECT_EQ(out.size(), 0);
    EXPECT_EQ(out.episode_count(), 0);
}

// The rows of `ds` whose keep flag is set, column by column.
DatasetColumns pick_rows(const Dataset& ds, const std::vector<uint8_t>& keep) {
    const auto& c = ds.columns();
    const auto d = static_cast<size_t>(ds.shape().obs_dim);
    const auto a = static_cast<size_t>(ds.shape().action_dim);
    DatasetColumns o;
    for (size_t i = 0; i < keep.size(); ++i) {
        if (!keep[i]) continue;
        for (size_t j = 0; j < d; ++j) {
            o.obs.push_back(c.obs[i * d + j]);
            o.next_obs.push_back(c.next_obs[i * d + j]);
        }
        if (ds.shape().kind == ActionKind::discrete) {
            o.discrete_actions.push_back(c.discrete_actions[i]);
        } else {
            for (size_t j = 0; j < a; ++j) o.continuous_actions.push_back(c.continuous_actions[i * a + j]);
        }
        o.rewards.push_back(c.rewards[i]);
        o.terminated.push_back(c.terminated[i]);
        o.truncated.push_back(c.truncated[i]);
        o.episode.push_back(c.episode[i]);
        o.step.push_back(c.step[i]);
        o.demonstrator.push_back(c.demonstrator[i]);
        if (ds.has_deviated()) o.deviated.push_back(c.deviated[i]);
    }
    return o;
}

TEST(DatasetSelect, KeepsIdsAndStepsWithGaps) {
    for (const DatasetShape& shape : {discrete_shape(2, 3), continuous_shape(3, 2)}) {
        for (const bool with_deviated : {false, true}) {
            const Dataset ds = populated(shape, with_deviated);
            const Snapshot before = snapshot(ds);
            // Episode 0: rows 0..2, episode 1: rows 3..4, episode 2: rows 5..8.
            // Drop the middle of episode 0, all of episode 1, and the first and
            // last rows of episode 2; non-zero values other than 1 keep.
            const std::vector<uint8_t> keep = {1, 0, 7, 0, 0, 0, 255, 1, 0};
            const Dataset out = ds.select(keep.data(), keep.size());
            ASSERT_EQ(out.size(), 4);
            EXPECT_THAT(out.columns().episode, ElementsAre(0, 0, 2, 2));
            EXPECT_THAT(out.columns().step, ElementsAre(0, 2, 1, 2));
            EXPECT_THAT(out.columns().terminated, ElementsAre(0, 1, 0, 0));
            EXPECT_THAT(out.columns().truncated, ElementsAre(0, 0, 0, 0));
            EXPECT_THAT(out.columns().demonstrator, ElementsAre(0, 0, 2, 2));
            EXPECT_EQ(out.episode_count(), 2);
            EXPECT_EQ(out.has_deviated(), with_deviated);
            EXPECT_EQ(out.next_episode_id(), 3);
            expect_same_columns(pick_rows(ds, keep), out.columns());
            EXPECT_NO_THROW(validate_columns(shape, out.columns(), with_deviated, ErrorKind::internal));
            expect_unchanged(before, ds);
        }
    }
}

TEST(DatasetSelect, KeepAllCopiesEverything) {
    const Dataset ds = populated(continuous_shape(), true);
    const std::vector<uint8_t> keep(9, 1);
    const Dataset out = ds.select(keep.data(), keep.size());
    EXPECT_EQ(out.size(), 9);
    EXPECT_EQ(out.episode_count(), 3);
    EXPECT_TRUE(out.has_deviated());
    expect_same_columns(ds.columns(), out.columns());
}

TEST(DatasetSelect, KeepNone) {
    for (const bool with_deviated : {false, true}) {
        const Dataset ds = populated(discrete_shape(4, 2), with_deviated);
        const std::vector<uint8_t> keep(9, 0);
        const Dataset out = ds.select(keep.data(), keep.size());
        EXPECT_EQ(out.size(), 0);
        EXPECT_EQ(out.episode_count(), 0);
        EXPECT_EQ(out.next_episode_id(), 0);
        EXPECT_EQ(out.has_deviated(), with_deviated);
        EXPECT_EQ(out.shape().obs_dim, 4);
        EXPECT_EQ(out.shape().action_count, 2);
        expect_same_columns(DatasetColumns{}, out.columns());
    }
}

TEST(DatasetSelect, AllocationFailureLeavesTheSourceUnchanged) {
    const Dataset ds = populated(continuous_shape(), true);
    const Snapshot before = snapshot(ds);
    const std::vector<uint8_t> keep = {1, 1, 0, 1, 0, 1, 1, 1, 1};
    long failures = 0;
    for (long k = 0;; ++k) {
        ASSERT_LT(k, 1000) << "select never succeeded";
        int64_t kept = -1;
        try {
            const FailingAllocations arm(k);
            kept = ds.select(keep.data(), keep.size()).size();
        } catch (const std::bad_alloc&) {
            ++failures;
        }
        expect_unchanged(before, ds);
        if (kept >= 0) {
            EXPECT_EQ(kept, 7);
            break;
        }
    }
    EXPECT_GE(failures, 10);
}

// ---------------------------------------------------------------------------
// append

// A dataset built from columns, with the given episode ids (one row each).
Dataset with_ids(const DatasetShape& shape, const std::vector<int64_t>& ids, bool with_deviated) {
    Dataset ds(shape);
    for (size_t i = 0; i < ids.size(); ++i)
        ds.add_episode(make_episode(shape, 1, static_cast<float>(i), with_deviated).input());
    DatasetColumns c = ds.columns();
    c.episode = ids;
    // Number the steps within each episode and flag only its last row.
    for (size_t i = 0; i < ids.size(); ++i) {
        c.step[i] = i > 0 && ids[i - 1] == ids[i] ? c.step[i - 1] + 1 : 0;
        c.terminated[i] = i + 1 == ids.size() || ids[i + 1] != ids[i];
        c.truncated[i] = 0;
    }
    return Dataset(shape, std::move(c), with_deviated, ErrorKind::internal);
}

TEST(DatasetAppend, ShapeMismatchIsAShapeError) {
    const std::vector<DatasetShape> others = {discrete_shape(3, 3), discrete_shape(2, 4), continuous_shape(2, 1),
                                              continuous_shape(2, 2)};
    for (const DatasetShape& other : others) {
        for (const bool empty_src : {false, true}) {
            Dataset dst = populated(discrete_shape(2, 3), false);
            const Snapshot before = snapshot(dst);
            const Dataset src = empty_src ? Dataset(other) : populated(other, false);
            const auto e = thrown_error([&] { dst.append(src); });
            ASSERT_TRUE(e.has_value());
            EXPECT_EQ(e->kind(), ErrorKind::shape);
            EXPECT_THAT(e->what(), HasSubstr("dst has obs_dim 2, discrete actions of count 3"));
            expect_unchanged(before, dst);
        }
    }
    Dataset dst(continuous_shape(2, 2));
    const auto e = thrown_error([&] { dst.append(Dataset(continuous_shape(2, 3))); });
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->kind(), ErrorKind::shape);
    EXPECT_THAT(e->what(), HasSubstr("src has obs_dim 2, continuous actions of dimension 3"));
}

TEST(DatasetAppend, DeviatedMismatchIsRejected) {
    for (const bool dst_flags : {false, true}) {
        Dataset dst = populated(discrete_shape(), dst_flags);
        const Snapshot before = snapshot(dst);
        const Dataset src = populated(discrete_shape(), !dst_flags);
        const auto e = thrown_error([&] { dst.append(src); });
        ASSERT_TRUE(e.has_value());
        EXPECT_EQ(e->kind(), ErrorKind::invalid_argument);
        EXPECT_THAT(e->what(), HasSubstr(dst_flags ? "src lacks" : "src carries"));
        expect_unchanged(before, dst);
    }
}

TEST(DatasetAppend, SelfAppendIsRejected) {
    Dataset ds = populated(discrete_shape(), true);
    const Snapshot before = snapshot(ds);
    const auto e = thrown_error([&] { ds.append(ds); });
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->kind(), ErrorKind::invalid_argument);
    expect_unchanged(before, ds);
}

TEST(DatasetAppend, IdsAreShiftedPastDst) {
    for (const bool with_deviated : {false, true}) {
        Dataset dst = populated(continuous_shape(), with_deviated);  // ids 0, 1, 2
        const DatasetColumns dst_before = dst.columns();
        const Dataset src = with_ids(continuous_shape(), {0, 0, 5, 9}, with_deviated);
        DatasetColumns src_columns = src.columns();
        ASSERT_EQ(dst.next_episode_id(), 3);
        ASSERT_EQ(src.episode_count(), 3);
        dst.append(src);
        EXPECT_EQ(dst.size(), 13);
        EXPECT_EQ(dst.episode_count(), 6);
        EXPECT_EQ(dst.next_episode_id(), 13);
        EXPECT_EQ(dst.has_deviated(), with_deviated);
        const auto& c = dst.columns();
        EXPECT_THAT(std::vector<int64_t>(c.episode.begin() + 9, c.episode.end()), ElementsAre(3, 3, 8, 12));
        EXPECT_THAT(std::vector<int64_t>(c.episode.begin(), c.episode.begin() + 9),
                    ElementsAreArray(dst_before.episode));
        // Every other column is dst's followed by src's.
        DatasetColumns expected = dst_before;
        auto concat = [](auto& a, const auto& b) { a.insert(a.end(), b.begin(), b.end()); };
        concat(expected.obs, src_columns.obs);
        concat(expected.next_obs, src_columns.next_obs);
        concat(expected.continuous_actions, src_columns.continuous_actions);
        concat(expected.rewards, src_columns.rewards);
        concat(expected.terminated, src_columns.terminated);
        concat(expected.truncated, src_columns.truncated);
        concat(expected.episode, std::vector<int64_t>{3, 3, 8, 12});
        concat(expected.step, src_columns.step);
        concat(expected.demonstrator, src_columns.demonstrator);
        concat(expected.deviated, src_columns.deviated);
        expect_same_columns(expected, c);
        EXPECT_NO_THROW(validate_columns(dst.shape(), c, with_deviated, ErrorKind::internal));
        // src is untouched.
        expect_same_columns(src_columns, src.columns());
    }
}

TEST(DatasetAppend, IntoAnEmptyDataset) {
    for (const bool with_deviated : {false, true}) {
        Dataset dst(discrete_shape());
        const Dataset src = with_ids(discrete_shape(), {4, 6, 6}, with_deviated);
        dst.append(src);
        EXPECT_EQ(dst.size(), 3);
        EXPECT_EQ(dst.episode_count(), 2);
        EXPECT_EQ(dst.has_deviated(), with_deviated);
        expect_same_columns(src.columns(), dst.columns());
    }
    // An empty dst takes src's choice even when it was told otherwise.
    Dataset told(discrete_shape(), DatasetColumns{}, true, ErrorKind::format);
    told.append(populated(discrete_shape(), false));
    EXPECT_FALSE(told.has_deviated());
    EXPECT_EQ(told.size(), 9);
}

TEST(DatasetAppend, AnEmptySourceChangesNothing) {
    for (const bool src_flags : {false, true}) {
        Dataset dst = populated(discrete_shape(), true);
        const Snapshot before = snapshot(dst);
        dst.append(Dataset(discrete_shape(), DatasetColumns{}, src_flags, ErrorKind::format));
        expect_unchanged(before, dst);
    }
}

TEST(DatasetAppend, EpisodeIdOverflowIsRejected) {
    // dst's next id is 11; src's last id would land one past INT64_MAX.
    Dataset dst = with_ids(discrete_shape(), {10}, false);
    const Snapshot before = snapshot(dst);
    const Dataset src = with_ids(discrete_shape(), {0, kInt64Max - 10}, false);
    const auto e = thrown_error([&] { dst.append(src); });
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->kind(), ErrorKind::invalid_argument);
    EXPECT_THAT(e->what(), HasSubstr(std::to_string(kInt64Max - 10)));
    expect_unchanged(before, dst);
}

TEST(DatasetAppend, LargestIdsThatFit) {
    Dataset dst = with_ids(discrete_shape(), {10}, false);
    dst.append(with_ids(discrete_shape(), {0, kInt64Max - 11}, false));
    EXPECT_THAT(dst.columns().episode, ElementsAre(10, 11, kInt64Max));
    EXPECT_EQ(dst.episode_count(), 3);
}

// Once an episode has id INT64_MAX there is no id left for another one:
// adding or appending must fail cleanly, not wrap around to negative ids.
TEST(DatasetAppend, ExhaustedIdsRejectMoreEpisodes) {
    Dataset full = with_ids(discrete_shape(), {3, kInt64Max}, false);
    const Snapshot before = snapshot(full);

    auto e = thrown_error([&] { (void)full.next_episode_id(); });
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->kind(), ErrorKind::invalid_argument);

    e = thrown_error([&] { full.append(with_ids(discrete_shape(), {0}, false)); });
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->kind(), ErrorKind::invalid_argument);
    expect_unchanged(before, full);

    e = thrown_error([&] { full.add_episode(make_episode(discrete_shape(), 2, 0.0f, false).input()); });
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->kind(), ErrorKind::invalid_argument);
    expect_unchanged(before, full);

    // Nothing to add is still fine.
    full.append(Dataset(discrete_shape()));
    expect_unchanged(before, full);
    // And an empty dst takes INT64_MAX unshifted.
    Dataset empty(discrete_shape());
    empty.append(full);
    EXPECT_THAT(empty.columns().episode, ElementsAre(3, kInt64Max));
}

TEST(DatasetAppend, AllocationFailureLeavesDstUnchanged) {
    for (const bool with_deviated : {false, true}) {
        Dataset src = populated(discrete_shape(), with_deviated);
        for (int i = 0; i < 5; ++i) src.append(populated(discrete_shape(), with_deviated));  // outgrow dst
        for (const bool empty : {false, true}) {
            long failures = 0;
            for (long k = 0;; ++k) {
                ASSERT_LT(k, 1000) << "append never succeeded";
                // As for add_episode: a fresh dst each time, and an empty one
                // that was told the opposite ground-truth choice.
                Dataset dst = empty ? Dataset(discrete_shape(), DatasetColumns{}, !with_deviated, ErrorKind::internal)
                                    : populated(discrete_shape(), with_deviated);
                const Snapshot before = snapshot(dst);
                bool threw = false;
                try {
                    const FailingAllocations arm(k);
                    dst.append(src);
                } catch (const std::bad_alloc&) {
                    threw = true;
                }
                if (!threw) {
                    EXPECT_EQ(dst.size(), before.size + src.size());
                    EXPECT_EQ(dst.episode_count(), (empty ? 0 : 3) + 18);
                    EXPECT_EQ(dst.has_deviated(), with_deviated);
                    break;
                }
                ++failures;
                expect_unchanged(before, dst);
            }
            EXPECT_GE(failures, with_deviated ? 10 : 9);
        }
    }
}

// ---------------------------------------------------------------------------
// validate_columns and the column constructor

// Two episodes of a valid dataset: rows 0..2 (episode 0, terminated) and
// rows 3..4 (episode 1, truncated), with ground truth.
DatasetColumns valid_columns(const DatasetShape& shape) {
    Dataset ds(shape);
    ds.add_episode(make_episode(shape, 3, 1.0f, true, true, 0).input());
    ds.add_episode(make_episode(shape, 2, 40.0f, true, false, 1).input());
    return ds.columns();
}

struct ColumnsCase {
    const char* name;
    std::function<void(DatasetColumns&)> mutate;
    const char* message;
    bool has_deviated = true;
};

void check_column_cases(const DatasetShape& shape, const std::vector<ColumnsCase>& cases) {
    for (const ColumnsCase& c : cases) {
        for (const ErrorKind kind : {ErrorKind::format, ErrorKind::invalid_argument}) {
            SCOPED_TRACE(c.name);
            DatasetColumns columns = valid_columns(shape);
            c.mutate(columns);
            auto e = thrown_error([&] { validate_columns(shape, columns, c.has_deviated, kind); });
            ASSERT_TRUE(e.has_value()) << "the columns were accepted";
            EXPECT_EQ(e->kind(), kind);
            EXPECT_THAT(e->what(), HasSubstr(c.message));
            e = thrown_error([&] { Dataset ds(shape, columns, c.has_deviated, kind); });
            ASSERT_TRUE(e.has_value()) << "the constructor accepted the columns";
            EXPECT_EQ(e->kind(), kind);
            EXPECT_THAT(e->what(), HasSubstr(c.message));
        }
    }
}

TEST(DatasetValidateColumns, AcceptsAValidSet) {
    for (const DatasetShape& shape : {discrete_shape(2, 3), continuous_shape(2, 2)}) {
        DatasetColumns columns = valid_columns(shape);
        EXPECT_NO_THROW(validate_columns(shape, columns, true, ErrorKind::format));
        const DatasetColumns copy = columns;
        const Dataset ds(shape, std::move(columns), true, ErrorKind::format);
        EXPECT_EQ(ds.size(), 5);
        EXPECT_EQ(ds.episode_count(), 2);
        EXPECT_EQ(ds.next_episode_id(), 2);
        EXPECT_TRUE(ds.has_deviated());
        expect_same_columns(copy, ds.columns());
    }
}

TEST(DatasetValidateColumns, AcceptsGapsUnflaggedEndsAndNoGroundTruth) {
    DatasetColumns c = valid_columns(discrete_shape());
    c.episode = {2, 2, 2, 9, 9};  // gaps between ids
    c.step = {5, 7, 100, 0, 3};   // steps start anywhere >= 0 and skip
    c.terminated = {0, 0, 0, 0, 0};
    c.truncated = {0, 0, 0, 0, 0};  // episodes may end without a flag
    c.deviated.clear();
    const Dataset ds(discrete_shape(), c, false, ErrorKind::format);
    EXPECT_EQ(ds.episode_count(), 2);
    EXPECT_EQ(ds.next_episode_id(), 10);
    EXPECT_FALSE(ds.has_deviated());
    expect_same_columns(c, ds.columns());
}

TEST(DatasetValidateColumns, EpisodeCountIsRecounted) {
    DatasetColumns c = valid_columns(discrete_shape());
    c.episode = {0, 1, 1, 4, 7};
    c.step = {0, 0, 1, 0, 0};
    c.terminated = {1, 0, 1, 0, 0};
    c.truncated = {0, 0, 0, 1, 1};
    const Dataset ds(discrete_shape(), c, true, ErrorKind::format);
    EXPECT_EQ(ds.episode_count(), 4);
}

TEST(DatasetValidateColumns, AcceptsEmptyColumns) {
    for (const bool flags : {false, true}) {
        const Dataset ds(continuous_shape(), DatasetColumns{}, flags, ErrorKind::format);
        EXPECT_EQ(ds.size(), 0);
        EXPECT_EQ(ds.episode_count(), 0);
        EXPECT_EQ(ds.has_deviated(), flags);
    }
}

TEST(DatasetValidateColumns, InvalidShape) {
    const DatasetColumns c = valid_columns(discrete_shape());
    for (const ErrorKind kind : {ErrorKind::format, ErrorKind::invalid_argument}) {
        const auto e = thrown_error([&] { validate_columns(discrete_shape(0, 3), c, true, kind); });
        ASSERT_TRUE(e.has_value());
        EXPECT_EQ(e->kind(), kind);
        EXPECT_THAT(e->what(), HasSubstr("obs_dim is 0"));
    }
}

TEST(DatasetValidateColumns, WrongLengths) {
    check_column_cases(
        discrete_shape(2, 3),
        {
            {"obs short", [](DatasetColumns& c) { c.obs.pop_back(); }, "obs has 9 entries; expected 10"},
            {"next_obs long", [](DatasetColumns& c) { c.next_obs.push_back(0); },
             "next_obs has 11 entries; expected 10"},
            {"actions short", [](DatasetColumns& c) { c.discrete_actions.pop_back(); },
             "actions has 4 entries; expected 5"},
            {"continuous actions in a discrete dataset", [](DatasetColumns& c) { c.continuous_actions = {0.5f}; },
             "continuous actions of a discrete dataset has 1 entries; expected 0"},
            {"rewards long", [](DatasetColumns& c) { c.rewards.push_back(0); }, "obs has 10 entries; expected 12"},
            {"terminated short", [](DatasetColumns& c) { c.terminated.pop_back(); }, "terminated has 4 entries"},
            {"truncated long", [](DatasetColumns& c) { c.truncated.push_back(0); }, "truncated has 6 entries"},
            {"episode short", [](DatasetColumns& c) { c.episode.pop_back(); }, "episode has 4 entries"},
            {"step short", [](DatasetColumns& c) { c.step.pop_back(); }, "step has 4 entries"},
            {"demonstrator long", [](DatasetColumns& c) { c.demonstrator.push_back(0); }, "demonstrator has 6 entries"},
            {"deviated short", [](DatasetColumns& c) { c.deviated.pop_back(); }, "deviated has 4 entries; expected 5"},
            {"has_deviated with missing flags", [](DatasetColumns& c) { c.deviated.clear(); },
             "deviated has 0 entries; expected 5"},
            {"flags without has_deviated", [](DatasetColumns&) {}, "deviated has 5 entries; expected 0", false},
        });
    check_column_cases(
        continuous_shape(2, 2),
        {
            {"actions short", [](DatasetColumns& c) { c.continuous_actions.pop_back(); },
             "actions has 9 entries; expected 10"},
            {"discrete actions in a continuous dataset", [](DatasetColumns& c) { c.discrete_actions = {0}; },
             "discrete actions of a continuous dataset has 1 entries; expected 0"},
        });
}

TEST(DatasetValidateColumns, BadValues) {
    check_column_cases(
        discrete_shape(2, 3),
        {
            {"NaN obs", [](DatasetColumns& c) { c.obs[1 * 2 + 0] = kNaN; }, "obs[1][0] is NaN"},
            {"Inf next_obs", [](DatasetColumns& c) { c.next_obs[4 * 2 + 1] = kInf; }, "next_obs[4][1] is +Inf"},
            {"-Inf reward", [](DatasetColumns& c) { c.rewards[3] = -kInf; }, "rewards[3] is -Inf"},
            {"action == count", [](DatasetColumns& c) { c.discrete_actions[0] = 3; },
             "actions[0] is 3; discrete actions lie in [0, 3)"},
            {"negative action", [](DatasetColumns& c) { c.discrete_actions[4] = -1; }, "actions[4] is -1"},
            {"terminated flag 2", [](DatasetColumns& c) { c.terminated[0] = 2; }, "terminated[0] is 2"},
            {"truncated flag 2", [](DatasetColumns& c) { c.truncated[4] = 2; }, "truncated[4] is 2"},
            {"deviated flag 7", [](DatasetColumns& c) { c.deviated[1] = 7; }, "deviated[1] is 7"},
            {"negative episode id",
             [](DatasetColumns& c) {
                 c.episode = {-1, 0, 0, 1, 1};
                 c.step = {0, 0, 1, 0, 1};
                 c.terminated = {0, 0, 1, 0, 0};
             },
             "episode[0] is -1; ids must be >= 0"},
            {"negative step", [](DatasetColumns& c) { c.step[0] = -1; }, "step[0] is -1; steps must be >= 0"},
            {"negative demonstrator", [](DatasetColumns& c) { c.demonstrator[3] = -2; },
             "demonstrator[3] is -2; ids must be >= 0"},
        });
    check_column_cases(
        continuous_shape(2, 2),
        {
            {"NaN action", [](DatasetColumns& c) { c.continuous_actions[2 * 2 + 1] = kNaN; }, "actions[2][1] is NaN"},
            {"Inf action", [](DatasetColumns& c) { c.continuous_actions[0] = -kInf; }, "actions[0][0] is -Inf"},
        });
}

TEST(DatasetValidateColumns, BrokenEpisodeStructure) {
    check_column_cases(discrete_shape(2, 3),
                       {
                           {"ids decreasing",
                            [](DatasetColumns& c) {
                                c.episode = {1, 1, 1, 0, 0};
                            },
                            "episode[3] is 0 after 1; episode ids must not decrease"},
                           {"ids returning to an earlier episode",
                            [](DatasetColumns& c) {
                                c.episode = {0, 0, 0, 1, 0};
                            },
                            "episode[4] is 0 after 1; episode ids must not decrease"},
                           {"steps repeating", [](DatasetColumns& c) { c.step[1] = 0; },
                            "step[1] is 0 after 0 in episode 0; steps must increase"},
                           {"steps decreasing",
                            [](DatasetColumns& c) {
                                c.step = {0, 1, 2, 4, 3};
                            },
                            "step[4] is 3 after 4 in episode 1; steps must increase"},
                           {"terminated mid-episode", [](DatasetColumns& c) { c.terminated[1] = 1; },
                            "transition 1 of episode 0 is marked terminated but the episode continues at step 2"},
                           {"truncated mid-episode", [](DatasetColumns& c) { c.truncated[3] = 1; },
                            "transition 3 of episode 1 is marked truncated but the episode continues at step 1"},
                           {"both flags", [](DatasetColumns& c) { c.truncated[2] = 1; },
                            "transition 2 is both terminated and truncated"},
                       });
}

}  // namespace
}  // namespace pidail
