// Replacing a file so that readers see either the old contents or the new,
// never a mixture, and a failure leaves the old file as it was.
#pragma once

#include <functional>
#include <string>

namespace pidail {

// Calls `write(tmp_path)` to produce the new contents in a fresh temporary
// file beside `path` (same directory, so the final rename cannot cross file
// systems), flushes it to disk, renames it over `path` and flushes the
// directory. If `write` throws or any step fails, the temporary file is
// removed, `path` is untouched and the error propagates (io errors name the
// path and the system's reason). The new file gets the permissions a newly
// created file would get (0666 minus the umask), or those of the file it
// replaces.
void replace_file_atomically(const std::string& path, const std::function<void(const std::string& tmp_path)>& write);

}  // namespace pidail
