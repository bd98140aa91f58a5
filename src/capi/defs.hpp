// The definition-struct ("def") pattern shared by every options struct of
// the C API. A def begins with uint32_t struct_size; its defaults live here in
// the library (DefTraits<Def>::defaults()), and the struct may only grow by
// appending fields. So:
// - pidail_<x>_def_init(def, size) accepts any size from the first released
//   layout (DefTraits<Def>::min_size) up to the current one, and fills that
//   many bytes with defaults;
// - read_def() takes a caller's def (or NULL), checks struct_size the same way,
//   and returns a full current struct whose missing tail holds the defaults.
// Adding a def therefore takes a DefTraits specialisation and one
// PIDAIL_DEFINE_DEF_INIT line.
#pragma once

#include <cstring>

#include "capi/barrier.hpp"
#include "pidail/version.h"

namespace pidail::capi {

template <class Def>
struct DefTraits;  // static const char* name; static constexpr size_t min_size; static Def defaults();

template <class Def>
void check_def_size(uint64_t size, const char* what) {
    using T = DefTraits<Def>;
    if (size >= T::min_size && size <= sizeof(Def)) return;
    if (size == 0) {
        fail(ErrorKind::bad_def, what, " is 0: initialise the ", T::name, " with ", T::name, "_init()");
    }
    if (size > sizeof(Def)) {
        fail(ErrorKind::bad_def, what, " is ", size, " but pidail ", PIDAIL_VERSION_STRING, " knows ", T::name,
             " structs of at most ", sizeof(Def), " bytes: the header is newer than the library");
    }
    fail(ErrorKind::bad_def, what, " is ", size, "; a ", T::name, " has ", T::min_size, " to ", sizeof(Def),
         " bytes (uninitialised? use ", T::name, "_init())");
}

template <class Def>
pidail_status def_init(const char* function, Def* def, size_t size) noexcept {
    return guarded(function, [&] {
        require_non_null(def, "def");
        check_def_size<Def>(size, "size");
        Def filled = DefTraits<Def>::defaults();
        filled.struct_size = static_cast<uint32_t>(size);
        std::memcpy(static_cast<void*>(def), &filled, size);
    });
}

template <class Def>
Def read_def(const Def* user) {
    Def out = DefTraits<Def>::defaults();
    out.struct_size = sizeof(Def);
    if (user == nullptr) return out;
    check_def_size<Def>(user->struct_size, "def->struct_size");
    std::memcpy(static_cast<void*>(&out), user, user->struct_size);
    out.struct_size = sizeof(Def);
    return out;
}

}  // namespace pidail::capi

// Defines the exported pidail_<x>_def_init() for the struct pidail_<x>_def.
#define PIDAIL_DEFINE_DEF_INIT(x)                                                                   \
    extern "C" PIDAIL_API pidail_status pidail_##x##_def_init(pidail_##x##_def* def, size_t size) { \
        return pidail::capi::def_init("pidail_" #x "_def_init", def, size);                         \
    }
