// Tests of pidail's .npz reader and writer (src/data/npz.hpp).
//
// Files written by numpy are the corpus seeds tests/fuzz/corpus/npz/good_*.npz;
// tests/fixtures/npz/good_expected.json holds what np.load reads from each
// (converted by numpy to pidail's column types). Both are produced by
// tests/fuzz/make_npz_corpus.py. The rejected files are tests/fuzz/bad/npz/,
// with the expected error of each in tests/fuzz/bad/npz_reasons.tsv.
#include "data/npz.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <time.h>
#include <zip.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "data/npy.hpp"
#include "expect_pidail_error.hpp"

namespace pidail {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using json = nlohmann::json;

const std::string kCorpus = PIDAIL_FIXTURES_DIR "/../fuzz/corpus/npz";
const std::string kBad = PIDAIL_FIXTURES_DIR "/../fuzz/bad/npz";
const std::string kReasons = PIDAIL_FIXTURES_DIR "/../fuzz/bad/npz_reasons.tsv";
const std::string kExpected = PIDAIL_FIXTURES_DIR "/npz/good_expected.json";

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_bytes(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("cannot write " + path);
}

LoadOptions defaults() {
    return LoadOptions{};
}

// ---- datasets ------------------------------------------------------------------

constexpr float kMax = std::numeric_limits<float>::max();
constexpr float kTiny = std::numeric_limits<float>::denorm_min();

// Three episodes with awkward values: float32 extremes, negative zero,
// subnormals, several demonstrators.
Dataset discrete_dataset(bool with_deviated) {
    DatasetShape shape;
    shape.obs_dim = 3;
    shape.kind = ActionKind::discrete;
    shape.action_dim = 1;
    shape.action_count = 4;
    Dataset ds(shape);
    const std::vector<float> obs0 = {kMax, -0.0f, kTiny, -kMax, 1e-38f, 3.14159265f,
                                     0.1f, -0.2f, 0.3f,  7.0f,  8.0f,   -9.0f};
    const std::vector<int32_t> act0 = {0, 3, 2};
    const std::vector<float> rew0 = {1.5f, -0.0f, kMax};
    const std::vector<uint8_t> dev0 = {0, 1, 0};
    EpisodeInput e;
    e.steps = 3;
    e.obs = obs0.data();
    e.discrete_actions = act0.data();
    e.rewards = rew0.data();
    e.terminated = true;
    e.demonstrator = 2;
    e.deviated = with_deviated ? dev0.data() : nullptr;
    ds.add_episode(e);
    const std::vector<float> obs1 = {1, 2, 3, 4, 5, 6};
    const std::vector<int32_t> act1 = {1};
    const std::vector<float> rew1 = {-kTiny};
    const std::vector<uint8_t> dev1 = {1};
    e.steps = 1;
    e.obs = obs1.data();
    e.discrete_actions = act1.data();
    e.rewards = rew1.data();
    e.terminated = false;
    e.demonstrator = 0;
    e.deviated = with_deviated ? dev1.data() : nullptr;
    ds.add_episode(e);
    const std::vector<float> obs2 = {-1, -2, -3, 0.5f, 0.25f, 0.125f, 1e30f, -1e-30f, 2};
    const std::vector<int32_t> act2 = {3, 3};
    const std::vector<float> rew2 = {0.0f, 100.0f};
    const std::vector<uint8_t> dev2 = {1, 1};
    e.steps = 2;
    e.obs = obs2.data();
    e.discrete_actions = act2.data();
    e.rewards = rew2.data();
    e.terminated = true;
    e.demonstrator = 2147483647;
    e.deviated = with_deviated ? dev2.data() : nullptr;
    ds.add_episode(e);
    return ds;
}

Dataset continuous_dataset(bool with_deviated, int episodes = 2, int steps = 4) {
    DatasetShape shape;
    shape.obs_dim = 2;
    shape.kind = ActionKind::continuous;
    shape.action_dim = 3;
    shape.action_count = 0;
    Dataset ds(shape);
    for (int ep = 0; ep < episodes; ++ep) {
        std::vector<float> obs, act, rew;
        std::vector<uint8_t> dev;
        for (int t = 0; t <= steps; ++t) {
            obs.push_back(static_cast<float>(ep * 100 + t) / 3.0f);
            obs.push_back(-static_cast<float>(t) * 1e-40f);
        }
        for (int t = 0; t < steps; ++t) {
            act.insert(act.end(), {static_cast<float>(t) * 0.1f, -1.0f, kMax / static_cast<float>(t + 1)});
            rew.push_back(static_cast<float>(t - ep));
            dev.push_back(static_cast<uint8_t>((t + ep) % 2));
        }
        EpisodeInput e;
        e.steps = steps;
        e.obs = obs.data();
        e.continuous_actions = act.data();
        e.rewards = rew.data();
        e.terminated = ep % 2 == 1;
        e.demonstrator = ep;
        e.deviated = with_deviated ? dev.data() : nullptr;
        ds.add_episode(e);
    }
    return ds;
}

template <class T>
void expect_bits_equal(const std::vector<T>& a, const std::vector<T>& b, const char* name) {
    ASSERT_EQ(a.size(), b.size()) << name;
    if (!a.empty()) {
        EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(T)), 0) << name;
    }
}

