#include "data/npz.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zip.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/file_status.hpp"
#include "core/huge_pages.hpp"
#include "data/npy.hpp"
#include "data/zip_fd_sink.hpp"

namespace pidail {
namespace {

// Deflate cannot expand data by more than about 1032:1, so a member whose
// declared size exceeds that ratio is lying (a zip bomb) and is rejected
// before anything is allocated for it.
constexpr uint64_t kMaxDeflateRatio = 1032;

// Fixed modification time (1980-01-01 00:00, the earliest a ZIP entry can
// hold) so the same dataset always gives the same bytes. It is set as MS-DOS
// date and time fields: libzip turns a time_t into them through localtime(),
// which would make the bytes depend on the time zone.
constexpr zip_uint16_t kMemberDosTime = 0;
constexpr zip_uint16_t kMemberDosDate = (0 << 9) | (1 << 5) | 1;  // years since 1980, month, day

struct ArchiveCloser {
    void operator()(zip_t* z) const { zip_discard(z); }
};
using Archive = std::unique_ptr<zip_t, ArchiveCloser>;

struct FileCloser {
    void operator()(zip_file_t* f) const { zip_fclose(f); }
};

// An open member being read. Stored members are read raw (ZIP_FL_COMPRESSED,
// which for them is the data itself) and their CRC-32 is checked here with
// zlib: libzip's own checking layer copies the data once more and made
// loading several times slower.
struct Member {
    std::unique_ptr<zip_file_t, FileCloser> file;
    std::string entry;
    bool check_crc_here = false;
    uint32_t expected_crc = 0;
    uLong crc = 0;
};

// ---- writing --------------------------------------------------------------

// One member being written: the .npy header we built plus a borrowed pointer
// to the column, streamed to libzip without copying the column.
struct MemberSource {
    std::string header;
    const uint8_t* data = nullptr;
    uint64_t data_bytes = 0;
    uint64_t offset = 0;
    zip_error_t error{};
};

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

struct PlannedMember {
    std::string name;
    NpyDType dtype;
    std::vector<uint64_t> shape;
    const void* data;
};

template <class T>
NpyDType dtype_of() {
    NpyDType dt;
    if constexpr (std::is_same_v<T, float>) {
        dt.kind = 'f';
    } else if constexpr (std::is_same_v<T, uint8_t>) {
        dt.kind = 'b';
    } else {
        dt.kind = 'i';
    }
    dt.size = sizeof(T);
    return dt;
}

template <class T>
PlannedMember column(const char* name, const std::vector<T>& v, std::vector<uint64_t> shape) {
    return PlannedMember{name, dtype_of<T>(), std::move(shape), v.data()};
}

// Closes a file descriptor when the scope ends, whatever happens.
struct FdCloser {
    int fd;
    ~FdCloser() {
        if (fd >= 0) ::close(fd);
    }
};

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

// ---- reading --------------------------------------------------------------

class NpzReader {
public:
    NpzReader(Archive archive, std::string source, const LoadOptions& options)
        : za_(std::move(archive)), source_(std::move(source)), options_(options) {}

    bool has(const std::string& key) const { return zip_name_locate(za_.get(), (key + ".npy").c_str(), 0) >= 0; }

