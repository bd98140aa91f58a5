// The Minari importer against files written the way Minari writes them
// (tests/fixtures/make_hdf5_fixtures.py), compared with facts that script
// computed in Python.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "data/hdf5_import.hpp"
#include "data/load.hpp"
#include "data/minari_metadata.hpp"
#include "data/python_json.hpp"
#include "hdf5_fixtures.hpp"

namespace pidail {
namespace {

using hdf5_test::expect_facts;
using hdf5_test::expected_cases;
using hdf5_test::failure_of;
using hdf5_test::fixture;
using ::testing::HasSubstr;

namespace fs = std::filesystem;

void expect_fixture(const std::string& load_path, const std::string& facts_name) {
    const Dataset ds = load_minari(fixture(load_path), LoadOptions{});
    const auto cases = expected_cases(facts_name);
    ASSERT_EQ(cases.size(), 1u);
    expect_facts(ds, cases[0]);
}

// A scratch folder in the test's working directory, emptied first.
fs::path scratch_folder() {
    const fs::path dir = fs::path("minari_scratch") / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir);
    fs::create_directories(dir / "data");
    return dir;
}

void write_text(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

// ---- good files ----------------------------------------------------------------

TEST(hdf5Minari, DiscreteFolderMatchesPythonFacts) {
    expect_fixture("minari_cartpole", "minari_cartpole");
}

TEST(hdf5Minari, MainDataFileReadsTheMetadataBesideIt) {
    expect_fixture("minari_cartpole/data/main_data.hdf5", "minari_cartpole");
}

TEST(hdf5Minari, FlagsComeFromTheLastStep) {
    // Episode 0 ends with terminations set, episode 1 with truncations set,
    // episode 2 with neither: terminated, truncated, truncated.
    const Dataset ds = load_minari(fixture("minari_cartpole"), LoadOptions{});
    const auto& c = ds.columns();
    std::vector<std::pair<int, int>> ends;
    for (size_t i = 0; i < c.rewards.size(); ++i) {
        if (i + 1 == c.rewards.size() || c.episode[i + 1] != c.episode[i]) {
            ends.emplace_back(c.terminated[i], c.truncated[i]);
        } else {
            EXPECT_EQ(c.terminated[i] + c.truncated[i], 0) << "transition " << i;
        }
    }
    EXPECT_EQ(ends, (std::vector<std::pair<int, int>>{{1, 0}, {0, 1}, {0, 1}}));
}

TEST(hdf5Minari, NextObservationIsTheFollowingRow) {
    const Dataset ds = load_minari(fixture("minari_cartpole"), LoadOptions{});
    const auto& c = ds.columns();
    const size_t d = static_cast<size_t>(ds.shape().obs_dim);
    for (size_t i = 0; i + 1 < c.rewards.size(); ++i) {
        if (c.episode[i + 1] != c.episode[i]) continue;
        for (size_t j = 0; j < d; ++j) EXPECT_EQ(c.next_obs[i * d + j], c.obs[(i + 1) * d + j]);
    }
}

TEST(hdf5Minari, BoxActionsAreContinuous) {
    expect_fixture("minari_pendulum", "minari_pendulum");
}

TEST(hdf5Minari, DiscreteStartIsSubtractedAndIntegerRewardsLoad) {
    expect_fixture("minari_discrete_start", "minari_discrete_start");
    const Dataset ds = load_minari(fixture("minari_discrete_start"), LoadOptions{});
    EXPECT_EQ(ds.shape().action_count, 3);
    for (const int32_t a : ds.columns().discrete_actions) {
        EXPECT_GE(a, 0);
        EXPECT_LT(a, 3);
    }
}

TEST(hdf5Minari, MultiDimensionalObservationsAreFlattened) {
    expect_fixture("minari_grid_obs", "minari_grid_obs");
    EXPECT_EQ(load_minari(fixture("minari_grid_obs"), LoadOptions{}).shape().obs_dim, 6);
}

TEST(hdf5Minari, WithoutMetadataTheCountIsLargestActionPlusOne) {
    // main_data.hdf5 directly in the folder, and no metadata.json.
    expect_fixture("minari_no_metadata", "minari_no_metadata");
    EXPECT_EQ(load_minari(fixture("minari_no_metadata"), LoadOptions{}).shape().action_count, 5);
}

TEST(hdf5Minari, EpisodesAreReadInNumericOrder) {
    // Created as 9, 10, 2; lexical order is 10, 2, 9.
    expect_fixture("minari_episode_order.hdf5", "minari_episode_order");
    const Dataset ds = load_minari(fixture("minari_episode_order.hdf5"), LoadOptions{});
    const auto& c = ds.columns();
    std::vector<float> numbers;
    for (size_t i = 0; i < c.rewards.size(); ++i) {
        if (i == 0 || c.episode[i] != c.episode[i - 1]) numbers.push_back(c.obs[i * 2]);
    }
    EXPECT_EQ(numbers, (std::vector<float>{2, 9, 10}));
    EXPECT_EQ(c.episode.front(), 0);
    EXPECT_EQ(c.episode.back(), 2);
}

// ---- detection ---------------------------------------------------------------------

TEST(hdf5Minari, DetectFormatRecognisesFoldersAndEpisodeFiles) {
    EXPECT_EQ(detect_format(fixture("minari_cartpole")), FileFormat::minari);
    EXPECT_EQ(detect_format(fixture("minari_cartpole/data/main_data.hdf5")), FileFormat::minari);
    EXPECT_EQ(detect_format(fixture("minari_episode_order.hdf5")), FileFormat::minari);
    EXPECT_EQ(detect_format(fixture("d4rl_discrete.hdf5")), FileFormat::d4rl);
}

TEST(hdf5Minari, LoadDatasetReadsFoldersAndFiles) {
    const auto cases = expected_cases("minari_cartpole");
    expect_facts(load_dataset(fixture("minari_cartpole"), LoadOptions{}), cases[0]);
    expect_facts(load_dataset(fixture("minari_cartpole/data/main_data.hdf5"), LoadOptions{}), cases[0]);
    LoadOptions forced;
    forced.format = FileFormat::minari;
    expect_facts(load_dataset(fixture("minari_episode_order.hdf5"), forced), expected_cases("minari_episode_order")[0]);
}

TEST(hdf5Minari, LayoutAndSignatureChecks) {
    EXPECT_TRUE(is_hdf5_file(fixture("minari_cartpole/data/main_data.hdf5")));
    EXPECT_TRUE(is_hdf5_file(fixture("truncated_half.hdf5")));
    EXPECT_FALSE(is_hdf5_file(fixture("not_hdf5.hdf5")));
    EXPECT_FALSE(is_hdf5_file(fixture("no_such_file.hdf5")));
    EXPECT_FALSE(is_hdf5_file(fixture("minari_cartpole")));
    EXPECT_FALSE(is_hdf5_file(fixture("minari_cartpole.expected.json")));
    EXPECT_TRUE(hdf5_has_minari_layout(fixture("minari_cartpole/data/main_data.hdf5")));
    EXPECT_TRUE(hdf5_has_minari_layout(fixture("minari_dict_obs.hdf5")));
    EXPECT_FALSE(hdf5_has_minari_layout(fixture("d4rl_mujoco_next_obs.hdf5")));
}

TEST(hdf5Minari, SignatureAfterAUserBlockIsFound) {
    const fs::path dir = scratch_folder();
    const fs::path shifted = dir / "user_block.hdf5";
    std::ifstream in(fixture("minari_episode_order.hdf5"), std::ios::binary);
    const std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    write_text(shifted, std::string(512, '\0') + body);
    EXPECT_TRUE(is_hdf5_file(shifted.string()));
    write_text(dir / "short.bin", "\x89HDF");
    EXPECT_FALSE(is_hdf5_file((dir / "short.bin").string()));
}

// ---- metadata.json ---------------------------------------------------------------------

TEST(hdf5MinariMetadata, PythonNonFiniteTokensBecomeNullOutsideStrings) {
    EXPECT_EQ(python_json_to_rfc8259(R"({"low": [-Infinity, 0.5, Infinity, NaN]})"),
              R"({"low": [null, 0.5, null, null]})");
    // Inside strings (and after escaped quotes) nothing changes.
    EXPECT_EQ(python_json_to_rfc8259(R"({"d": "NaN \"Infinity\" -Infinity", "x": NaN})"),
              R"({"d": "NaN \"Infinity\" -Infinity", "x": null})");
    // Only whole tokens are replaced.
    EXPECT_EQ(python_json_to_rfc8259("[NaNa, Infinityx]"), "[NaNa, Infinityx]");
}