void expect_same(const Dataset& a, const Dataset& b) {
    EXPECT_EQ(a.shape().obs_dim, b.shape().obs_dim);
    EXPECT_EQ(a.shape().kind, b.shape().kind);
    EXPECT_EQ(a.shape().action_dim, b.shape().action_dim);
    EXPECT_EQ(a.shape().action_count, b.shape().action_count);
    EXPECT_EQ(a.size(), b.size());
    EXPECT_EQ(a.episode_count(), b.episode_count());
    EXPECT_EQ(a.has_deviated(), b.has_deviated());
    const DatasetColumns& x = a.columns();
    const DatasetColumns& y = b.columns();
    expect_bits_equal(x.obs, y.obs, "obs");
    expect_bits_equal(x.next_obs, y.next_obs, "next_obs");
    expect_bits_equal(x.discrete_actions, y.discrete_actions, "discrete_actions");
    expect_bits_equal(x.continuous_actions, y.continuous_actions, "continuous_actions");
    expect_bits_equal(x.rewards, y.rewards, "rewards");
    expect_bits_equal(x.terminated, y.terminated, "terminated");
    expect_bits_equal(x.truncated, y.truncated, "truncated");
    expect_bits_equal(x.episode, y.episode, "episode");
    expect_bits_equal(x.step, y.step, "step");
    expect_bits_equal(x.demonstrator, y.demonstrator, "demonstrator");
    expect_bits_equal(x.deviated, y.deviated, "deviated");
}

// A fresh directory per test, removed afterwards.
class NpzFiles : public ::testing::Test {
protected:
    void SetUp() override {
        std::string templ = (fs::path(::testing::TempDir()) / "pidail-npz-XXXXXX").string();
        ASSERT_NE(mkdtemp(templ.data()), nullptr);
        dir_ = templ;
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    std::string path(const std::string& name) const { return dir_ + "/" + name; }
    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }
    void round_trip(const Dataset& ds) {
        const std::string p = path("data.npz");
        save_npz(ds, p);
        expect_same(load_npz(p, defaults()), ds);
        const std::string bytes = read_bytes(p);
        expect_same(load_npz_from_memory(bytes.data(), bytes.size(), defaults()), ds);
        EXPECT_EQ(entries(), std::vector<std::string>{"data.npz"});
    }
    std::string dir_;
};

// ---- round trips -----------------------------------------------------------------

TEST_F(NpzFiles, RoundTripDiscreteWithDeviated) {
    round_trip(discrete_dataset(true));
}
TEST_F(NpzFiles, RoundTripDiscreteWithoutDeviated) {
    round_trip(discrete_dataset(false));
}
TEST_F(NpzFiles, RoundTripContinuousWithDeviated) {
    round_trip(continuous_dataset(true));
}
TEST_F(NpzFiles, RoundTripContinuousWithoutDeviated) {
    round_trip(continuous_dataset(false, 3, 5));
}

TEST_F(NpzFiles, RoundTripEmpty) {
    round_trip(Dataset(discrete_dataset(true).shape()));
    round_trip(Dataset(continuous_dataset(false).shape()));
    // An empty dataset that knows its (zero) ground-truth flags keeps knowing.
    const Dataset known(continuous_dataset(true).shape(), DatasetColumns{}, true, ErrorKind::internal);
    ASSERT_TRUE(known.has_deviated());
    round_trip(known);
}

