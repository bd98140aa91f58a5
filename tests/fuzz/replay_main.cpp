// replay_<target>: runs files through a fuzz target's entry point without
// libFuzzer (any compiler), and checks what a committed corpus promises.
// tests/fuzz/CMakeLists.txt compiles this file once per target, with that
// target's fuzz_<target>.cpp (see fuzz_target.hpp).
//
//   replay_<target> [--expect=MODE] [--prefix=P] [--reasons=TSV] PATH...
//
// PATH is a file or a directory (its regular files, sorted by name; names
// starting with '.' are skipped). Options apply to the PATHs after them:
//   --expect=any       (default) feed each file to LLVMFuzzerTestOneInput;
//                      only a crash or an escaping exception fails
//   --expect=rejected  each file must be rejected with pidail::Error of kind
//                      format or out_of_memory (with --reasons: of its listed kind)
//   --expect=loaded    each file must be accepted
//   --prefix=P         directories contribute only files whose names start with P
//   --reasons=TSV      lines "file<TAB>kind<TAB>fragment": every rejected file
//                      must be listed, fail with that kind and a message
//                      containing the fragment (or one of several separated
//                      by " || "); every listed file must be seen
// Exit status 0 when every file met its expectation and every PATH held at
// least one file; failures are named one per line on stderr.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <typeinfo>
#include <vector>

#include "core/error.hpp"
#include "fuzz_target.hpp"

namespace {

namespace fs = std::filesystem;

enum class Expect { any, rejected, loaded };

struct Reason {
    std::string kind;
    std::string fragment;
};

const char* kind_name(pidail::ErrorKind kind) {
    using pidail::ErrorKind;
    switch (kind) {
        case ErrorKind::invalid_argument: return "invalid_argument";
        case ErrorKind::bad_def: return "bad_def";
        case ErrorKind::out_of_memory: return "out_of_memory";
        case ErrorKind::shape: return "shape";
        case ErrorKind::state: return "state";
        case ErrorKind::io: return "io";
        case ErrorKind::format: return "format";
        case ErrorKind::not_found: return "not_found";
        case ErrorKind::unsupported: return "unsupported";
        case ErrorKind::cancelled: return "cancelled";
        case ErrorKind::numeric: return "numeric";
        case ErrorKind::internal: return "internal";
        case ErrorKind::host: return "host";
    }
    return "unknown";
}

// Whether `message` contains `fragments` or one of its " || " alternatives.
bool matches(const std::string& message, const std::string& fragments) {
    const std::string separator = " || ";
    size_t begin = 0;
    while (true) {
        const size_t end = fragments.find(separator, begin);
        if (message.find(fragments.substr(begin, end - begin)) != std::string::npos) return true;
        if (end == std::string::npos) return false;
        begin = end + separator.size();
    }
}

bool read_file(const fs::path& path, std::vector<uint8_t>* out) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    out->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return !in.bad();
}

std::map<std::string, Reason> read_reasons(const std::string& path, bool* ok) {
    std::map<std::string, Reason> reasons;
    std::ifstream in(path);
    *ok = static_cast<bool>(in);
    std::string line;
    while (*ok && std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        const size_t a = line.find('\t');
        const size_t b = a == std::string::npos ? a : line.find('\t', a + 1);
        if (b == std::string::npos) {
            std::cerr << path << ": malformed line: " << line << "\n";
            *ok = false;
            break;
        }
        reasons[line.substr(0, a)] = Reason{line.substr(a + 1, b - a - 1), line.substr(b + 1)};
    }
    return reasons;
}

class Replay {
public:
    bool set_reasons(const std::string& path) {
        bool ok = false;
        reasons_ = read_reasons(path, &ok);
        if (!ok) std::cerr << "cannot read the reasons file '" << path << "'\n";
        return ok;
    }