    // Opens a member, checks its declared sizes against the archive and
    // returns its parsed header; the member is left positioned at the data.
    NpyHeader open(const std::string& key, Member* member) const {
        const std::string entry = key + ".npy";
        member->entry = entry;
        const zip_int64_t index = zip_name_locate(za_.get(), entry.c_str(), 0);
        if (index < 0) fail(ErrorKind::format, "'", source_, "' has no member '", entry, "'");
        zip_stat_t st;
        zip_stat_init(&st);
        if (zip_stat_index(za_.get(), static_cast<zip_uint64_t>(index), 0, &st) != 0) {
            fail(ErrorKind::format, "'", source_, "': cannot read the entry of '", entry,
                 "': ", zip_strerror(za_.get()));
        }
        if ((st.valid & ZIP_STAT_ENCRYPTION_METHOD) && st.encryption_method != ZIP_EM_NONE) {
            fail(ErrorKind::format, "'", source_, "': member '", entry, "' is encrypted");
        }
        if (!(st.valid & ZIP_STAT_SIZE) || !(st.valid & ZIP_STAT_COMP_SIZE) || !(st.valid & ZIP_STAT_COMP_METHOD)) {
            fail(ErrorKind::format, "'", source_, "': member '", entry, "' has no size information");
        }
        if (st.comp_method == ZIP_CM_STORE) {
            if (st.size != st.comp_size) {
                fail(ErrorKind::format, "'", source_, "': stored member '", entry, "' claims ", st.size,
                     " bytes but occupies ", st.comp_size);
            }
        } else if (st.comp_method == ZIP_CM_DEFLATE) {
            if (st.size / kMaxDeflateRatio > st.comp_size + 1) {
                fail(ErrorKind::format, "'", source_, "': member '", entry, "' claims ", st.size, " bytes from ",
                     st.comp_size, " compressed, beyond what deflate can produce");
            }
        } else {
            fail(ErrorKind::format, "'", source_, "': member '", entry, "' uses compression method ", st.comp_method,
                 "; only stored and deflated members are read");
        }
        zip_flags_t open_flags = 0;
        if (st.comp_method == ZIP_CM_STORE && (st.valid & ZIP_STAT_CRC)) {
            open_flags = ZIP_FL_COMPRESSED;
            member->check_crc_here = true;
            member->expected_crc = st.crc;
            member->crc = crc32_z(0, nullptr, 0);
        }
        member->file.reset(zip_fopen_index(za_.get(), static_cast<zip_uint64_t>(index), open_flags));
        if (!member->file) {
            fail(ErrorKind::format, "'", source_, "': cannot open member '", entry, "': ", zip_strerror(za_.get()));
        }
        uint8_t buffer[kNpyPreambleBytes + kMaxNpyHeaderText];
        const uint64_t first = std::min<uint64_t>(kNpyPreambleBytes, st.size);
        read_exact(*member, buffer, first);
        const size_t total = npy_header_total_bytes(buffer, first, entry);
        if (total > st.size) fail(ErrorKind::format, "'", source_, "': member '", entry, "' is truncated");
        // A version 1.0 header with 0 or 1 bytes of text ends inside the bytes
        // already read (and total - first would wrap around).
        if (total < first) {
            fail(ErrorKind::format, "'", source_, "': member '", entry,
                 "' has a .npy header too short to describe an array");
        }
        read_exact(*member, buffer + first, total - first);
        NpyHeader header = parse_npy_header(buffer, total, entry);
        if (header.data_bytes != st.size - total) {
            fail(ErrorKind::format, "'", source_, "': member '", entry, "' holds ", st.size - total,
                 " bytes of data but its header describes ", header.data_bytes);
        }
        return header;
    }

    NpyHeader header_of(const std::string& key) const {
        Member m;
        return open(key, &m);
    }

    // Reads a whole member into `out` as `target`, in C order.
    template <class T>
    void read(const std::string& key, NpyTarget target, std::vector<T>* out) const {
        Member m;
        const NpyHeader h = open(key, &m);
        if (!npy_dtype_converts_to(h.dtype, target)) {
            fail(ErrorKind::format, "'", source_, "': '", key, "' has dtype '", h.dtype.descr(),
                 "', which cannot hold ", target == NpyTarget::flag ? "flags" : "integers");
        }
        resize_with_huge_pages(*out, h.element_count);
        if (npy_dtype_is_native(h.dtype, target)) {
            read_exact(m, out->data(), h.data_bytes);
        } else {
            // Convert in bounded chunks so a wide dtype never needs a second
            // copy of the whole column.
            constexpr uint64_t kChunk = 1 << 16;
            std::vector<uint8_t> raw(kChunk * static_cast<uint64_t>(h.dtype.size));
            for (uint64_t done = 0; done < h.element_count;) {
                const uint64_t n = std::min(kChunk, h.element_count - done);
                read_exact(m, raw.data(), n * static_cast<uint64_t>(h.dtype.size));
                convert_npy_elements(raw.data(), n, h.dtype, target, out->data() + done, done, key);
                done += n;
            }
        }
        expect_end(m);
        if (h.fortran_order && h.shape.size() == 2 && h.shape[0] > 1 && h.shape[1] > 1) {
            std::vector<T> c_order;
            resize_with_huge_pages(c_order, out->size());
            const uint64_t rows = h.shape[0], cols = h.shape[1];
            for (uint64_t c = 0; c < cols; ++c) {
                for (uint64_t r = 0; r < rows; ++r) c_order[r * cols + c] = (*out)[c * rows + r];
            }
            out->swap(c_order);
        } else if (h.fortran_order && h.shape.size() > 2) {
            fail(ErrorKind::format, "'", source_, "': '", key, "' is a Fortran-order array of ", h.shape.size(),
                 " dimensions; only 1 and 2 are read");
        }
    }