TEST_F(NpzFiles, RoundTripPrunedDataKeepsStepGapsAndIds) {
    const Dataset full = discrete_dataset(true);
    const std::vector<uint8_t> keep = {1, 0, 1, 0, 1, 1};
    const Dataset pruned = full.select(keep.data(), keep.size());
    ASSERT_EQ(pruned.columns().step, (std::vector<int64_t>{0, 2, 0, 1}));
    round_trip(pruned);
}

TEST_F(NpzFiles, WritesTheDocumentedLayout) {
    const Dataset ds = continuous_dataset(true);
    const std::string p = path("layout.npz");
    save_npz(ds, p);
    int code = 0;
    zip_t* za = zip_open(p.c_str(), ZIP_RDONLY | ZIP_CHECKCONS, &code);
    ASSERT_NE(za, nullptr) << code;
    const uint64_t n = static_cast<uint64_t>(ds.size());
    struct Member {
        const char* name;
        const char* descr;
        std::vector<uint64_t> shape;
    };
    const std::vector<Member> want = {
        {"format_version.npy", "<i4", {}}, {"action_count.npy", "<i4", {}},  {"obs.npy", "<f4", {n, 2}},
        {"next_obs.npy", "<f4", {n, 2}},   {"actions.npy", "<f4", {n, 3}},   {"rewards.npy", "<f4", {n}},
        {"terminated.npy", "|b1", {n}},    {"truncated.npy", "|b1", {n}},    {"episode.npy", "<i8", {n}},
        {"step.npy", "<i8", {n}},          {"demonstrator.npy", "<i4", {n}}, {"deviated.npy", "|b1", {n}},
    };
    ASSERT_EQ(zip_get_num_entries(za, 0), static_cast<zip_int64_t>(want.size()));
    for (size_t i = 0; i < want.size(); ++i) {
        SCOPED_TRACE(want[i].name);
        zip_stat_t st;
        ASSERT_EQ(zip_stat_index(za, i, 0, &st), 0);
        EXPECT_STREQ(st.name, want[i].name);
        EXPECT_EQ(st.comp_method, ZIP_CM_STORE);  // like np.savez
        std::string bytes(st.size, '\0');
        zip_file_t* f = zip_fopen_index(za, i, 0);
        ASSERT_NE(f, nullptr);
        ASSERT_EQ(zip_fread(f, bytes.data(), st.size), static_cast<zip_int64_t>(st.size));
        zip_fclose(f);
        const NpyHeader h =
            parse_npy_header(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), want[i].name);
        EXPECT_EQ(h.dtype.descr(), want[i].descr);
        EXPECT_EQ(h.shape, want[i].shape);
        EXPECT_FALSE(h.fortran_order);
        EXPECT_EQ(bytes.substr(0, h.header_bytes), make_npy_header(h.dtype, h.shape));
        EXPECT_EQ(h.header_bytes + h.data_bytes, st.size);
        // The fixed time stamp, 1980-01-01 00:00 (libzip reports local time).
        std::tm when{};
        when.tm_year = 80;
        when.tm_mday = 1;
        when.tm_isdst = -1;
        EXPECT_EQ(st.mtime, std::mktime(&when));
    }
    zip_discard(za);
}

TEST_F(NpzFiles, SameDatasetGivesSameBytes) {
    const Dataset ds = discrete_dataset(true);
    save_npz(ds, path("a.npz"));
    const std::string first = read_bytes(path("a.npz"));
    save_npz(ds, path("a.npz"));  // over the old file
    save_npz(ds, path("b.npz"));
    EXPECT_EQ(read_bytes(path("a.npz")), first);
    EXPECT_EQ(read_bytes(path("b.npz")), first);
    // A copy of the dataset, and the time zone, change nothing either.
    const Dataset copy =
        ds.select(std::vector<uint8_t>(static_cast<size_t>(ds.size()), 1).data(), static_cast<size_t>(ds.size()));
    const char* saved_tz = std::getenv("TZ");
    const std::string old_tz = saved_tz ? saved_tz : "";
    for (const char* tz : {"UTC0", "EST5EDT,M3.2.0,M11.1.0", "JST-9", "NZST-12NZDT,M9.5.0,M4.1.0/3"}) {
        SCOPED_TRACE(tz);
        setenv("TZ", tz, 1);
        tzset();
        save_npz(copy, path("c.npz"));
        EXPECT_EQ(read_bytes(path("c.npz")), first);
    }
    if (saved_tz) {
        setenv("TZ", old_tz.c_str(), 1);
    } else {
        unsetenv("TZ");
    }
    tzset();
}