TEST(hdf5MinariMetadata, DoubleEncodedSpacesAreRead) {
    const MinariMetadata meta = read_minari_metadata(fixture("minari_cartpole/data/metadata.json"));
    EXPECT_TRUE(meta.present);
    EXPECT_EQ(meta.data_format, "hdf5");
    EXPECT_EQ(meta.action_space.type, "Discrete");
    EXPECT_EQ(meta.action_space.n, 2);
    EXPECT_EQ(meta.action_space.start, 0);
    EXPECT_EQ(meta.observation_space.type, "Box");
    EXPECT_EQ(meta.observation_space.shape, std::vector<int64_t>{4});
    const MinariMetadata shifted = read_minari_metadata(fixture("minari_discrete_start/data/metadata.json"));
    EXPECT_EQ(shifted.action_space.start, 1);
    EXPECT_EQ(shifted.action_space.n, 3);
    EXPECT_FALSE(read_minari_metadata(fixture("minari_no_metadata/metadata.json")).present);
}

TEST(hdf5MinariMetadata, MalformedJsonIsAFormatError) {
    const fs::path dir = scratch_folder();
    fs::copy_file(fixture("minari_cartpole/data/main_data.hdf5"), dir / "data" / "main_data.hdf5");
    // The inner, double-encoded space is broken.
    write_text(dir / "data" / "metadata.json", R"({"action_space": "{\"type\": \"Discrete\", \"n\": "})");
    auto f = failure_of([&] { load_minari(dir.string(), LoadOptions{}); });
    EXPECT_EQ(f.kind, ErrorKind::format);
    EXPECT_THAT(f.message, HasSubstr("metadata.json"));
    EXPECT_THAT(f.message, HasSubstr("action_space is not valid JSON"));
    // The file itself is cut short.
    write_text(dir / "data" / "metadata.json", R"({"action_space": )");
    f = failure_of([&] { load_minari(dir.string(), LoadOptions{}); });
    EXPECT_EQ(f.kind, ErrorKind::format);
    EXPECT_THAT(f.message, HasSubstr("metadata.json': the file is not valid JSON"));
}

