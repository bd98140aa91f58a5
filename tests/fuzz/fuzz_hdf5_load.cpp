// libFuzzer target: the HDF5 importers (Minari and D4RL layouts) on arbitrary
// bytes, through pidail::load_dataset with automatic format detection.
//
// HDF5 reads files, not memory, so each input is written to one file in a
// temporary folder of this process (created at the first input, removed at
// exit) and loaded from there. No metadata.json is ever beside it, so Minari
// layouts are read without one. Every input must either load or be rejected
// with pidail::Error, and afterwards no HDF5 identifier may remain open
// (docs/formats.md promises that a failed load leaves no file open); only
// pidail::Error is caught.
//
// libhdf5 itself is not instrumented and, in the 1.10 series, crashes on some
// hostile files and leaks on its error paths; docs/formats.md ("Common to
// the Minari and D4RL layouts") says what this target found there. Such
// inputs are not committed to any replayed corpus. To fuzz past them, with
// libhdf5's own leaks suppressed (hdf5_lsan.supp) and the fixtures copied
// into a scratch corpus folder:
//
//   LSAN_OPTIONS=suppressions=tests/fuzz/hdf5_lsan.supp fuzz_hdf5_load -fork=1
//       -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1 -max_total_time=300 CORPUS
//
// then check each artifact's stack: a finding below a pidail frame is a
// pidail bug. A crashed run leaves its temporary folder behind.
//
// Built with -fsanitize=fuzzer by tests/fuzz/CMakeLists.txt when PIDAIL_FUZZ
// is ON (clang); in every build the HDF5 fixtures run through replay_hdf5_load
// (replay_main.cpp).
#include <hdf5.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "data/load.hpp"
#include "fuzz_options.hpp"
#include "fuzz_target.hpp"

namespace {

[[noreturn]] void die(const std::string& what) {
    std::fprintf(stderr, "fuzz_hdf5_load: %s: %s\n", what.c_str(), std::strerror(errno));
    std::abort();
}

// The per-process folder and the one file inputs are written to.
class InputFile {
public:
    InputFile() {
        const char* tmp = std::getenv("TMPDIR");
        std::string pattern = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/pidail_fuzz_hdf5.XXXXXX";
        std::vector<char> buffer(pattern.begin(), pattern.end());
        buffer.push_back('\0');
        if (mkdtemp(buffer.data()) == nullptr) die("cannot create a folder from '" + pattern + "'");
        dir_ = buffer.data();
        path_ = dir_ + "/input.hdf5";
    }
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;
    ~InputFile() {
        std::remove(path_.c_str());
        rmdir(dir_.c_str());
    }

    // Replaces the file's contents with `data` and returns its path.
    const std::string& write(const uint8_t* data, size_t size) const {
        std::FILE* f = std::fopen(path_.c_str(), "wb");
        if (f == nullptr) die("cannot write '" + path_ + "'");
        const bool written = size == 0 || std::fwrite(data, 1, size, f) == size;
        if (std::fclose(f) != 0 || !written) die("cannot write '" + path_ + "'");
        return path_;
    }

private:
    std::string dir_;
    std::string path_;
};

const InputFile& input_file() {
    static const InputFile file;
    return file;
}

// Aborts when a load left an HDF5 file, group, dataset, datatype or
// attribute open.
void require_nothing_open() {
    const ssize_t open = H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL);
    if (open != 0) {
        std::fprintf(stderr, "fuzz_hdf5_load: %zd HDF5 identifiers are still open after the load\n", open);
        std::abort();
    }
}

}  // namespace

std::string pidail::fuzz::run_input(const uint8_t* data, size_t size) {
    const std::string& path = input_file().write(data, size);
    try {
        const Dataset ds = load_dataset(path, fuzz_load_options(FileFormat::automatic));
        require_nothing_open();
        return std::to_string(ds.size()) + " transitions, " + std::to_string(ds.episode_count()) + " episodes";
    } catch (const Error&) {
        require_nothing_open();
        throw;
    }
}