// ---- files written by numpy ----------------------------------------------------------

std::vector<float> floats(const json& j) {
    std::vector<float> out;
    for (const json& v : j) out.push_back(static_cast<float>(v.get<double>()));
    return out;
}

template <class T>
std::vector<T> ints(const json& j) {
    std::vector<T> out;
    for (const json& v : j) out.push_back(v.get<T>());
    return out;
}

void expect_numpy_values(const Dataset& ds, const json& e) {
    EXPECT_EQ(ds.size(), e.at("size").get<int64_t>());
    EXPECT_EQ(ds.shape().obs_dim, e.at("obs_dim").get<int32_t>());
    const bool discrete = e.at("discrete").get<bool>();
    EXPECT_EQ(ds.shape().kind, discrete ? ActionKind::discrete : ActionKind::continuous);
    EXPECT_EQ(ds.shape().action_count, e.at("action_count").get<int32_t>());
    EXPECT_EQ(ds.shape().action_dim, e.at("action_dim").get<int32_t>());
    EXPECT_EQ(ds.episode_count(), e.at("episode_count").get<int64_t>());
    EXPECT_EQ(ds.has_deviated(), e.at("has_deviated").get<bool>());
    const DatasetColumns& c = ds.columns();
    expect_bits_equal(c.obs, floats(e.at("obs")), "obs");
    expect_bits_equal(c.next_obs, floats(e.at("next_obs")), "next_obs");
    if (discrete) {
        EXPECT_EQ(c.discrete_actions, ints<int32_t>(e.at("actions")));
        EXPECT_TRUE(c.continuous_actions.empty());
    } else {
        expect_bits_equal(c.continuous_actions, floats(e.at("actions")), "actions");
        EXPECT_TRUE(c.discrete_actions.empty());
    }
    expect_bits_equal(c.rewards, floats(e.at("rewards")), "rewards");
    EXPECT_EQ(c.terminated, ints<uint8_t>(e.at("terminated")));
    EXPECT_EQ(c.truncated, ints<uint8_t>(e.at("truncated")));
    EXPECT_EQ(c.episode, ints<int64_t>(e.at("episode")));
    EXPECT_EQ(c.step, ints<int64_t>(e.at("step")));
    EXPECT_EQ(c.demonstrator, ints<int32_t>(e.at("demonstrator")));
    EXPECT_EQ(c.deviated, ints<uint8_t>(e.at("deviated")));
}

TEST(NpzNumpyFiles, LoadWithTheValuesNumpyWrote) {
    std::ifstream in(kExpected);
    ASSERT_TRUE(in) << kExpected;
    const json expected = json::parse(in).at("files");
    std::set<std::string> corpus_good;
    for (const auto& entry : fs::directory_iterator(kCorpus)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("good_", 0) == 0) corpus_good.insert(name);
    }
    std::set<std::string> listed;
    for (const auto& [name, e] : expected.items()) listed.insert(name);
    EXPECT_EQ(listed, corpus_good) << "good_expected.json and the corpus disagree; rerun make_npz_corpus.py";
    ASSERT_GE(listed.size(), 10u);
    for (const auto& [name, e] : expected.items()) {
        SCOPED_TRACE(name);
        const std::string p = kCorpus + "/" + name;
        try {
            expect_numpy_values(load_npz(p, defaults()), e);
            const std::string bytes = read_bytes(p);
            expect_numpy_values(load_npz_from_memory(bytes.data(), bytes.size(), defaults()), e);
        } catch (const Error& err) {
            ADD_FAILURE() << "rejected: " << err.what();
        }
    }
}

// Whether `message` contains `fragments` or one of its " || " alternatives
// (the format of tests/fuzz/bad/npz_reasons.tsv).
bool matches_reason(const std::string& message, const std::string& fragments) {
    const std::string separator = " || ";
    for (size_t begin = 0;;) {
        const size_t end = fragments.find(separator, begin);
        if (message.find(fragments.substr(begin, end - begin)) != std::string::npos) return true;
        if (end == std::string::npos) return false;
        begin = end + separator.size();
    }
}

