// Shared by the Minari and D4RL importer tests: where the fixtures written by
// tests/fixtures/make_hdf5_fixtures.py live, and a comparison of a loaded
// dataset against the facts that script computed in Python.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "data/dataset.hpp"

namespace pidail::hdf5_test {

inline std::string fixture(const std::string& name) {
    return std::string(PIDAIL_FIXTURES_DIR) + "/hdf5/" + name;
}

// The "cases" list of <name>.expected.json.
inline nlohmann::json expected_cases(const std::string& name) {
    std::ifstream in(fixture(name + ".expected.json"));
    if (!in) {
        ADD_FAILURE() << "cannot open " << fixture(name + ".expected.json");
        return nlohmann::json::array();
    }
    return nlohmann::json::parse(in).at("cases");
}

inline void expect_row(const std::vector<float>& column, size_t row, size_t width, const nlohmann::json& want,
                       const char* what) {
    ASSERT_EQ(want.size(), width) << what;
    for (size_t j = 0; j < width; ++j) {
        EXPECT_EQ(column.at(row * width + j), want[j].get<float>()) << what << "[" << j << "]";
    }
}

inline void expect_action(const Dataset& ds, size_t row, const nlohmann::json& want, const char* what) {
    const auto& c = ds.columns();
    if (ds.shape().kind == ActionKind::discrete) {
        EXPECT_EQ(c.discrete_actions.at(row), want.get<int32_t>()) << what;
    } else {
        expect_row(c.continuous_actions, row, static_cast<size_t>(ds.shape().action_dim), want, what);
    }
}

inline void expect_near_sum(double got, double want, const std::string& what) {
    EXPECT_NEAR(got, want, 1e-9 * std::max(1.0, std::fabs(want))) << what;
}

// Compares `ds` with one case of an expected-facts file.
inline void expect_facts(const Dataset& ds, const nlohmann::json& facts) {
    const auto& c = ds.columns();
    const DatasetShape& s = ds.shape();
    ASSERT_EQ(ds.size(), facts.at("transitions").get<int64_t>());
    EXPECT_EQ(ds.episode_count(), facts.at("episodes").get<int64_t>());
    ASSERT_EQ(s.obs_dim, facts.at("obs_dim").get<int32_t>());
    const bool discrete = facts.at("action_kind") == "discrete";
    ASSERT_EQ(s.kind, discrete ? ActionKind::discrete : ActionKind::continuous);
    EXPECT_EQ(s.action_count, facts.at("action_count").get<int32_t>());
    EXPECT_EQ(s.action_dim, facts.at("action_dim").get<int32_t>());

    const size_t d = static_cast<size_t>(s.obs_dim);
    const size_t last = static_cast<size_t>(ds.size() - 1);
    expect_row(c.obs, 0, d, facts.at("first_obs"), "first obs");
    expect_row(c.obs, last, d, facts.at("last_obs"), "last obs");
    expect_row(c.next_obs, 0, d, facts.at("first_next_obs"), "first next_obs");
    expect_row(c.next_obs, last, d, facts.at("last_next_obs"), "last next_obs");
    expect_action(ds, 0, facts.at("first_action"), "first action");
    expect_action(ds, last, facts.at("last_action"), "last action");

    double reward_sum = 0;
    std::vector<int64_t> lengths;
    std::vector<double> episode_sums;
    std::vector<size_t> episode_starts;
    int64_t terminated = 0, truncated = 0;
    for (size_t i = 0; i < c.rewards.size(); ++i) {
        if (i == 0 || c.episode[i] != c.episode[i - 1]) {
            lengths.push_back(0);
            episode_sums.push_back(0);
            episode_starts.push_back(i);
        }
        ++lengths.back();
        episode_sums.back() += double{c.rewards[i]};
        reward_sum += double{c.rewards[i]};
        terminated += c.terminated[i];
        truncated += c.truncated[i];
        EXPECT_EQ(c.demonstrator[i], 0);
    }
    expect_near_sum(reward_sum, facts.at("reward_sum").get<double>(), "reward sum");
    EXPECT_EQ(lengths, facts.at("episode_lengths").get<std::vector<int64_t>>());
    const auto want_sums = facts.at("episode_reward_sums").get<std::vector<double>>();
    ASSERT_EQ(episode_sums.size(), want_sums.size());
    for (size_t e = 0; e < want_sums.size(); ++e) {
        expect_near_sum(episode_sums[e], want_sums[e], "reward sum of episode " + std::to_string(e));
        expect_row(c.obs, episode_starts[e], d, facts.at("episode_first_obs").at(e), "episode's first obs");
    }
    EXPECT_EQ(terminated, facts.at("terminated").get<int64_t>());
    EXPECT_EQ(truncated, facts.at("truncated").get<int64_t>());
    EXPECT_FALSE(ds.has_deviated());
}

struct Failure {
    ErrorKind kind = ErrorKind::internal;
    std::string message;
};

// The pidail::Error `load` throws; a test failure when it throws nothing.
inline Failure failure_of(const std::function<void()>& load) {
    try {
        load();
    } catch (const Error& e) {
        return Failure{e.kind(), e.what()};
    }
    ADD_FAILURE() << "expected a pidail::Error";
    return Failure{};
}

// What `work` printed to stderr when run on a fresh thread, where HDF5's
// per-thread error printing starts out enabled.
inline std::string stderr_of_thread(const std::function<void()>& work) {
    ::testing::internal::CaptureStderr();
    std::thread t([&] {
        try {
            work();
        } catch (const Error&) {
            // the error itself is checked elsewhere; only the output matters here
        }
    });
    t.join();
    return ::testing::internal::GetCapturedStderr();
}

// How many of this process's file descriptors point into the fixture
// folder. HDF5 keeps a file open while any identifier into it is open, so a
// leaked hid_t shows up here after the load has returned or thrown.
inline int open_fixture_descriptors() {
    int count = 0;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator("/proc/self/fd", ec)) {
        std::error_code link_ec;
        const auto target = std::filesystem::read_symlink(entry.path(), link_ec);
        if (!link_ec && target.string().find("/fixtures/hdf5/") != std::string::npos) ++count;
    }
    return count;
}

// Loads each fixture in `names` with `load` (malformed ones fail, which is
// fine) and checks that no descriptor into the fixture folder stays open.
template <class Load>
void expect_nothing_left_open(std::initializer_list<const char*> names, const Load& load) {
    for (const char* name : names) {
        try {
            load(fixture(name));
        } catch (const Error&) {
            // malformed fixtures fail; what matters is what they leave open
        }
        EXPECT_EQ(open_fixture_descriptors(), 0) << name;
    }
}

}  // namespace pidail::hdf5_test
