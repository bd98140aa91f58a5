// Version queries, status strings and the thread-local last error.
#include <string>

#include "capi/last_error.hpp"
#include "pidail/errors.h"
#include "pidail/version.h"

namespace pidail::capi {
namespace {

thread_local std::string last_error;

}  // namespace

void set_last_error(std::string message) noexcept {
    last_error.swap(message);
}

}  // namespace pidail::capi

extern "C" {

PIDAIL_API const char* pidail_last_error_message(void) {
    return pidail::capi::last_error.c_str();
}

PIDAIL_API void pidail_clear_error(void) {
    pidail::capi::last_error.clear();
}

PIDAIL_API const char* pidail_status_string(pidail_status status) {
    switch (status) {
        case PIDAIL_OK: return "ok";
        case PIDAIL_ERROR: return "error";
        case PIDAIL_EINVAL: return "invalid argument";
        case PIDAIL_EDEF: return "def struct not initialised or of an unknown size";
        case PIDAIL_ENOMEM: return "out of memory or over a memory limit";
        case PIDAIL_ESHAPE: return "dimension mismatch or buffer too small";
        case PIDAIL_ESTATE: return "call made in the wrong state";
        case PIDAIL_EIO: return "input/output error";
        case PIDAIL_EFORMAT: return "malformed file contents";
        case PIDAIL_ENOTFOUND: return "not found";
        case PIDAIL_EUNSUPPORTED: return "not supported by this object";
        case PIDAIL_ECANCELLED: return "cancelled by a callback";
        case PIDAIL_ENUMERIC: return "numerical failure";
        case PIDAIL_EINTERNAL: return "internal error";
        default: return "unknown status";
    }
}

PIDAIL_API uint32_t pidail_version_number(void) {
    return PIDAIL_VERSION_NUMBER;
}

PIDAIL_API const char* pidail_version_string(void) {
    return PIDAIL_VERSION_STRING;
}

PIDAIL_API uint32_t pidail_abi_version(void) {
    return PIDAIL_ABI_VERSION;
}

}  // extern "C"
