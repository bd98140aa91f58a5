// What a path names before a loader opens it, with the errors every loader
// reports the same way: a path that does not lead to anything (missing, or
// through a regular file) is not_found; any other refusal is io. The plain
// questions (exists? a folder? in which folder?) never throw, for callers
// that decide between candidates rather than report.
#pragma once

#include <string>

namespace pidail {

enum class PathKind { file, directory };

// Throws Error(not_found) or Error(io) naming the path and the system's reason.
PathKind existing_path_kind(const std::string& path);

// Whether `path` names anything the caller may stat (false on any error).
bool path_exists(const std::string& path);

// Whether `path` names a folder (false on any error).
bool is_directory(const std::string& path);

// The folder part of `path`: "." without a slash, "/" for a path directly
// under the root. Purely textual; the file system is not asked.
std::string parent_directory(const std::string& path);

}  // namespace pidail
