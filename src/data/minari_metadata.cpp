#include "data/minari_metadata.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>

#include "core/bounded_json.hpp"
#include "core/error.hpp"
#include "data/python_json.hpp"

namespace pidail {
namespace {

using nlohmann::json;

// Real metadata files are a few kilobytes (a Box over an image adds its
// limits, still far below this); anything larger is not a metadata file.
constexpr long kMaxMetadataBytes = 64L << 20;

// Returns false when the file does not exist.
bool read_text(const std::string& path, std::string* text) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) {
        if (errno == ENOENT || errno == ENOTDIR) return false;
        fail(ErrorKind::io, "cannot read '", path, "': ", std::strerror(errno));
    }
    struct Closer {
        std::FILE* f;
        ~Closer() { std::fclose(f); }
    } closer{f};
    if (std::fseek(f, 0, SEEK_END) != 0) fail(ErrorKind::io, "cannot read '", path, "': ", std::strerror(errno));
    const long size = std::ftell(f);
    if (size < 0) fail(ErrorKind::io, "cannot read '", path, "': ", std::strerror(errno));
    if (size > kMaxMetadataBytes) {
        fail(ErrorKind::format, "'", path, "' is ", size, " bytes; a Minari metadata.json is at most ",
             kMaxMetadataBytes, " bytes");
    }
    std::rewind(f);
    text->resize(static_cast<size_t>(size));
    if (size > 0 && std::fread(&(*text)[0], 1, text->size(), f) != text->size()) {
        fail(ErrorKind::io, "cannot read '", path, "': short read");
    }
    return true;
}

// Real metadata nests a few levels (a Box over images: a list per axis).
constexpr int kMaxMetadataDepth = 256;

json parse(const std::string& text, const std::string& path, const char* what) {
    return parse_bounded_json(python_json_to_rfc8259(text), path,
                              JsonLimits{kMaxMetadataDepth, ErrorKind::format, what});
}

int64_t integer_field(const json& space, const char* key, const std::string& path, const char* space_key) {
    const json& v = space.at(key);
    if (!v.is_number_integer() ||
        (v.is_number_unsigned() && v.get<uint64_t>() > uint64_t{std::numeric_limits<int64_t>::max()})) {
        fail(ErrorKind::format, "'", path, "': ", space_key, ".", key, " is ", describe_json(v),
             "; expected an integer");
    }
    return v.get<int64_t>();
}

MinariSpace parse_space(const json& root, const char* key, const std::string& path) {
    MinariSpace space;
    const auto it = root.find(key);
    if (it == root.end() || it->is_null()) return space;
    // Minari stores each space as a JSON string inside the JSON; accept an
    // object too, as a hand-written file might hold one.
    const json value = it->is_string() ? parse(it->get<std::string>(), path, key) : *it;
    if (!value.is_object()) {
        fail(ErrorKind::format, "'", path, "': ", key, " is ", describe_json(*it), "; expected a space description");
    }
    const auto type = value.find("type");
    if (type == value.end() || !type->is_string()) {
        fail(ErrorKind::format, "'", path, "': ", key, " has no \"type\" string");
    }
    space.absent = false;
    space.type = type->get<std::string>();
    if (space.type == "Discrete") {
        if (!value.contains("n")) fail(ErrorKind::format, "'", path, "': ", key, " is Discrete but has no \"n\"");
        space.n = integer_field(value, "n", path, key);
        space.start = value.contains("start") ? integer_field(value, "start", path, key) : 0;
        if (space.n < 1) fail(ErrorKind::format, "'", path, "': ", key, ".n is ", space.n, "; it must be >= 1");
    } else if (space.type == "Box" && value.contains("shape")) {
        const json& shape = value.at("shape");
        if (!shape.is_array()) {
            fail(ErrorKind::format, "'", path, "': ", key, ".shape is ", describe_json(shape), "; expected a list");
        }
        for (const json& d : shape) {
            if (!d.is_number_unsigned()) {
                fail(ErrorKind::format, "'", path, "': ", key, ".shape is ", describe_json(shape),
                     "; expected non-negative integers");
            }
            space.shape.push_back(static_cast<int64_t>(std::min<uint64_t>(d.get<uint64_t>(), uint64_t{1} << 62)));
        }
    }
    return space;
}

}  // namespace

MinariMetadata read_minari_metadata(const std::string& path) {
    std::string text;
    if (!read_text(path, &text)) {
        MinariMetadata absent;
        absent.path = path;
        return absent;
    }
    return parse_minari_metadata(text, path);
}

MinariMetadata parse_minari_metadata(const std::string& text, const std::string& path) {
    MinariMetadata meta;
    meta.path = path;
    meta.present = true;
    const json root = parse(text, path, "the file");
    if (!root.is_object()) fail(ErrorKind::format, "'", path, "' holds ", root.type_name(), ", not a JSON object");
    const auto format = root.find("data_format");
    if (format != root.end() && format->is_string()) meta.data_format = format->get<std::string>();
    meta.observation_space = parse_space(root, "observation_space", path);
    meta.action_space = parse_space(root, "action_space", path);
    return meta;
}

}  // namespace pidail
