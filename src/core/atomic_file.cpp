#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.hpp"
#include "core/file_status.hpp"

namespace pidail {
namespace {

// Creates an empty temporary file beside `path` with O_EXCL (never reusing a
// name another writer holds) and returns its name and the permission bits
// the new file should end up with.
std::string create_temporary(const std::string& path, mode_t* mode_out) {
    static std::atomic<unsigned> counter{0};
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::string tmp = path + ".tmp-" + std::to_string(getpid()) + "-" + std::to_string(counter.fetch_add(1));
        const int fd = open(tmp.c_str(), O_CREAT | O_EXCL | O_WRONLY | O_CLOEXEC, 0666);
        if (fd < 0 && errno == EEXIST) continue;
        if (fd < 0) {
            fail(ErrorKind::io, "cannot create a temporary file beside '", path, "': ", std::strerror(errno));
        }
        struct stat info {};
        struct stat existing {};
        // Keep the permissions of the file being replaced; a new file gets
        // what open() gave the temporary file (0666 minus the umask).
        if (stat(path.c_str(), &existing) == 0) {
            *mode_out = existing.st_mode & 07777;
        } else if (fstat(fd, &info) == 0) {
            *mode_out = info.st_mode & 07777;
        } else {
            *mode_out = 0644;
        }
        close(fd);
        return tmp;
    }
    fail(ErrorKind::io, "cannot create a temporary file beside '", path, "': 100 candidate names are taken");
}

void flush_to_disk(const std::string& file) {
    const int fd = open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail(ErrorKind::io, "cannot reopen '", file, "' to flush it: ", std::strerror(errno));
    const int rc = fsync(fd);
    const int saved = errno;
    close(fd);
    if (rc != 0) fail(ErrorKind::io, "cannot flush '", file, "' to disk: ", std::strerror(saved));
}

}  // namespace

void replace_file_atomically(const std::string& path, const std::function<void(const std::string& tmp_path)>& write) {
    if (is_directory(path)) {
        fail(ErrorKind::invalid_argument, "path '", path, "' is a directory, not a file");
    }
    mode_t mode = 0644;
    const std::string tmp = create_temporary(path, &mode);
    try {
        write(tmp);
        if (chmod(tmp.c_str(), mode) != 0) {
            fail(ErrorKind::io, "cannot set the permissions of '", tmp, "': ", std::strerror(errno));
        }
        flush_to_disk(tmp);
        if (std::rename(tmp.c_str(), path.c_str()) != 0) {
            fail(ErrorKind::io, "cannot rename '", tmp, "' to '", path, "': ", std::strerror(errno));
        }
    } catch (...) {
        std::remove(tmp.c_str());
        throw;
    }
    // The rename is done; flushing the directory makes it survive a power
    // cut. If that fails the new file is still in place, so it is not an error.
    const int dir = open(parent_directory(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        fsync(dir);
        close(dir);
    }
}

}  // namespace pidail
