// replace_file_atomically: new files, replacements, failures that must leave
// the old file and the directory as they were, permissions, and concurrent
// writers.
#include "core/atomic_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/error.hpp"

namespace pidail {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

std::string read_all(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("test helper: cannot open " + path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_all(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) throw std::runtime_error("test helper: cannot write " + path);
}

std::vector<std::string> list_dir(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

mode_t mode_of(const std::string& path) {
    struct stat info {};
    if (stat(path.c_str(), &info) != 0) throw std::runtime_error("test helper: cannot stat " + path);
    return info.st_mode & 07777;
}

// A writer that puts `bytes` into the temporary file it is given.
std::function<void(const std::string&)> writer_of(std::string bytes) {
    return [bytes = std::move(bytes)](const std::string& tmp) { write_all(tmp, bytes); };
}

// Sets the process umask for the lifetime of the object.
class UmaskGuard {
public:
    explicit UmaskGuard(mode_t mask) : previous_(umask(mask)) {}
    ~UmaskGuard() { umask(previous_); }
    UmaskGuard(const UmaskGuard&) = delete;
    UmaskGuard& operator=(const UmaskGuard&) = delete;

private:
    mode_t previous_;
};

class AtomicFile : public ::testing::Test {
protected:
    void SetUp() override {
        std::string pattern = (fs::temp_directory_path() / "pidail-atomic-XXXXXX").string();
        ASSERT_NE(mkdtemp(pattern.data()), nullptr) << std::strerror(errno);
        dir_ = pattern;
    }
    void TearDown() override {
        std::error_code ignored;
        fs::remove_all(dir_, ignored);
    }
    std::string in_dir(const std::string& name) const { return dir_ + "/" + name; }

    std::string dir_;
};

TEST_F(AtomicFile, CreatesANewFile) {
    const std::string target = in_dir("out.bin");
    std::string seen_tmp;
    replace_file_atomically(target, [&](const std::string& tmp) {
        seen_tmp = tmp;
        // The temporary file exists already, beside the target.
        EXPECT_TRUE(fs::is_regular_file(tmp));
        write_all(tmp, std::string("hello\0world", 11));
    });
    EXPECT_EQ(read_all(target), std::string("hello\0world", 11));
    EXPECT_EQ(fs::path(seen_tmp).parent_path(), fs::path(target).parent_path());
    EXPECT_NE(seen_tmp, target);
    EXPECT_FALSE(fs::exists(seen_tmp));
    EXPECT_THAT(list_dir(dir_), ElementsAre("out.bin"));
}

TEST_F(AtomicFile, ReplacesAnExistingFile) {
    const std::string target = in_dir("out.bin");
    write_all(target, "the old contents, longer than the new ones");
    replace_file_atomically(target, writer_of("new"));
    EXPECT_EQ(read_all(target), "new");
    EXPECT_THAT(list_dir(dir_), ElementsAre("out.bin"));

    replace_file_atomically(target, writer_of(""));
    EXPECT_EQ(read_all(target), "");
    EXPECT_THAT(list_dir(dir_), ElementsAre("out.bin"));
}

TEST_F(AtomicFile, RelativePathInTheCurrentDirectory) {
    const std::string before = fs::current_path().string();
    ASSERT_EQ(chdir(dir_.c_str()), 0);
    try {
        replace_file_atomically("plain.txt", writer_of("relative"));
    } catch (...) {
        EXPECT_EQ(chdir(before.c_str()), 0);
        throw;
    }
    ASSERT_EQ(chdir(before.c_str()), 0);
    EXPECT_EQ(read_all(in_dir("plain.txt")), "relative");
    EXPECT_THAT(list_dir(dir_), ElementsAre("plain.txt"));
}

TEST_F(AtomicFile, WriterThrowingErrorLeavesTheOldFile) {
    const std::string target = in_dir("out.bin");
    const std::string old_bytes("old\0\xff\x01 bytes", 12);
    write_all(target, old_bytes);
    std::string seen_tmp;
    try {
        replace_file_atomically(target, [&](const std::string& tmp) {
            seen_tmp = tmp;
            write_all(tmp, "half of the new contents");
            fail(ErrorKind::format, "the writer gave up at byte ", 24);
        });
        FAIL() << "the writer's exception did not propagate";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::format);
        EXPECT_STREQ(e.what(), "the writer gave up at byte 24");
    }
    EXPECT_FALSE(seen_tmp.empty());
    EXPECT_EQ(read_all(target), old_bytes);
    EXPECT_THAT(list_dir(dir_), ElementsAre("out.bin"));
}

TEST_F(AtomicFile, WriterThrowingRuntimeErrorLeavesTheOldFile) {
    const std::string target = in_dir("out.bin");
    write_all(target, "old");
    EXPECT_THROW(
        {
            try {
                replace_file_atomically(target, [](const std::string& tmp) {
                    write_all(tmp, "partial");
                    throw std::runtime_error("disk on fire");
                });
            } catch (const std::runtime_error& e) {
                EXPECT_STREQ(e.what(), "disk on fire");
                EXPECT_EQ(dynamic_cast<const Error*>(&e), nullptr) << "the exception was translated";
                throw;
            }
        },
        std::runtime_error);
    EXPECT_EQ(read_all(target), "old");
    EXPECT_THAT(list_dir(dir_), ElementsAre("out.bin"));
}

TEST_F(AtomicFile, WriterThrowingWithoutAnOldFileCreatesNothing) {
    const std::string target = in_dir("never.bin");
    EXPECT_THROW(replace_file_atomically(target,
                                         [](const std::string& tmp) {
                                             write_all(tmp, "partial");
                                             throw std::runtime_error("no");
                                         }),
                 std::runtime_error);
    EXPECT_THAT(list_dir(dir_), IsEmpty());
}

TEST_F(AtomicFile, TargetThatIsADirectoryIsRejected) {
    const std::string target = in_dir("sub");
    fs::create_directory(target);
    bool called = false;
    try {
        replace_file_atomically(target, [&](const std::string&) { called = true; });
        FAIL() << "replacing a directory succeeded";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::invalid_argument);
        EXPECT_THAT(e.what(), HasSubstr(target));
    }
    EXPECT_FALSE(called);
    EXPECT_TRUE(fs::is_directory(target));
    EXPECT_THAT(list_dir(dir_), ElementsAre("sub"));
    EXPECT_THAT(list_dir(target), IsEmpty());
}

TEST_F(AtomicFile, MissingDirectoryFailsWithIoNamingThePath) {
    const std::string target = in_dir("missing/out.bin");
    bool called = false;
    try {
        replace_file_atomically(target, [&](const std::string&) { called = true; });
        FAIL() << "writing into a missing directory succeeded";
    } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::io);
        EXPECT_THAT(e.what(), HasSubstr(target));
        EXPECT_THAT(e.what(), HasSubstr(std::strerror(ENOENT)));
    }
    EXPECT_FALSE(called);
    EXPECT_THAT(list_dir(dir_), IsEmpty());
}

