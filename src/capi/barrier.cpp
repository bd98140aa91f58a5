#include "capi/barrier.hpp"

namespace pidail::capi {

pidail_status status_of(ErrorKind kind) noexcept {
    switch (kind) {
        case ErrorKind::invalid_argument: return PIDAIL_EINVAL;
        case ErrorKind::bad_def: return PIDAIL_EDEF;
        case ErrorKind::out_of_memory: return PIDAIL_ENOMEM;
        case ErrorKind::shape: return PIDAIL_ESHAPE;
        case ErrorKind::state: return PIDAIL_ESTATE;
        case ErrorKind::io: return PIDAIL_EIO;
        case ErrorKind::format: return PIDAIL_EFORMAT;
        case ErrorKind::not_found: return PIDAIL_ENOTFOUND;
        case ErrorKind::unsupported: return PIDAIL_EUNSUPPORTED;
        case ErrorKind::cancelled: return PIDAIL_ECANCELLED;
        case ErrorKind::numeric: return PIDAIL_ENUMERIC;
        case ErrorKind::internal: return PIDAIL_EINTERNAL;
    }
    return PIDAIL_EINTERNAL;
}

pidail_status report(const char* function, pidail_status status, const char* message) noexcept {
    try {
        set_last_error(std::string(function) + ": " + message);
    } catch (...) {
        // Building the message itself ran out of memory: keep a constant one.
        set_last_error("out of memory");  // short enough to need no allocation
    }
    return status;
}

std::string require_path(const char* path, const char* name) {
    if (path == nullptr) fail(ErrorKind::invalid_argument, name, " is NULL");
    if (*path == '\0') fail(ErrorKind::invalid_argument, name, " is an empty string");
    return path;
}

}  // namespace pidail::capi
