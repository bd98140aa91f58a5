// The calling thread's last error message, kept for pidail_last_error_message().
#pragma once

#include <string>

namespace pidail::capi {

void set_last_error(std::string message) noexcept;

}  // namespace pidail::capi
