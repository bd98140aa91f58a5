#include "data/npz_archive.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/file_status.hpp"
#include "data/zip_fd_sink.hpp"

namespace pidail {

namespace {

zip_int64_t member_callback(void* user, void* out, zip_uint64_t len, zip_source_cmd_t cmd) {
    auto* m = static_cast<MemberSource*>(user);
    switch (cmd) {
        case ZIP_SOURCE_OPEN: m->offset = 0; return 0;
        case ZIP_SOURCE_READ: {
            const uint64_t total = m->header.size() + m->data_bytes;
            uint64_t n = 0;
            auto* dst = static_cast<uint8_t*>(out);
            while (n < len && m->offset < total) {
                if (m->offset < m->header.size()) {
                    const uint64_t k = std::min<uint64_t>(len - n, m->header.size() - m->offset);
                    std::memcpy(dst + n, m->header.data() + m->offset,
                                k);  // NOLINT(bugprone-not-null-terminated-result): bytes, not a C string
                    n += k;
                    m->offset += k;
                } else {
                    const uint64_t at = m->offset - m->header.size();
                    const uint64_t k = std::min<uint64_t>(len - n, m->data_bytes - at);
                    std::memcpy(dst + n, m->data + at, k);
                    n += k;
                    m->offset += k;
                }
            }
            return static_cast<zip_int64_t>(n);
        }
        case ZIP_SOURCE_CLOSE: return 0;
        case ZIP_SOURCE_STAT: {
            auto* st = static_cast<zip_stat_t*>(out);
            zip_stat_init(st);
            st->size = m->header.size() + m->data_bytes;
            st->valid |= ZIP_STAT_SIZE;
            return sizeof(*st);
        }
        case ZIP_SOURCE_ERROR: return zip_error_to_data(&m->error, out, len);
        case ZIP_SOURCE_FREE: return 0;
        case ZIP_SOURCE_SUPPORTS:
            return zip_source_make_command_bitmap(ZIP_SOURCE_OPEN, ZIP_SOURCE_READ, ZIP_SOURCE_CLOSE, ZIP_SOURCE_STAT,
                                                  ZIP_SOURCE_ERROR, ZIP_SOURCE_FREE, -1);
        default: zip_error_set(&m->error, ZIP_ER_OPNOTSUPP, 0); return -1;
    }
}
// Closes a file descriptor when the scope ends, whatever happens.
struct FdCloser {
    int fd;
    ~FdCloser() {
        if (fd >= 0) ::close(fd);
    }
};
}  // namespace

void write_archive(const std::string& tmp, std::vector<PlannedMember>& plan) {
    // Declaration order is destruction order reversed: the archive goes
    // first, so libzip never calls back into a freed member source or
    // writes to a closed fd. Sources must outlive zip_close, which is when
    // libzip reads them.
    FdCloser out{::open(tmp.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC)};
    if (out.fd < 0) fail(ErrorKind::io, "cannot open '", tmp, "' for writing: ", std::strerror(errno));
    std::vector<std::unique_ptr<MemberSource>> sources;
    sources.reserve(plan.size());
    Archive za(open_zip_writing_to_fd(out.fd, tmp));
    for (const PlannedMember& m : plan) {
        auto src = std::make_unique<MemberSource>();
        zip_error_init(&src->error);
        src->header = make_npy_header(m.dtype, m.shape);
        uint64_t count = 1;
        for (const uint64_t d : m.shape) count *= d;
        src->data = static_cast<const uint8_t*>(m.data);
        src->data_bytes = count * static_cast<uint64_t>(m.dtype.size);
        zip_source_t* zs = zip_source_function(za.get(), member_callback, src.get());
        if (zs == nullptr) fail(ErrorKind::io, "cannot add '", m.name, "' to '", tmp, "': ", zip_strerror(za.get()));
        const std::string entry = m.name + ".npy";
        const zip_int64_t index = zip_file_add(za.get(), entry.c_str(), zs, ZIP_FL_ENC_UTF_8);
        if (index < 0) {
            zip_source_free(zs);
            fail(ErrorKind::io, "cannot add '", entry, "' to '", tmp, "': ", zip_strerror(za.get()));
        }
        // Stored, not deflated: np.savez does the same, and float columns
        // barely compress while loading stays a plain copy.
        if (zip_set_file_compression(za.get(), static_cast<zip_uint64_t>(index), ZIP_CM_STORE, 0) != 0) {
            fail(ErrorKind::io, "cannot store '", entry, "' in '", tmp, "': ", zip_strerror(za.get()));
        }
        if (zip_file_set_dostime(za.get(), static_cast<zip_uint64_t>(index), kMemberDosTime, kMemberDosDate, 0) != 0) {
            fail(ErrorKind::io, "cannot set the time of '", entry, "' in '", tmp, "': ", zip_strerror(za.get()));
        }
        sources.push_back(std::move(src));
    }
    if (zip_close(za.get()) != 0) {
        fail(ErrorKind::io, "cannot write '", tmp, "': ", zip_strerror(za.get()));
    }
    static_cast<void>(za.release());  // zip_close freed it
}
[[noreturn]] void fail_open(const std::string& path, int code) {
    zip_error_t e;
    zip_error_init_with_code(&e, code);
    const std::string why = zip_error_strerror(&e);
    zip_error_fini(&e);
    switch (code) {
        case ZIP_ER_NOENT: fail(ErrorKind::not_found, "no file '", path, "'");
        case ZIP_ER_OPEN:
        case ZIP_ER_READ:
        case ZIP_ER_SEEK: fail(ErrorKind::io, "cannot read '", path, "': ", why);
        case ZIP_ER_MEMORY: throw std::bad_alloc();
        default: fail(ErrorKind::format, "'", path, "' is not a readable .npz (zip) archive: ", why);
    }
}

Archive open_npz_buffer(const void* data, size_t size, const std::string& name) {
    zip_error_t error;
    zip_error_init(&error);
    zip_source_t* source = zip_source_buffer_create(data, size, 0, &error);
    if (source == nullptr) {
        zip_error_fini(&error);
        throw std::bad_alloc();
    }
    Archive za(zip_open_from_source(source, ZIP_RDONLY | ZIP_CHECKCONS, &error));
    if (!za) {
        const std::string why = zip_error_strerror(&error);
        zip_error_fini(&error);
        zip_source_free(source);
        fail(ErrorKind::format, name, " is not a readable .npz (zip) archive: ", why);
    }
    zip_error_fini(&error);
    return za;
}

Archive open_npz_archive(const std::string& path) {
    // libzip reports a path through a regular file (ENOTDIR) as a read
    // error; check first so every loader names a missing file the same way.
    if (existing_path_kind(path) == PathKind::directory) {
        fail(ErrorKind::format, "'", path, "' is a folder, not an .npz file");
    }
    int code = 0;
    Archive za(zip_open(path.c_str(), ZIP_RDONLY | ZIP_CHECKCONS, &code));
    if (!za) fail_open(path, code);
    return za;
}

}  // namespace pidail