// Every defective file is rejected for its defect when read from disk too
// (the fuzz replay reads them from memory).
TEST(NpzBadFiles, RejectedFromDiskForTheirDefect) {
    std::ifstream in(kReasons);
    ASSERT_TRUE(in) << kReasons;
    std::string line;
    int checked = 0;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        const size_t a = line.find('\t');
        const size_t b = line.find('\t', a + 1);
        ASSERT_NE(b, std::string::npos) << line;
        const std::string name = line.substr(0, a);
        const std::string kind = line.substr(a + 1, b - a - 1);
        const std::string fragment = line.substr(b + 1);
        SCOPED_TRACE(name);
        LoadOptions o;
        o.memory_limit = uint64_t{64} << 20;  // as the fuzz target's
        try {
            load_npz(kBad + "/" + name, o);
            ADD_FAILURE() << "loaded";
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), kind == "out_of_memory" ? ErrorKind::out_of_memory : ErrorKind::format) << e.what();
            EXPECT_TRUE(matches_reason(e.what(), fragment)) << e.what() << "\nexpected: " << fragment;
        }
        ++checked;
    }
    EXPECT_GT(checked, 80);
}

// ---- limits and damage --------------------------------------------------------------

TEST_F(NpzFiles, MemoryLimitIsOutOfMemory) {
    const Dataset ds = continuous_dataset(true, 4, 10);
    const std::string p = path("big.npz");
    save_npz(ds, p);
    const uint64_t need = static_cast<uint64_t>(ds.size()) * ds.shape().bytes_per_transition();
    LoadOptions o;
    o.memory_limit = need;
    expect_same(load_npz(p, o), ds);
    o.memory_limit = need - 1;
    EXPECT_PIDAIL_ERROR(ErrorKind::out_of_memory, "more than the memory limit of " + std::to_string(need - 1),
                        load_npz(p, o));
    const std::string bytes = read_bytes(p);
    EXPECT_PIDAIL_ERROR(ErrorKind::out_of_memory, "'<memory>' holds 40 transitions",
                        load_npz_from_memory(bytes.data(), bytes.size(), o));
    o.memory_limit = 1;
    EXPECT_PIDAIL_ERROR(ErrorKind::out_of_memory, "raise memory_limit", load_npz(p, o));
    o.memory_limit = 0;  // the default limit
    expect_same(load_npz(p, o), ds);
}

TEST_F(NpzFiles, MissingFilesAndNonArchives) {
    EXPECT_PIDAIL_ERROR(ErrorKind::not_found, "no file '" + path("absent.npz") + "'",
                        load_npz(path("absent.npz"), defaults()));
    EXPECT_PIDAIL_ERROR(ErrorKind::not_found, "no file", load_npz(path("no/such/dir.npz"), defaults()));
    write_bytes(path("text.npz"), "hello, I am not a zip archive\n");
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "is not a readable .npz (zip) archive",
                        load_npz(path("text.npz"), defaults()));
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "'<memory>' has no member 'format_version.npy'",
                        load_npz_from_memory(nullptr, 0, defaults()));
}

// A changed data byte breaks the member's CRC-32; the file is rejected
// rather than loaded with the wrong value.
TEST_F(NpzFiles, CorruptedDataIsRejected) {
    const Dataset ds = discrete_dataset(true);
    save_npz(ds, path("a.npz"));
    std::string bytes = read_bytes(path("a.npz"));
    const std::string rewards_header = make_npy_header(NpyDType{'f', 4, false}, {6});
    const size_t at = bytes.find(rewards_header);
    ASSERT_NE(at, std::string::npos);
    bytes[at + rewards_header.size() + 4] ^= 0x01;  // the lowest mantissa bit of rewards[1]
    write_bytes(path("a.npz"), bytes);
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "member 'rewards.npy' is corrupt: CRC error",
                        load_npz(path("a.npz"), defaults()));
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "CRC error", load_npz_from_memory(bytes.data(), bytes.size(), defaults()));
}

