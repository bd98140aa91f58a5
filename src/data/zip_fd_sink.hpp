// A libzip archive that writes straight into an open file descriptor through
// a 1 MiB buffer. libzip's own file writer goes through stdio with 4 KiB
// buffers (about 23,000 write calls for a 95 MB dataset) and then renames its
// own temporary file; saving through this sink makes a few hundred large
// writes into the temporary file replace_file_atomically already manages.
#pragma once

#include <zip.h>

#include <string>

namespace pidail {

// A new, empty archive whose zip_close() writes to `fd` (from offset 0; the
// file is truncated). `name` is the file's name for error messages. The fd
// stays owned by the caller and must outlive the archive. Throws Error(io)
// when libzip refuses.
zip_t* open_zip_writing_to_fd(int fd, const std::string& name);

}  // namespace pidail
