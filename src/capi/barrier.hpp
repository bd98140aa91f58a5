// The exception barrier every C entry point goes through. A shim's body runs
// inside guarded(); whatever it throws becomes a status code and a
// thread-local message, so no exception ever reaches the caller:
//   pidail::Error      -> its kind's status, its message
//   std::bad_alloc     -> PIDAIL_ENOMEM
//   anything else      -> PIDAIL_EINTERNAL
// The message is prefixed with the C function's name.
#pragma once

#include <cstdint>
#include <cstring>
#include <new>
#include <string>
#include <type_traits>

#include "capi/last_error.hpp"
#include "core/error.hpp"
#include "pidail/errors.h"

namespace pidail::capi {

pidail_status status_of(ErrorKind kind) noexcept;
// The other way, for statuses a host's callback returns: each code as itself;
// PIDAIL_ERROR and values pidail does not define become ErrorKind::host
// (reported as PIDAIL_ERROR: the host failed, not pidail).
ErrorKind kind_of(pidail_status status) noexcept;

// Records `message` for `function` and returns `status`.
pidail_status report(const char* function, pidail_status status, const char* message) noexcept;

template <class Body>
pidail_status guarded(const char* function, Body&& body) noexcept {
    try {
        body();
        return PIDAIL_OK;
    } catch (const Error& e) {
        return report(function, status_of(e.kind()), e.what());
    } catch (const std::bad_alloc&) {
        return report(function, PIDAIL_ENOMEM, "out of memory");
    } catch (const std::exception& e) {
        return report(function, PIDAIL_EINTERNAL, e.what());
    } catch (...) {
        return report(function, PIDAIL_EINTERNAL, "unknown exception");
    }
}

// Argument checks shared by the shims; each throws Error(invalid_argument)
// naming the parameter.
template <class T>
void require_non_null(const T* pointer, const char* name) {
    if (pointer == nullptr) fail(ErrorKind::invalid_argument, name, " is NULL");
}

// An enum argument or def field as the integer the C caller passed. C may
// pass any value of the enum's integer type, but in C++ loading a value
// outside the enumerators' range as the enum type is undefined behaviour
// (UBSan's -fsanitize=enum stops there), so shims copy the bytes out and
// range-check the integer instead of comparing the enum itself.
template <class Enum>
int32_t enum_value(const Enum& value) noexcept {
    static_assert(std::is_enum_v<Enum> && sizeof(Enum) == sizeof(int32_t), "C API enums are 32-bit");
    int32_t raw = 0;
    std::memcpy(&raw, &value, sizeof raw);
    return raw;
}

// A path argument: neither NULL nor empty.
std::string require_path(const char* path, const char* name);

}  // namespace pidail::capi