// Every prefix of a valid file, and every single-byte change to it, is
// rejected with Error(format), or loads with the same transitions (a change
// to, say, a time stamp is harmless; a renamed optional member just drops
// that column).
TEST(NpzDamage, TruncationsAndByteChangesNeverLoadWrongData) {
    const std::string good_path = kCorpus + "/good_discrete_savez.npz";
    const std::string good = read_bytes(good_path);
    const Dataset original = load_npz(good_path, defaults());
    auto check = [&](const std::string& bytes, const std::string& what) {
        try {
            const Dataset ds = load_npz_from_memory(bytes.data(), bytes.size(), defaults());
            const DatasetColumns& a = ds.columns();
            const DatasetColumns& b = original.columns();
            const bool same = a.obs == b.obs && a.next_obs == b.next_obs && a.discrete_actions == b.discrete_actions &&
                              a.rewards == b.rewards && a.terminated == b.terminated && a.truncated == b.truncated &&
                              a.episode == b.episode && a.step == b.step &&
                              (a.demonstrator == b.demonstrator ||
                               a.demonstrator == std::vector<int32_t>(b.demonstrator.size(), 0)) &&
                              (a.deviated == b.deviated || !ds.has_deviated());
            EXPECT_TRUE(same) << what << " loaded different data";
        } catch (const Error& e) {
            EXPECT_EQ(e.kind(), ErrorKind::format) << what << ": " << e.what();
        }
    };
    for (size_t len = 0; len < good.size(); len += 7) check(good.substr(0, len), "prefix of " + std::to_string(len));
    for (size_t i = 0; i < good.size(); ++i) {
        for (const uint8_t mask : {0x01, 0x80, 0xFF}) {
            std::string bytes = good;
            bytes[i] = static_cast<char>(static_cast<uint8_t>(bytes[i]) ^ mask);
            check(bytes, "byte " + std::to_string(i) + " ^ " + std::to_string(mask));
        }
    }
}

// ---- atomic saving ------------------------------------------------------------------

TEST_F(NpzFiles, FailedWriteLeavesTheOldFile) {
    const Dataset ds = discrete_dataset(true);
    const std::string p = path("data.npz");
    save_npz(ds, p);
    const std::string before = read_bytes(p);
    std::string tmp_seen;
    EXPECT_THROW(replace_file_atomically(p,
                                         [&](const std::string& tmp) {
                                             tmp_seen = tmp;
                                             write_bytes(tmp, "half a new file");
                                             throw std::runtime_error("disk on fire");
                                         }),
                 std::runtime_error);
    EXPECT_EQ(fs::path(tmp_seen).parent_path(), fs::path(p).parent_path());
    EXPECT_EQ(read_bytes(p), before);
    EXPECT_EQ(entries(), std::vector<std::string>{"data.npz"});
    expect_same(load_npz(p, defaults()), ds);
}

// A save that runs out of room halfway through (here: a file size limit)
// fails with Error(io), keeps the old file and leaves no temporary files.
TEST_F(NpzFiles, SaveFailingMidwayLeavesTheOldFile) {
    const Dataset small = discrete_dataset(false);
    const std::string p = path("data.npz");
    save_npz(small, p);
    const std::string before = read_bytes(p);
    const Dataset big = continuous_dataset(true, 40, 50);

    rlimit saved{};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
    struct sigaction ignore {};
    struct sigaction old_action {};
    ignore.sa_handler = SIG_IGN;
    ASSERT_EQ(sigaction(SIGXFSZ, &ignore, &old_action), 0);
    rlimit small_files = saved;
    small_files.rlim_cur = 16384;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small_files), 0);
    bool failed = false;
    try {
        save_npz(big, p);
    } catch (const Error& e) {
        failed = true;
        EXPECT_EQ(e.kind(), ErrorKind::io) << e.what();
        // The system's reason is in the message (here the file-size limit; on
        // a full disk "No space left on device").
        EXPECT_NE(std::string(e.what()).find("File too large"), std::string::npos) << e.what();
    }
    setrlimit(RLIMIT_FSIZE, &saved);
    sigaction(SIGXFSZ, &old_action, nullptr);
    EXPECT_TRUE(failed);
    EXPECT_EQ(read_bytes(p), before);
    EXPECT_EQ(entries(), std::vector<std::string>{"data.npz"});
    save_npz(big, p);  // and with room it works
    expect_same(load_npz(p, defaults()), big);
}

TEST_F(NpzFiles, SaveIntoMissingDirectoryFails) {
    const Dataset ds = discrete_dataset(true);
    EXPECT_PIDAIL_ERROR(ErrorKind::io, "cannot create a temporary file beside '" + path("missing/data.npz") + "'",
                        save_npz(ds, path("missing/data.npz")));
    EXPECT_TRUE(entries().empty());
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "is a directory", save_npz(ds, dir_));
    EXPECT_TRUE(entries().empty());
}

}  // namespace
}  // namespace pidail
