#include "data/zip_fd_sink.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "core/error.hpp"

namespace pidail {
namespace {

constexpr size_t kBufferBytes = size_t{1} << 20;

struct FdSink {
    int fd = -1;
    std::vector<uint8_t> buffer;  // bytes not yet written, belonging at the current offset
    zip_error_t error{};

    // Writes all of [p, p+len) to the fd; false (with error set) when refused.
    bool write_through(const uint8_t* p, size_t len) {
        while (len > 0) {
            const ssize_t n = ::write(fd, p, len);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                zip_error_set(&error, ZIP_ER_WRITE, n < 0 ? errno : ENOSPC);
                return false;
            }
            p += n;
            len -= static_cast<size_t>(n);
        }
        return true;
    }

    bool flush() {
        if (!write_through(buffer.data(), buffer.size())) return false;
        buffer.clear();
        return true;
    }

    // The buffer's capacity is reserved up front (BEGIN_WRITE), so appending
    // never allocates and nothing here can throw into libzip's C frames.
    zip_int64_t write(const void* data, zip_uint64_t len) {
        const auto* p = static_cast<const uint8_t*>(data);
        if (buffer.size() + len > buffer.capacity() && !flush()) return -1;
        if (len > buffer.capacity()) {
            if (!write_through(p, static_cast<size_t>(len))) return -1;
        } else {
            buffer.insert(buffer.end(), p, p + len);
        }
        return static_cast<zip_int64_t>(len);
    }

    // libzip seeks back to fill in local headers once a member's size and
    // CRC are known, so positioning flushes first and then moves the fd.
    zip_int64_t seek(zip_int64_t offset, int whence) {
        if (!flush()) return -1;
        if (lseek(fd, offset, whence) < 0) {
            zip_error_set(&error, ZIP_ER_SEEK, errno);
            return -1;
        }
        return 0;
    }

    zip_int64_t tell() {
        const off_t at = lseek(fd, 0, SEEK_CUR);
        if (at < 0) {
            zip_error_set(&error, ZIP_ER_TELL, errno);
            return -1;
        }
        return static_cast<zip_int64_t>(at) + static_cast<zip_int64_t>(buffer.size());
    }
};

zip_int64_t sink_callback(void* user, void* data, zip_uint64_t len, zip_source_cmd_t cmd) {
    auto* sink = static_cast<FdSink*>(user);
    switch (cmd) {
        // The archive starts empty: reading it yields nothing.
        case ZIP_SOURCE_OPEN:
        case ZIP_SOURCE_CLOSE:
        case ZIP_SOURCE_READ:
        case ZIP_SOURCE_SEEK:
        case ZIP_SOURCE_TELL: return 0;
        case ZIP_SOURCE_STAT: {
            auto* st = static_cast<zip_stat_t*>(data);
            zip_stat_init(st);
            st->size = 0;
            st->valid |= ZIP_STAT_SIZE;
            return sizeof(*st);
        }
        case ZIP_SOURCE_BEGIN_WRITE:
            sink->buffer.clear();
            if (ftruncate(sink->fd, 0) != 0 || lseek(sink->fd, 0, SEEK_SET) != 0) {
                zip_error_set(&sink->error, ZIP_ER_WRITE, errno);
                return -1;
            }
            return 0;
        case ZIP_SOURCE_WRITE: return sink->write(data, len);
        case ZIP_SOURCE_SEEK_WRITE: {
            auto* args = ZIP_SOURCE_GET_ARGS(zip_source_args_seek_t, data, len, &sink->error);
            if (args == nullptr) return -1;
            return sink->seek(static_cast<zip_int64_t>(args->offset), args->whence);
        }
        case ZIP_SOURCE_TELL_WRITE: return sink->tell();
        case ZIP_SOURCE_COMMIT_WRITE: return sink->flush() ? 0 : -1;
        case ZIP_SOURCE_ROLLBACK_WRITE: sink->buffer.clear(); return 0;
        // libzip asks to remove the output when the archive has no members;
        // the file belongs to replace_file_atomically, which keeps or removes
        // it, so there is nothing to do here.
        case ZIP_SOURCE_REMOVE: return 0;
        case ZIP_SOURCE_ERROR: return zip_error_to_data(&sink->error, data, len);
        case ZIP_SOURCE_FREE:
            zip_error_fini(&sink->error);
            delete sink;
            return 0;
        case ZIP_SOURCE_SUPPORTS:
            return zip_source_make_command_bitmap(ZIP_SOURCE_OPEN, ZIP_SOURCE_READ, ZIP_SOURCE_CLOSE, ZIP_SOURCE_STAT,
                                                  ZIP_SOURCE_ERROR, ZIP_SOURCE_FREE, ZIP_SOURCE_SEEK, ZIP_SOURCE_TELL,
                                                  ZIP_SOURCE_SUPPORTS, ZIP_SOURCE_BEGIN_WRITE, ZIP_SOURCE_WRITE,
                                                  ZIP_SOURCE_SEEK_WRITE, ZIP_SOURCE_TELL_WRITE, ZIP_SOURCE_COMMIT_WRITE,
                                                  ZIP_SOURCE_ROLLBACK_WRITE, ZIP_SOURCE_REMOVE, -1);
        default: zip_error_set(&sink->error, ZIP_ER_OPNOTSUPP, 0); return -1;
    }
}

}  // namespace

zip_t* open_zip_writing_to_fd(int fd, const std::string& name) {
    auto* sink = new FdSink;
    sink->fd = fd;
    try {
        sink->buffer.reserve(kBufferBytes);
    } catch (...) {
        delete sink;
        throw;
    }
    zip_error_init(&sink->error);
    zip_error_t error;
    zip_error_init(&error);
    zip_source_t* src = zip_source_function_create(sink_callback, sink, &error);
    if (src == nullptr) {
        zip_error_fini(&sink->error);
        delete sink;
        const std::string why = zip_error_strerror(&error);
        zip_error_fini(&error);
        fail(ErrorKind::io, "cannot start writing '", name, "': ", why);
    }
    zip_t* za = zip_open_from_source(src, ZIP_CREATE | ZIP_TRUNCATE, &error);
    if (za == nullptr) {
        zip_source_free(src);  // frees the sink through ZIP_SOURCE_FREE
        const std::string why = zip_error_strerror(&error);
        zip_error_fini(&error);
        fail(ErrorKind::io, "cannot start writing '", name, "': ", why);
    }
    zip_error_fini(&error);
    return za;
}

}  // namespace pidail
