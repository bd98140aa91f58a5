// What a path names before a loader opens it, with the errors every loader
// reports the same way: a path that does not lead to anything (missing, or
// through a regular file) is not_found; any other refusal is io.
#pragma once

#include <string>

namespace pidail {

enum class PathKind { file, directory };

// Throws Error(not_found) or Error(io) naming the path and the system's reason.
PathKind existing_path_kind(const std::string& path);

}  // namespace pidail