    int64_t scalar(const std::string& key) const {
        const NpyHeader h = header_of(key);
        if (!h.shape.empty()) {
            fail(ErrorKind::format, "'", source_, "': '", key, "' must be a scalar (shape ()), not ",
                 describe_shape(h.shape));
        }
        std::vector<int64_t> v;
        read(key, NpyTarget::int64, &v);
        return v.at(0);
    }

    const std::string& source() const { return source_; }
    const LoadOptions& options() const { return options_; }

private:
    void read_exact(Member& m, void* dst, uint64_t n) const {
        auto* p = static_cast<uint8_t*>(dst);
        while (n > 0) {
            const zip_int64_t got = zip_fread(m.file.get(), p, n);
            if (got <= 0) {
                fail(ErrorKind::format, "'", source_, "': member '", m.entry, "' is truncated or corrupt",
                     got < 0 ? std::string(": ") + zip_file_strerror(m.file.get()) : std::string());
            }
            if (m.check_crc_here) m.crc = crc32_z(m.crc, p, static_cast<z_size_t>(got));
            p += got;
            n -= static_cast<uint64_t>(got);
        }
    }

    // Reads once more at the end of a member's data, which must find nothing,
    // and checks the member's CRC-32: libzip compares it only when a read
    // reaches the end, so without this a corrupted member would load.
    void expect_end(Member& m) const {
        uint8_t extra = 0;
        const zip_int64_t got = zip_fread(m.file.get(), &extra, 1);
        if (got < 0) {
            fail(ErrorKind::format, "'", source_, "': member '", m.entry,
                 "' is corrupt: ", zip_file_strerror(m.file.get()));
        }
        if (got > 0) {
            fail(ErrorKind::format, "'", source_, "': member '", m.entry,
                 "' holds more bytes than its size in the archive");
        }
        if (m.check_crc_here && m.crc != m.expected_crc) {
            fail(ErrorKind::format, "'", source_, "': member '", m.entry, "' is corrupt: CRC error");
        }
    }

