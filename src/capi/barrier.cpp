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
        case ErrorKind::host: return PIDAIL_ERROR;
    }
    return PIDAIL_EINTERNAL;
}

ErrorKind kind_of(pidail_status status) noexcept {
    switch (status) {
        case PIDAIL_EINVAL: return ErrorKind::invalid_argument;
        case PIDAIL_EDEF: return ErrorKind::bad_def;
        case PIDAIL_ENOMEM: return ErrorKind::out_of_memory;
        case PIDAIL_ESHAPE: return ErrorKind::shape;
        case PIDAIL_ESTATE: return ErrorKind::state;
        case PIDAIL_EIO: return ErrorKind::io;
        case PIDAIL_EFORMAT: return ErrorKind::format;
        case PIDAIL_ENOTFOUND: return ErrorKind::not_found;
        case PIDAIL_EUNSUPPORTED: return ErrorKind::unsupported;
        case PIDAIL_ECANCELLED: return ErrorKind::cancelled;
        case PIDAIL_ENUMERIC: return ErrorKind::numeric;
        case PIDAIL_EINTERNAL: return ErrorKind::internal;
        // PIDAIL_ERROR, or a code pidail does not define: the host's failure,
        // reported as the generic PIDAIL_ERROR rather than as a bug in pidail.
        default: return ErrorKind::host;
    }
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
