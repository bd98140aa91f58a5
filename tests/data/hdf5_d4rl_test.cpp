// The D4RL importer against files written the way D4RL's generation scripts
// write them (tests/fixtures/make_hdf5_fixtures.py), compared with facts that
// script computed in Python.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "data/hdf5_import.hpp"
#include "data/load.hpp"
#include "hdf5_fixtures.hpp"

namespace pidail {
namespace {

using hdf5_test::expect_facts;
using hdf5_test::expected_cases;
using hdf5_test::failure_of;
using hdf5_test::fixture;
using ::testing::HasSubstr;

LoadOptions with_step_limit(int64_t max_episode_steps) {
    LoadOptions options;
    options.max_episode_steps = max_episode_steps;
    return options;
}

// Loads `name`.hdf5 once per case of `name`.expected.json.
void expect_fixture(const std::string& name) {
    const auto cases = expected_cases(name);
    ASSERT_FALSE(cases.empty());
    for (const auto& facts : cases) {
        SCOPED_TRACE("max_episode_steps " + facts.at("max_episode_steps").dump());
        const LoadOptions options = with_step_limit(facts.at("max_episode_steps").get<int64_t>());
        expect_facts(load_d4rl(fixture(name + ".hdf5"), options), facts);
    }
}

// Rows of `ds` as (terminated, truncated) at each episode's last transition.
std::vector<std::pair<int, int>> episode_ends(const Dataset& ds) {
    const auto& c = ds.columns();
    std::vector<std::pair<int, int>> ends;
    for (size_t i = 0; i < c.rewards.size(); ++i) {
        if (i + 1 == c.rewards.size() || c.episode[i + 1] != c.episode[i])
            ends.emplace_back(c.terminated[i], c.truncated[i]);
    }
    return ends;
}

// ---- good files ----------------------------------------------------------------

TEST(hdf5D4rl, StoredNextObservationsMatchPythonFacts) {
    expect_fixture("d4rl_mujoco_next_obs");
}

TEST(hdf5D4rl, WithStoredNextObservationsEveryRowIsATransition) {
    // terminals at 4, timeouts at 9 and 14, rows 15..17 unflagged.
    const Dataset ds = load_d4rl(fixture("d4rl_mujoco_next_obs.hdf5"), LoadOptions{});
    EXPECT_EQ(ds.size(), 18);
    EXPECT_EQ(episode_ends(ds), (std::vector<std::pair<int, int>>{{1, 0}, {0, 1}, {0, 1}, {0, 1}}));
}

TEST(hdf5D4rl, WithoutNextObservationsMatchesPythonFacts) {
    expect_fixture("d4rl_without_next_obs");
}

TEST(hdf5D4rl, WithoutNextObservationsSuccessorsComeFromTheNextRow) {
    // terminals at 3 and 11 (11 also a timeout: terminated), timeouts at 8
    // and 9 (a one-row episode, left empty once its row is dropped), rows
    // 12..19 unflagged (partial: row 19 dropped).
    const Dataset ds = load_d4rl(fixture("d4rl_without_next_obs.hdf5"), LoadOptions{});
    EXPECT_EQ(ds.size(), 4 + 4 + 2 + 7);
    EXPECT_EQ(episode_ends(ds), (std::vector<std::pair<int, int>>{{1, 0}, {0, 1}, {1, 0}, {0, 1}}));
    const auto& c = ds.columns();
    const size_t d = static_cast<size_t>(ds.shape().obs_dim);
    for (size_t i = 0; i < c.rewards.size(); ++i) {
        const bool last = i + 1 == c.rewards.size() || c.episode[i + 1] != c.episode[i];
        // Inside an episode the successor is the next kept row; a terminal
        // row's successor is its own observation.
        const size_t successor = last ? i : i + 1;
        if (last && !c.terminated[i]) continue;
        for (size_t j = 0; j < d; ++j) EXPECT_EQ(c.next_obs[i * d + j], c.obs[successor * d + j]) << "row " << i;
    }
}

TEST(hdf5D4rl, KitchenFloatTerminalsAndTheStepLimit) {
    expect_fixture("d4rl_kitchen");
}

TEST(hdf5D4rl, StepLimitAppliesOnlyWithoutTimeouts) {
    // d4rl_mujoco_next_obs has timeouts: a limit of 2 changes nothing.
    const Dataset limited = load_d4rl(fixture("d4rl_mujoco_next_obs.hdf5"), with_step_limit(2));
    expect_facts(limited, expected_cases("d4rl_mujoco_next_obs")[0]);
    // Kitchen has none: with a limit of 4 the first episode is rows 0..3,
    // cut (truncated) and without its last row.
    const Dataset kitchen = load_d4rl(fixture("d4rl_kitchen.hdf5"), with_step_limit(4));
    EXPECT_EQ(episode_ends(kitchen).front(), (std::pair<int, int>{0, 1}));
    EXPECT_EQ(kitchen.columns().step[2], 2);
    EXPECT_EQ(kitchen.columns().episode[3], 1);
}

TEST(hdf5D4rl, IntegerActionsAreDiscreteWithCountLargestPlusOne) {
    expect_fixture("d4rl_discrete");
    const Dataset ds = load_d4rl(fixture("d4rl_discrete.hdf5"), LoadOptions{});
    EXPECT_EQ(ds.shape().kind, ActionKind::discrete);
    EXPECT_EQ(ds.shape().action_count, 3);
}

// ---- detection -----------------------------------------------------------------------

TEST(hdf5D4rl, DetectFormatAndLoadDatasetPickD4rl) {
    EXPECT_EQ(detect_format(fixture("d4rl_kitchen.hdf5")), FileFormat::d4rl);
    EXPECT_FALSE(hdf5_has_minari_layout(fixture("d4rl_kitchen.hdf5")));
    EXPECT_TRUE(is_hdf5_file(fixture("d4rl_kitchen.hdf5")));
    expect_facts(load_dataset(fixture("d4rl_mujoco_next_obs.hdf5"), LoadOptions{}),
                 expected_cases("d4rl_mujoco_next_obs")[0]);
    LoadOptions forced = with_step_limit(4);
    forced.format = FileFormat::d4rl;
    expect_facts(load_dataset(fixture("d4rl_kitchen.hdf5"), forced), expected_cases("d4rl_kitchen")[1]);
    EXPECT_THROW(detect_format(fixture("truncated_half.hdf5")), Error);
    EXPECT_EQ(failure_of([] { detect_format(fixture("not_hdf5.hdf5")); }).kind, ErrorKind::format);
}

// ---- malformed files --------------------------------------------------------------------

void expect_failure(const std::string& name, ErrorKind kind, const std::vector<std::string>& parts,
                    const LoadOptions& options = LoadOptions{}) {
    const auto f = failure_of([&] { load_d4rl(fixture(name), options); });
    EXPECT_EQ(f.kind, kind) << f.message;
    if (kind != ErrorKind::invalid_argument) {
        EXPECT_THAT(f.message, HasSubstr(name)) << "the message names the file";
    }
    for (const std::string& part : parts) EXPECT_THAT(f.message, HasSubstr(part));
}

TEST(hdf5D4rl, ArraysMustShareTheirRowCount) {
    expect_failure("d4rl_mismatched_n.hdf5", ErrorKind::format, {"rewards has 9 rows but observations has 10"});
}

TEST(hdf5D4rl, NonFiniteObservationsAreRejected) {
    expect_failure("d4rl_nan_obs.hdf5", ErrorKind::format, {"observations[6][2] is NaN"});
}

TEST(hdf5D4rl, Float64BeyondTheFloat32RangeIsRejected) {
    expect_failure("d4rl_float64_overflow.hdf5", ErrorKind::format,
                   {"observations[3][0] is 1e+300, outside the float32 range"});
}

TEST(hdf5D4rl, MissingCompressionFiltersAreNamed) {
    expect_failure("d4rl_lzf.hdf5", ErrorKind::format, {"observations is stored with the HDF5 filter 'lzf'"});
}

TEST(hdf5D4rl, RanksAreCapped) {
    expect_failure("d4rl_high_rank.hdf5", ErrorKind::format, {"observations has 9 dimensions; at most 8 are read"});
}

TEST(hdf5D4rl, NonNumericArraysAreUnsupported) {
    // A valid file whose actions are strings: as in Minari files, unsupported
    // rather than malformed.
    expect_failure("d4rl_string_actions.hdf5", ErrorKind::unsupported,
                   {"actions has dtype string", "only numeric arrays"});
}

TEST(hdf5D4rl, HugeChunksAreRejectedBeforeReading) {
    // 10 rows declared in 512 MiB chunks: HDF5 would allocate a whole chunk
    // (and inflate into it) for the first row read.
    expect_failure("d4rl_huge_chunk.hdf5", ErrorKind::format,
                   {"observations is stored in chunks of shape (1048576, 64) of float64 (536870912 bytes each)",
                    "at most 268435456 bytes"});
}

TEST(hdf5D4rl, TruncatedFilesAreFormatErrors) {
    expect_failure("truncated_half.hdf5", ErrorKind::format, {"not a readable HDF5 file", "truncated"});
}

TEST(hdf5D4rl, NonHdf5FilesAreFormatErrors) {
    expect_failure("not_hdf5.hdf5", ErrorKind::format, {"not an HDF5 file"});
}

TEST(hdf5D4rl, MissingFilesAreNotFound) {
    expect_failure("no_such_file.hdf5", ErrorKind::not_found, {});
}

TEST(hdf5D4rl, RequiredKeysMustExist) {
    expect_failure("minari_episode_order.hdf5", ErrorKind::format, {"no dataset 'observations'"});
}

TEST(hdf5D4rl, NegativeStepLimitIsAnInvalidArgument) {
    expect_failure("d4rl_kitchen.hdf5", ErrorKind::invalid_argument, {"max_episode_steps is -1"}, with_step_limit(-1));
}

TEST(hdf5D4rl, TheMemoryLimitIsCheckedBeforeReading) {
    LoadOptions tiny;
    tiny.memory_limit = 100;
    expect_failure("d4rl_mujoco_next_obs.hdf5", ErrorKind::out_of_memory,
                   {"18 transitions", "memory limit of 100 bytes"}, tiny);
    LoadOptions enough;
    enough.memory_limit = 1 << 20;
    EXPECT_EQ(load_d4rl(fixture("d4rl_mujoco_next_obs.hdf5"), enough).size(), 18);
}

TEST(hdf5D4rl, Hdf5PrintsNothingOnAnyThread) {
    for (const char* name : {"truncated_half.hdf5", "not_hdf5.hdf5", "d4rl_mismatched_n.hdf5",
                             "minari_episode_order.hdf5", "no_such_file.hdf5"}) {
        const std::string printed = hdf5_test::stderr_of_thread([&] { load_d4rl(fixture(name), LoadOptions{}); });
        EXPECT_EQ(printed, "") << name;
    }
}

TEST(hdf5D4rl, NoFileStaysOpenAfterALoad) {
    hdf5_test::expect_nothing_left_open(
        {"d4rl_mujoco_next_obs.hdf5", "d4rl_without_next_obs.hdf5", "d4rl_kitchen.hdf5", "d4rl_discrete.hdf5",
         "d4rl_mismatched_n.hdf5", "d4rl_nan_obs.hdf5", "d4rl_float64_overflow.hdf5", "d4rl_high_rank.hdf5",
         "d4rl_lzf.hdf5", "truncated_half.hdf5", "minari_episode_order.hdf5", "d4rl_string_actions.hdf5",
         "d4rl_huge_chunk.hdf5"},
        [](const std::string& path) { load_d4rl(path, LoadOptions{}); });
}

}  // namespace
}  // namespace pidail