    Archive za_;
    std::string source_;
    LoadOptions options_;
};

void expect_shape(const NpzReader& r, const std::string& key, const NpyHeader& h, const std::vector<uint64_t>& want) {
    if (h.shape != want) {
        fail(ErrorKind::format, "'", r.source(), "': '", key, "' has shape ", describe_shape(h.shape), "; expected ",
             describe_shape(want));
    }
}

Dataset read_dataset(const NpzReader& r) {
    const int64_t version = r.scalar("format_version");
    if (version != kNpzFormatVersion) {
        fail(ErrorKind::format, "'", r.source(), "': format_version is ", version, "; this pidail reads version ",
             kNpzFormatVersion);
    }
    const int64_t action_count = r.scalar("action_count");
    if (action_count < 0 || action_count > kMaxDatasetDim) {
        fail(ErrorKind::format, "'", r.source(), "': action_count is ", action_count,
             "; it must be 0 (continuous actions) or a number of discrete actions up to ", kMaxDatasetDim);
    }

    const NpyHeader obs = r.header_of("obs");
    if (obs.shape.size() != 2) {
        fail(ErrorKind::format, "'", r.source(), "': 'obs' has shape ", describe_shape(obs.shape),
             "; expected (transitions, obs_dim)");
    }
    const uint64_t n = obs.shape[0];
    DatasetShape shape;
    if (obs.shape[1] < 1 || obs.shape[1] > static_cast<uint64_t>(kMaxDatasetDim)) {
        fail(ErrorKind::format, "'", r.source(), "': 'obs' has ", obs.shape[1], " columns; obs_dim must lie in [1, ",
             kMaxDatasetDim, "]");
    }
    shape.obs_dim = static_cast<int32_t>(obs.shape[1]);
    const NpyHeader actions = r.header_of("actions");
    if (action_count > 0) {
        shape.kind = ActionKind::discrete;
        shape.action_dim = 1;
        shape.action_count = static_cast<int32_t>(action_count);
        expect_shape(r, "actions", actions, {n});
    } else {
        shape.kind = ActionKind::continuous;
        shape.action_count = 0;
        if (actions.shape.size() != 2 || actions.shape[0] != n || actions.shape[1] < 1 ||
            actions.shape[1] > static_cast<uint64_t>(kMaxDatasetDim)) {
            fail(ErrorKind::format, "'", r.source(), "': 'actions' has shape ", describe_shape(actions.shape),
                 "; continuous actions (action_count 0) need (", n, ", action_dim)");
        }
        shape.action_dim = static_cast<int32_t>(actions.shape[1]);
    }
    expect_shape(r, "next_obs", r.header_of("next_obs"), obs.shape);
    for (const char* key : {"rewards", "terminated", "truncated", "episode", "step"}) {
        expect_shape(r, key, r.header_of(key), {n});
    }
    const bool has_demonstrator = r.has("demonstrator");
    const bool has_deviated = r.has("deviated");
    if (has_demonstrator) expect_shape(r, "demonstrator", r.header_of("demonstrator"), {n});
    if (has_deviated) expect_shape(r, "deviated", r.header_of("deviated"), {n});

    check_memory_plan(r.options(), shape, n, r.source().c_str());

    DatasetColumns c;
    r.read("obs", NpyTarget::float32, &c.obs);
    r.read("next_obs", NpyTarget::float32, &c.next_obs);
    if (shape.kind == ActionKind::discrete) {
        r.read("actions", NpyTarget::int32, &c.discrete_actions);
    } else {
        r.read("actions", NpyTarget::float32, &c.continuous_actions);
    }
    r.read("rewards", NpyTarget::float32, &c.rewards);
    r.read("terminated", NpyTarget::flag, &c.terminated);
    r.read("truncated", NpyTarget::flag, &c.truncated);
    r.read("episode", NpyTarget::int64, &c.episode);
    r.read("step", NpyTarget::int64, &c.step);
    if (has_demonstrator) {
        r.read("demonstrator", NpyTarget::int32, &c.demonstrator);
    } else {
        c.demonstrator.assign(n, 0);
    }
    if (has_deviated) r.read("deviated", NpyTarget::flag, &c.deviated);
    return Dataset(shape, std::move(c), has_deviated, ErrorKind::format);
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

}  // namespace

void save_npz(const Dataset& ds, const std::string& path) {
    const auto& c = ds.columns();
    const DatasetShape& s = ds.shape();
    const uint64_t n = static_cast<uint64_t>(ds.size());
    const uint64_t d = static_cast<uint64_t>(s.obs_dim);
    const int32_t version = kNpzFormatVersion;
    const int32_t action_count = s.kind == ActionKind::discrete ? s.action_count : 0;

    std::vector<PlannedMember> plan;
    plan.push_back(PlannedMember{"format_version", dtype_of<int32_t>(), {}, &version});
    plan.push_back(PlannedMember{"action_count", dtype_of<int32_t>(), {}, &action_count});
    plan.push_back(column("obs", c.obs, {n, d}));
    plan.push_back(column("next_obs", c.next_obs, {n, d}));
    if (s.kind == ActionKind::discrete) {
        plan.push_back(column("actions", c.discrete_actions, {n}));
    } else {
        plan.push_back(column("actions", c.continuous_actions, {n, static_cast<uint64_t>(s.action_dim)}));
    }
    plan.push_back(column("rewards", c.rewards, {n}));
    plan.push_back(column("terminated", c.terminated, {n}));
    plan.push_back(column("truncated", c.truncated, {n}));
    plan.push_back(column("episode", c.episode, {n}));
    plan.push_back(column("step", c.step, {n}));
    plan.push_back(column("demonstrator", c.demonstrator, {n}));
    if (ds.has_deviated()) plan.push_back(column("deviated", c.deviated, {n}));

    replace_file_atomically(path, [&](const std::string& tmp) { write_archive(tmp, plan); });
}

Dataset load_npz(const std::string& path, const LoadOptions& options) {
    // libzip reports a path through a regular file (ENOTDIR) as a read
    // error; check first so every loader names a missing file the same way.
    if (existing_path_kind(path) == PathKind::directory) {
        fail(ErrorKind::format, "'", path, "' is a folder, not an .npz file");
    }
    int code = 0;
    Archive za(zip_open(path.c_str(), ZIP_RDONLY | ZIP_CHECKCONS, &code));
    if (!za) fail_open(path, code);
    return read_dataset(NpzReader(std::move(za), path, options));
}

Dataset load_npz_from_memory(const void* data, size_t size, const LoadOptions& options) {
    zip_error_t error;
    zip_error_init(&error);
    zip_source_t* src = zip_source_buffer_create(data, size, 0, &error);
    if (src == nullptr) {
        zip_error_fini(&error);
        throw std::bad_alloc();
    }
    Archive za(zip_open_from_source(src, ZIP_RDONLY | ZIP_CHECKCONS, &error));
    if (!za) {
        const int code = zip_error_code_zip(&error);
        zip_error_fini(&error);
        zip_source_free(src);
        fail_open("<memory>", code);
    }
    zip_error_fini(&error);
    return read_dataset(NpzReader(std::move(za), "<memory>", options));
}

}  // namespace pidail