TEST(hdf5MinariMetadata, UnsupportedActionSpacesAreRejected) {
    const fs::path dir = scratch_folder();
    fs::copy_file(fixture("minari_cartpole/data/main_data.hdf5"), dir / "data" / "main_data.hdf5");
    write_text(dir / "data" / "metadata.json",
               R"({"action_space": "{\"type\": \"MultiDiscrete\", \"nvec\": [2, 2]}", "data_format": "hdf5"})");
    const auto f = failure_of([&] { load_minari(dir.string(), LoadOptions{}); });
    EXPECT_EQ(f.kind, ErrorKind::unsupported);
    EXPECT_THAT(f.message, HasSubstr("MultiDiscrete"));
}

TEST(hdf5MinariMetadata, DictObservationSpaceIsUnsupported) {
    const fs::path dir = scratch_folder();
    fs::copy_file(fixture("minari_cartpole/data/main_data.hdf5"), dir / "data" / "main_data.hdf5");
    write_text(dir / "data" / "metadata.json", R"({"observation_space": "{\"type\": \"Dict\", \"subspaces\": {}}"})");
    const auto f = failure_of([&] { load_minari(dir.string(), LoadOptions{}); });
    EXPECT_EQ(f.kind, ErrorKind::unsupported);
    EXPECT_THAT(f.message, HasSubstr("Dict"));
    EXPECT_THAT(f.message, HasSubstr("flatten"));
}

