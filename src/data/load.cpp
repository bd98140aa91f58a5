#include "data/load.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.hpp"
#include "core/file_status.hpp"
#include "data/hdf5_import.hpp"
#include "data/npz.hpp"

namespace pidail {

FileFormat detect_format(const std::string& path) {
    if (existing_path_kind(path) == PathKind::directory) return FileFormat::minari;
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) fail(ErrorKind::io, "cannot read '", path, "': ", std::strerror(errno));
    unsigned char magic[4] = {0, 0, 0, 0};
    const size_t got = std::fread(magic, 1, sizeof magic, f);
    std::fclose(f);
    // Local file header, or the end-of-central-directory record of an empty archive.
    if (got == 4 && magic[0] == 'P' && magic[1] == 'K' &&
        ((magic[2] == 3 && magic[3] == 4) || (magic[2] == 5 && magic[3] == 6))) {
        return FileFormat::npz;
    }
    if (is_hdf5_file(path)) return hdf5_has_minari_layout(path) ? FileFormat::minari : FileFormat::d4rl;
    fail(ErrorKind::format, "'", path, "' is neither an .npz archive nor an HDF5 file");
}

Dataset load_dataset(const std::string& path, const LoadOptions& options) {
    const FileFormat format = options.format == FileFormat::automatic ? detect_format(path) : options.format;
    switch (format) {
        case FileFormat::npz: return load_npz(path, options);
        case FileFormat::minari: return load_minari(path, options);
        case FileFormat::d4rl: return load_d4rl(path, options);
        case FileFormat::automatic: break;
    }
    fail(ErrorKind::internal, "unresolved file format for '", path, "'");
}

}  // namespace pidail
