/**
 * @file version.h
 * @brief Compile-time and run-time version numbers.
 *
 * Compare the macros (the header you compiled against) with the functions (the
 * library you loaded) to detect a mismatch; a host that loads pidail with
 * `dlopen` should refuse to run when pidail_abi_version() differs from
 * ::PIDAIL_ABI_VERSION.
 */
#ifndef PIDAIL_VERSION_H
#define PIDAIL_VERSION_H

#include "pidail/base.h"

/** Major version of these headers. */
#define PIDAIL_VERSION_MAJOR 0
/** Minor version of these headers. */
#define PIDAIL_VERSION_MINOR 2
/** Patch version of these headers. */
#define PIDAIL_VERSION_PATCH 0
/** The version of these headers as "MAJOR.MINOR.PATCH". */
#define PIDAIL_VERSION_STRING "0.2.0"

/** MAJOR * 10000 + MINOR * 100 + PATCH, e.g. 100 for 0.1.0. */
#define PIDAIL_VERSION_NUMBER (PIDAIL_VERSION_MAJOR * 10000 + PIDAIL_VERSION_MINOR * 100 + PIDAIL_VERSION_PATCH)

/**
 * The binary interface generation. It changes exactly when the SONAME changes:
 * before 1.0 every minor release may break the ABI (SONAME libpidail.so.0.MINOR),
 * so it is (MAJOR << 16) | MINOR; from 1.0 on it is MAJOR << 16.
 */
#define PIDAIL_ABI_VERSION \
    (PIDAIL_VERSION_MAJOR * 65536u + (PIDAIL_VERSION_MAJOR == 0 ? PIDAIL_VERSION_MINOR * 1u : 0u))

PIDAIL_EXTERN_C_BEGIN

/** ::PIDAIL_VERSION_NUMBER of the loaded library. */
PIDAIL_API uint32_t pidail_version_number(void);

/** ::PIDAIL_VERSION_STRING of the loaded library; a static string. */
PIDAIL_API const char* pidail_version_string(void);

/** ::PIDAIL_ABI_VERSION of the loaded library. */
PIDAIL_API uint32_t pidail_abi_version(void);

PIDAIL_EXTERN_C_END

#endif /* PIDAIL_VERSION_H */