    void run_path(const std::string& arg, Expect expect, const std::string& prefix) {
        std::vector<fs::path> files;
        std::error_code ec;
        if (fs::is_directory(arg, ec)) {
            for (const auto& entry : fs::directory_iterator(arg, ec)) {
                const std::string name = entry.path().filename().string();
                if (entry.is_regular_file() && name[0] != '.' && name.rfind(prefix, 0) == 0) {
                    files.push_back(entry.path());
                }
            }
            std::sort(files.begin(), files.end());
        } else if (fs::is_regular_file(arg, ec)) {
            files.push_back(arg);
        }
        if (ec || files.empty()) {
            failure(arg, "no files to replay" + (ec ? ": " + ec.message() : std::string()));
            return;
        }
        for (const fs::path& f : files) run_file(f, expect);
    }

    int finish() {
        for (const auto& [name, reason] : reasons_) {
            if (seen_.count(name) == 0) failure(name, "is listed in the reasons file but was not replayed");
        }
        std::cout << "replayed " << count_ << " files, " << failures_ << " failures\n";
        return failures_ == 0 ? 0 : 1;
    }

private:
    void failure(const std::string& what, const std::string& why) {
        std::cerr << "FAIL " << what << ": " << why << "\n";
        ++failures_;
    }

    void run_file(const fs::path& path, Expect expect) {
        std::vector<uint8_t> bytes;
        if (!read_file(path, &bytes)) {
            failure(path.string(), "cannot be read");
            return;
        }
        ++count_;
        const std::string name = path.filename().string();
        if (expect == Expect::rejected) seen_.insert(name);
        if (expect == Expect::any) {
            std::cout << "replay " << path.string() << std::endl;
            LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
            return;
        }
        try {
            const std::string accepted = pidail::fuzz::run_input(bytes.data(), bytes.size());
            if (expect == Expect::rejected) {
                failure(path.string(), "accepted (" + accepted + ") but must be rejected");
            } else {
                std::cout << "accepted " << path.string() << ": " << accepted << "\n";
            }
        } catch (const pidail::Error& e) {
            const std::string kind = kind_name(e.kind());
            if (expect == Expect::loaded) {
                failure(path.string(), "must be accepted but was rejected (" + kind + "): " + e.what());
                return;
            }
            // Files are rejected as format errors (or over a memory limit); with
            // a reasons file, the kind it lists for each file decides.
            if (reasons_.empty() && e.kind() != pidail::ErrorKind::format &&
                e.kind() != pidail::ErrorKind::out_of_memory) {
                failure(path.string(),
                        "rejected with kind " + kind + " (format or out_of_memory expected): " + e.what());
                return;
            }
            if (!reasons_.empty()) {
                const auto it = reasons_.find(name);
                if (it == reasons_.end()) {
                    failure(path.string(),
                            std::string("is not listed in the reasons file; rejected with: ") + e.what());
                } else if (it->second.kind != kind || !matches(e.what(), it->second.fragment)) {
                    failure(path.string(), "rejected as " + kind + " \"" + e.what() + "\"; expected " +
                                               it->second.kind + " containing \"" + it->second.fragment + "\"");
                }
            }
        } catch (const std::exception& e) {
            failure(path.string(), std::string("threw ") + typeid(e).name() + ": " + e.what());
        } catch (...) {
            failure(path.string(), "threw a non-standard exception");
        }
    }

    std::map<std::string, Reason> reasons_;
    std::set<std::string> seen_;
    int count_ = 0;
    int failures_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
    Replay replay;
    Expect expect = Expect::any;
    std::string prefix;
    bool any_path = false;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--expect=any") {
            expect = Expect::any;
        } else if (arg == "--expect=rejected") {
            expect = Expect::rejected;
        } else if (arg == "--expect=loaded") {
            expect = Expect::loaded;
        } else if (arg.rfind("--prefix=", 0) == 0) {
            prefix = arg.substr(9);
        } else if (arg.rfind("--reasons=", 0) == 0) {
            if (!replay.set_reasons(arg.substr(10))) return 2;
        } else if (arg.rfind("--", 0) == 0) {
            std::cerr << "unknown option '" << arg << "'\n";
            return 2;
        } else {
            replay.run_path(arg, expect, prefix);
            any_path = true;
        }
    }
    if (!any_path) {
        std::cerr << "usage: " << argv[0] << " [--expect=any|rejected|loaded] [--prefix=P] [--reasons=TSV] PATH...\n";
        return 2;
    }
    return replay.finish();
}
