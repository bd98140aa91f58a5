/**
 * @file errors.h
 * @brief Status codes and the thread-local message of the last failure.
 */
#ifndef PIDAIL_ERRORS_H
#define PIDAIL_ERRORS_H

#include "pidail/base.h"

PIDAIL_EXTERN_C_BEGIN

/** Status codes. Values are pinned forever; new codes are only appended. */
enum pidail_status_code {
    PIDAIL_OK = 0,             /**< success */
    PIDAIL_ERROR = -1,         /**< generic failure (not used for anything more specific) */
    PIDAIL_EINVAL = -2,        /**< invalid argument: NULL, out of range, NaN or Inf */
    PIDAIL_EDEF = -3,          /**< def struct not initialised or of an unknown size */
    PIDAIL_ENOMEM = -4,        /**< out of memory, or a request above a memory limit */
    PIDAIL_ESHAPE = -5,        /**< dimension mismatch or buffer too small */
    PIDAIL_ESTATE = -6,        /**< call made in the wrong order, or on a poisoned object */
    PIDAIL_EIO = -7,           /**< the operating system refused a read or a write */
    PIDAIL_EFORMAT = -8,       /**< malformed or unsupported file contents */
    PIDAIL_ENOTFOUND = -9,     /**< unknown id, key or file */
    PIDAIL_EUNSUPPORTED = -10, /**< a valid request this object cannot serve */
    PIDAIL_ECANCELLED = -11,   /**< a progress callback stopped the work */
    PIDAIL_ENUMERIC = -12,     /**< numerical failure: divergence, NaN loss */
    PIDAIL_EINTERNAL = -13     /**< a bug in pidail; please report it with the message */
};

/**
 * The message of the last failed call on the calling thread, naming the
 * argument and the value that was wrong. Never NULL; "" when no call has failed
 * since the thread started or since pidail_clear_error(). Successful calls do
 * not clear it. The pointer is valid until the next pidail call on this thread.
 */
PIDAIL_API const char* pidail_last_error_message(void);

/** Forget the calling thread's last error message. */
PIDAIL_API void pidail_clear_error(void);

/**
 * A short constant description of a status code, e.g. "invalid argument" for
 * ::PIDAIL_EINVAL. Never NULL; unknown codes give "unknown status".
 */
PIDAIL_API const char* pidail_status_string(pidail_status status);

PIDAIL_EXTERN_C_END

#endif /* PIDAIL_ERRORS_H */
