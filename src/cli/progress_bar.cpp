#include "cli/progress_bar.hpp"

#include <cmath>
#include <csignal>
#include <cstdio>

namespace pidail::cli {

namespace {

volatile std::sig_atomic_t g_interrupted = 0;

void on_interrupt(int) {
    g_interrupted = 1;
    std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C stops at once
}

std::string duration(double seconds) {
    char buf[32];
    const long long s = std::llround(seconds);
    if (s >= 3600) {
        std::snprintf(buf, sizeof buf, "%lldh%02lldm", s / 3600, (s / 60) % 60);
    } else {
        std::snprintf(buf, sizeof buf, "%lldm%02llds", s / 60, s % 60);
    }
    return buf;
}

}  // namespace

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)), start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

void ProgressBar::update(int64_t done, int64_t total) {
    const auto now = std::chrono::steady_clock::now();
    if (drawn_ && done < total && now - last_draw_ < std::chrono::milliseconds(200)) return;
    last_draw_ = now;
    drawn_ = true;
    constexpr int kWidth = 30;
    const double share = total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 0.0;
    const int filled = static_cast<int>(share * kWidth);
    std::string bar(static_cast<size_t>(filled), '#');
    bar.append(static_cast<size_t>(kWidth - filled), '.');
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const std::string eta =
        done > 0 && done < total
            ? "ETA " + duration(elapsed / static_cast<double>(done) * static_cast<double>(total - done))
            : (done >= total ? "done" : "ETA --");
    std::fprintf(stderr, "\r%s [%s] %lld/%lld  %s elapsed, %s   ", label_.c_str(), bar.c_str(),
                 static_cast<long long>(done), static_cast<long long>(total), duration(elapsed).c_str(), eta.c_str());
    std::fflush(stderr);
}

void ProgressBar::finish() {
    if (drawn_) std::fputc('\n', stderr);
    drawn_ = false;
}

void catch_interrupt() {
    std::signal(SIGINT, on_interrupt);
}

bool interrupt_requested() {
    return g_interrupted != 0;
}

}  // namespace pidail::cli
