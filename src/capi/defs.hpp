// The definition-struct ("def") pattern shared by every options struct of
// the C API. A def begins with uint32_t struct_size; its defaults live here in
// the library (DefTraits<Def>::defaults()), and the struct may only grow by
// appending fields. So:
// - pidail_<x>_def_init(def, size) accepts any size from the first released
//   layout (kFirstReleasedSize<Def>, struct_sizes.hpp) up to the current
//   one, and fills that many bytes with defaults;
// - read_def() takes a caller's def (or NULL), checks struct_size the same way,
//   and returns a full current struct whose missing tail holds the defaults.
// Adding a def therefore takes a DefTraits specialisation and one
// PIDAIL_DEFINE_DEF_INIT(x); statement.
#pragma once

#include <cstring>

#include "capi/barrier.hpp"
#include "capi/struct_sizes.hpp"
#include "core/error.hpp"

namespace pidail::capi {

template <class Def>
struct DefTraits;  // static const char* name; static Def defaults();

// check_struct_size() for defs, whose messages point at their _init().
template <class Def>
void check_def_size(uint64_t size, const char* what) {
    using T = DefTraits<Def>;
    constexpr size_t first = kFirstReleasedSize<Def>;
    if (size >= first && size <= sizeof(Def)) return;
    if (size == 0) {
        fail(ErrorKind::bad_def, what, " is 0: initialise the ", T::name, " with ", T::name, "_init()");
    }
    if (size < first) {
        fail(ErrorKind::bad_def, what, " is ", size, "; a ", T::name, " has ", first, " to ", sizeof(Def),
             " bytes (uninitialised? use ", T::name, "_init())");
    }
    check_struct_size<Def>(size, what, T::name);  // the header is newer than the library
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

// Defines the exported pidail_<x>_def_init() for the struct pidail_<x>_def;
// used as a statement, with a semicolon after it.
#define PIDAIL_DEFINE_DEF_INIT(x)                                                                   \
    extern "C" PIDAIL_API pidail_status pidail_##x##_def_init(pidail_##x##_def* def, size_t size) { \
        return pidail::capi::def_init("pidail_" #x "_def_init", def, size);                         \
    }                                                                                               \
    static_assert(sizeof(pidail_##x##_def) > 0, "needs the trailing semicolon")
