// The .npz container, for any set of named arrays: writing members as
// uncompressed .npy streams (the same bytes every time), and reading them
// back with every size checked before anything is allocated (members no
// larger than the archive says, deflate no larger than its maximum ratio,
// CRCs verified). The dataset layout (npz.cpp) and the policy files use it.
#pragma once

#include <zip.h>
#include <zlib.h>

#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.hpp"
#include "core/huge_pages.hpp"
#include "data/load_options.hpp"
#include "data/npy.hpp"

namespace pidail {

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

// One member being written: the .npy header we built plus a borrowed pointer
// to the column, streamed to libzip without copying the column.
struct MemberSource {
    std::string header;
    const uint8_t* data = nullptr;
    uint64_t data_bytes = 0;
    uint64_t offset = 0;
    zip_error_t error{};
};

struct PlannedMember {
    std::string name;
    NpyDType dtype;
    std::vector<uint64_t> shape;
    const void* data;
};

template <class T>
NpyDType dtype_of() {
    NpyDType dt;
    if constexpr (std::is_floating_point_v<T>) {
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

// Writes the members to `tmp` (a file replace_file_atomically made); the
// arrays are read from their pointers while the archive is written.
void write_archive(const std::string& tmp, std::vector<PlannedMember>& plan);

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
inline void expect_shape(const NpzReader& r, const std::string& key, const NpyHeader& h,
                         const std::vector<uint64_t>& want) {
    if (h.shape != want) {
        fail(ErrorKind::format, "'", r.source(), "': '", key, "' has shape ", describe_shape(h.shape), "; expected ",
             describe_shape(want));
    }
}

// Opens an .npz file for reading: Error(not_found) for a missing file,
// Error(format) for a folder or a file that is not a zip archive.
Archive open_npz_archive(const std::string& path);
// An archive held in memory (size bytes at data, borrowed while the archive
// lives), `name` naming it in messages: the built-in experts' policies.
Archive open_npz_buffer(const void* data, size_t size, const std::string& name);

// The error for a zip_open failure `code` on `path`.
[[noreturn]] void fail_open(const std::string& path, int code);

}  // namespace pidail
