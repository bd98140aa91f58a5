// A one-line progress bar with an estimate of the time left, on stderr,
// for long commands; and Ctrl-C turned into a request to stop cleanly.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace pidail::cli {

class ProgressBar {
public:
    explicit ProgressBar(std::string label);
    // Redraws at most every 0.2 s (and always at done == total).
    void update(int64_t done, int64_t total);
    // Ends the line.
    void finish();

private:
    std::string label_;
    std::chrono::steady_clock::time_point start_;
    std::chrono::steady_clock::time_point last_draw_;
    bool drawn_ = false;
};

// Installs a SIGINT handler that only records the request (the first
// Ctrl-C asks to stop; a second one ends the process as usual).
void catch_interrupt();
bool interrupt_requested();

}  // namespace pidail::cli
