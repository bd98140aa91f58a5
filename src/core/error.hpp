// The library's one exception type. C++ code throws pidail::Error; the C API
// layer (src/capi/) catches it and turns its kind into a status code. Nothing
// in src/ outside capi knows about C status codes.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace pidail {

enum class ErrorKind {
    invalid_argument,  // NULL, out of range, NaN or Inf
    bad_def,           // options struct not initialised or of unknown size
    out_of_memory,     // allocation failed or would exceed a memory limit
    shape,             // dimension mismatch, buffer too small
    state,             // wrong call order, poisoned object
    io,                // the operating system refused a read or write
    format,            // malformed file contents
    not_found,         // unknown id, key or file
    unsupported,       // valid request this object cannot serve
    cancelled,         // a progress callback asked to stop
    numeric,           // divergence, NaN loss
    internal,          // a bug in pidail
    host,              // a host's callback failed without saying how (PIDAIL_ERROR or a foreign code)
};

class Error : public std::runtime_error {
public:
    Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
    ErrorKind kind() const noexcept { return kind_; }

private:
    ErrorKind kind_;
};

// Concatenates its arguments with operator<< into a message. Floating-point
// values keep enough digits to tell the bad value apart from a good one.
template <class... Parts>
std::string message(Parts&&... parts) {
    std::ostringstream out;
    out.precision(9);
    (out << ... << std::forward<Parts>(parts));
    return out.str();
}

template <class... Parts>
[[noreturn]] void fail(ErrorKind kind, Parts&&... parts) {
    throw Error(kind, message(std::forward<Parts>(parts)...));
}

}  // namespace pidail