TEST(hdf5MinariMetadata, DiscreteSpaceOverFloatActionsIsAFormatError) {
    const fs::path dir = scratch_folder();
    fs::copy_file(fixture("minari_pendulum/data/main_data.hdf5"), dir / "data" / "main_data.hdf5");
    write_text(dir / "data" / "metadata.json", R"({"action_space": "{\"type\": \"Discrete\", \"n\": 2}"})");
    const auto f = failure_of([&] { load_minari(dir.string(), LoadOptions{}); });
    EXPECT_EQ(f.kind, ErrorKind::format);
    EXPECT_THAT(f.message, HasSubstr("episode_0/actions has shape (8, 1) of float32"));
}

TEST(hdf5MinariMetadata, ArrowStorageIsUnsupported) {
    const fs::path dir = scratch_folder();
    write_text(dir / "data" / "metadata.json", R"({"data_format": "arrow", "total_episodes": 1})");
    const auto f = failure_of([&] { load_minari(dir.string(), LoadOptions{}); });
    EXPECT_EQ(f.kind, ErrorKind::unsupported);
    EXPECT_THAT(f.message, HasSubstr("arrow"));
}

// ---- malformed files ---------------------------------------------------------------------

void expect_failure(const std::string& name, ErrorKind kind, const std::vector<std::string>& parts) {
    const auto f = failure_of([&] { load_minari(fixture(name), LoadOptions{}); });
    EXPECT_EQ(f.kind, kind) << f.message;
    EXPECT_THAT(f.message, HasSubstr(name)) << "the message names the file";
    for (const std::string& part : parts) EXPECT_THAT(f.message, HasSubstr(part));
}

TEST(hdf5Minari, ObservationsMustHaveOneRowMoreThanActions) {
    expect_failure("minari_bad_obs_rows.hdf5", ErrorKind::format,
                   {"episode_1/observations has 7 rows; expected T+1 = 6"});
}

TEST(hdf5Minari, ZeroLengthEpisodesAreRejected) {
    expect_failure("minari_zero_length.hdf5", ErrorKind::format, {"episode_1 has 0 steps"});
}

TEST(hdf5Minari, EndingBeforeTheLastStepIsRejected) {
    expect_failure("minari_early_termination.hdf5", ErrorKind::format,
                   {"episode_0 ends at step 2", "episode_0/terminations[2] is set", "5 steps"});
}

TEST(hdf5Minari, DictObservationGroupsAreUnsupported) {
    expect_failure("minari_dict_obs.hdf5", ErrorKind::unsupported, {"episode_0/observations is a group", "flatten"});
}

TEST(hdf5Minari, NonNumericArraysAreUnsupported) {
    // Complex rewards, which h5py stores as a compound type.
    expect_failure("minari_complex_rewards.hdf5", ErrorKind::unsupported,
                   {"episode_1/rewards has dtype compound", "only numeric arrays"});
}

TEST(hdf5Minari, NonFiniteObservationsAreRejected) {
    expect_failure("minari_nan_obs.hdf5", ErrorKind::format, {"episode_1/observations[2][1] is NaN"});
}

TEST(hdf5Minari, ActionsOutsideTheDiscreteSpaceAreRejected) {
    expect_failure("minari_action_out_of_range", ErrorKind::format,
                   {"episode_0/actions[3] is 2", "Discrete(n=2, start=0)"});
}