TEST_F(AtomicFile, ReplacedFileKeepsItsPermissions) {
    const UmaskGuard mask(077);  // a new file would get 0600
    for (const mode_t mode : {mode_t{0640}, mode_t{0751}, mode_t{0444}}) {
        const std::string target = in_dir("kept-" + std::to_string(mode));
        write_all(target, "old");
        ASSERT_EQ(chmod(target.c_str(), mode), 0);
        replace_file_atomically(target, writer_of("new"));
        EXPECT_EQ(read_all(target), "new");
        EXPECT_EQ(mode_of(target), mode) << std::oct << "expected 0" << mode << ", got 0" << mode_of(target);
    }
}

TEST_F(AtomicFile, NewFileGetsTheUmaskedDefaultMode) {
    for (const mode_t mask : {mode_t{022}, mode_t{027}, mode_t{077}, mode_t{0}}) {
        const UmaskGuard guard(mask);
        const std::string target = in_dir("new-" + std::to_string(mask));
        replace_file_atomically(target, writer_of("x"));
        const mode_t expected = 0666 & ~mask;
        EXPECT_EQ(mode_of(target), expected)
            << std::oct << "umask 0" << mask << ": expected 0" << expected << ", got 0" << mode_of(target);
    }
}

// Every writer produces a file whose bytes all equal its own marker, so a
// torn or mixed file is recognisable.
std::string contents_of(int writer, int round) {
    const char marker = static_cast<char>('A' + writer);
    return std::string(static_cast<size_t>(32768 + 1024 * round), marker);
}

bool is_complete(const std::string& bytes, int writers, int rounds) {
    if (bytes.empty()) return false;
    const int writer = bytes[0] - 'A';
    if (writer < 0 || writer >= writers) return false;
    for (int round = 0; round < rounds; ++round) {
        if (bytes == contents_of(writer, round)) return true;
    }
    return false;
}

TEST_F(AtomicFile, ConcurrentReplacementsLeaveOneCompleteFile) {
    constexpr int kWriters = 6;
    constexpr int kRounds = 15;
    const std::string target = in_dir("shared.bin");
    write_all(target, contents_of(0, 0));

    std::atomic<int> failures{0};
    std::atomic<int> torn_reads{0};
    std::atomic<int> reads{0};
    std::atomic<bool> done{false};

    std::thread reader([&] {
        while (!done.load()) {
            std::ifstream in(target, std::ios::binary);
            if (!in) continue;
            const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            ++reads;
            if (!is_complete(bytes, kWriters, kRounds)) ++torn_reads;
        }
    });
    std::vector<std::thread> writers;
    for (int w = 0; w < kWriters; ++w) {
        writers.emplace_back([&, w] {
            for (int round = 0; round < kRounds; ++round) {
                try {
                    replace_file_atomically(target, writer_of(contents_of(w, round)));
                } catch (...) {
                    ++failures;
                }
            }
        });
    }
    for (auto& t : writers) t.join();
    done = true;
    reader.join();

    EXPECT_EQ(failures.load(), 0);
    EXPECT_EQ(torn_reads.load(), 0) << "of " << reads.load() << " reads";
    EXPECT_TRUE(is_complete(read_all(target), kWriters, kRounds));
    // Each writer's last round is the last thing it wrote; the survivor is
    // one of those.
    const std::string final_bytes = read_all(target);
    const int survivor = final_bytes[0] - 'A';
    ASSERT_GE(survivor, 0);
    ASSERT_LT(survivor, kWriters);
    EXPECT_EQ(final_bytes, contents_of(survivor, kRounds - 1));
    EXPECT_THAT(list_dir(dir_), ElementsAre("shared.bin"));
}

}  // namespace
}  // namespace pidail
