#include "env/legged/ode_runtime.hpp"

#include <ode/ode.h>

#include <cstdarg>
#include <cstdio>
#include <mutex>

#include "core/error.hpp"

namespace pidail::legged {

namespace {

thread_local std::string ode_warning;

// ODE's messages are printf formats with their arguments.
__attribute__((format(printf, 1, 0))) std::string format(const char* msg, va_list ap) {
    char text[512];
    std::vsnprintf(text, sizeof text, msg, ap);
    return text;
}

// ODE calls these instead of printing and exiting. Neither may return to
// ODE (it would abort), so both throw; the environment that made the call
// ends its episode and rebuilds its world at the next reset.
__attribute__((format(printf, 2, 0))) void on_ode_error(int errnum, const char* msg, va_list ap) {
    fail(ErrorKind::numeric, "ODE stopped the simulation (error ", errnum, "): ", format(msg, ap));
}

__attribute__((format(printf, 2, 0))) void on_ode_debug(int errnum, const char* msg, va_list ap) {
    fail(ErrorKind::numeric, "ODE's internal check failed (", errnum, "): ", format(msg, ap));
}

__attribute__((format(printf, 2, 0))) void on_ode_message(int errnum, const char* msg, va_list ap) {
    ode_warning = message("ODE warned (", errnum, "): ", format(msg, ap));
}

}  // namespace

void ensure_ode_ready() {
    static std::once_flag initialised;
    std::call_once(initialised, [] {
        dSetErrorHandler(&on_ode_error);
        dSetDebugHandler(&on_ode_debug);
        dSetMessageHandler(&on_ode_message);
        if (dInitODE2(0) == 0) fail(ErrorKind::internal, "ODE failed to initialise (dInitODE2)");
    });
    thread_local bool thread_ready = false;
    if (!thread_ready) {
        if (dAllocateODEDataForThread(dAllocateMaskAll) == 0) {
            fail(ErrorKind::out_of_memory, "ODE could not allocate its data for this thread");
        }
        thread_ready = true;
    }
}

std::string ode_warning_note() {
    return ode_warning.empty() ? std::string() : " (" + ode_warning + ")";
}

void clear_ode_warning() {
    ode_warning.clear();
}

}  // namespace pidail::legged