// A Discrete start at the edge of int64 must not make "action - start"
// overflow (it used to wrap, accepting every action as 0): the offset is
// computed without overflow and the stored 0/1 actions lie outside the space.
TEST(hdf5Minari, ExtremeDiscreteStartsRejectTheActionsWithoutOverflow) {
    namespace fs = std::filesystem;
    for (const char* start : {"-9223372036854775808", "9223372036854775807"}) {
        const fs::path dir = fs::temp_directory_path() / ("pidail-minari-start-" + std::to_string(getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir / "data");
        fs::copy_file(fixture("minari_cartpole/data/main_data.hdf5"), dir / "data" / "main_data.hdf5");
        std::ofstream(dir / "data" / "metadata.json")
            << R"({"data_format": "hdf5", "action_space": "{\"type\": \"Discrete\", \"n\": 2, \"start\": )" << start
            << R"(}"})";
        try {
            (void)load_minari(dir.string(), LoadOptions{});
            ADD_FAILURE() << "start " << start << ": the actions 0 and 1 loaded";
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), ErrorKind::format) << e.what();
            EXPECT_NE(std::string(e.what()).find(std::string("start=") + start), std::string::npos) << e.what();
        }
        fs::remove_all(dir);
    }
}

TEST(hdf5Minari, TruncatedFilesAreFormatErrors) {
    expect_failure("truncated_half.hdf5", ErrorKind::format, {"not a readable HDF5 file", "truncated"});
}

TEST(hdf5Minari, NonHdf5FilesAreFormatErrors) {
    expect_failure("not_hdf5.hdf5", ErrorKind::format, {"not an HDF5 file"});
}

TEST(hdf5Minari, MissingFilesAndFoldersAreNotFound) {
    expect_failure("no_such_dataset.hdf5", ErrorKind::not_found, {});
    // The fixture folder itself holds no main_data.hdf5.
    const auto f = failure_of([] { load_minari(fixture(""), LoadOptions{}); });
    EXPECT_EQ(f.kind, ErrorKind::not_found);
    EXPECT_THAT(f.message, HasSubstr("neither data/main_data.hdf5 nor main_data.hdf5"));
}

TEST(hdf5Minari, FilesWithoutEpisodeGroupsAreFormatErrors) {
    expect_failure("d4rl_discrete.hdf5", ErrorKind::format, {"episode_<i>"});
}

TEST(hdf5Minari, TheMemoryLimitIsCheckedBeforeReading) {
    LoadOptions tiny;
    tiny.memory_limit = 256;
    const auto f = failure_of([&] { load_minari(fixture("minari_cartpole"), tiny); });
    EXPECT_EQ(f.kind, ErrorKind::out_of_memory);
    EXPECT_THAT(f.message, HasSubstr("main_data.hdf5"));
    EXPECT_THAT(f.message, HasSubstr("14 transitions"));
    EXPECT_THAT(f.message, HasSubstr("memory limit of 256 bytes"));
    LoadOptions enough;
    enough.memory_limit = 1 << 20;
    EXPECT_EQ(load_minari(fixture("minari_cartpole"), enough).size(), 14);
}

TEST(hdf5Minari, Hdf5PrintsNothingOnAnyThread) {
    // HDF5's error printing is per thread; a fresh thread starts with it on.
    for (const char* name : {"truncated_half.hdf5", "not_hdf5.hdf5", "minari_dict_obs.hdf5", "minari_zero_length.hdf5",
                             "d4rl_discrete.hdf5"}) {
        const std::string printed = hdf5_test::stderr_of_thread([&] { load_minari(fixture(name), LoadOptions{}); });
        EXPECT_EQ(printed, "") << name;
        EXPECT_EQ(hdf5_test::stderr_of_thread([&] { detect_format(fixture(name)); }), "") << name;
    }
}

TEST(hdf5Minari, NoFileStaysOpenAfterALoad) {
    hdf5_test::expect_nothing_left_open(
        {"minari_cartpole", "minari_pendulum", "minari_bad_obs_rows.hdf5", "minari_zero_length.hdf5",
         "minari_early_termination.hdf5", "minari_dict_obs.hdf5", "minari_nan_obs.hdf5", "minari_action_out_of_range",
         "truncated_half.hdf5", "minari_complex_rewards.hdf5"},
        [](const std::string& path) { load_minari(path, LoadOptions{}); });
}

}  // namespace
}  // namespace pidail
