// ODE as the library uses it: initialised once, per-thread collision data
// allocated on first use in each thread, and ODE's error hooks turned into
// pidail errors. ODE's default hooks print and then exit() or abort() the
// host; here an ODE error or internal check becomes Error(numeric) thrown
// out of the ODE call, and ODE's warnings are kept for the message of a
// later failure instead of being printed.
#pragma once

#include <string>

namespace pidail::legged {

// Call before any ODE function, in every thread that calls ODE.
void ensure_ode_ready();

// The last warning ODE gave in this thread since clear_ode_warning(), as
// " (ODE warned: ...)" for the end of a failure's message, or "".
std::string ode_warning_note();
void clear_ode_warning();

}  // namespace pidail::legged
