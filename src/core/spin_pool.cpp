#include "core/spin_pool.hpp"

#include <chrono>
#include <system_error>

#include "core/thread_pool.hpp"

namespace pidail {

namespace {

// How long an idle worker spins before it sleeps.
constexpr std::chrono::microseconds kSpinFor{100};

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

}  // namespace

SpinPool::SpinPool(int threads) : failures_(static_cast<size_t>(threads < 1 ? 1 : threads)) {
    // A thread that could not start: stop and join the ones that did
    // (destroying a joinable thread would terminate the process).
    const auto stop_started = [this] {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stopping_.store(true, std::memory_order_release);
        }
        wake_.notify_all();
        for (std::thread& t : workers_) t.join();
    };
    try {
        for (int p = 1; p < threads; ++p) workers_.emplace_back([this, p] { worker_loop(p); });
    } catch (const std::system_error& e) {
        stop_started();
        fail_thread_start(static_cast<int>(workers_.size()), threads - 1, e);
    } catch (...) {
        stop_started();
        throw;
    }
}

SpinPool::~SpinPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_.store(true, std::memory_order_release);
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
}

void SpinPool::worker_loop(int part) {
    uint64_t seen = 0;
    for (;;) {
        const auto spin_until = std::chrono::steady_clock::now() + kSpinFor;
        uint64_t now = generation_.load(std::memory_order_acquire);
        for (int i = 0; now == seen && !stopping_.load(std::memory_order_acquire); ++i) {
            cpu_relax();
            // Look at the clock only now and then: it costs more than a pause.
            if ((i & 255) == 255 && std::chrono::steady_clock::now() > spin_until) {
                std::unique_lock<std::mutex> lock(mutex_);
                wake_.wait(lock, [&] {
                    return generation_.load(std::memory_order_acquire) != seen ||
                           stopping_.load(std::memory_order_acquire);
                });
            }
            now = generation_.load(std::memory_order_acquire);
        }
        if (stopping_.load(std::memory_order_acquire)) return;
        seen = now;
        try {
            (*job_)(part);
        } catch (...) {
            failures_[static_cast<size_t>(part)] = std::current_exception();
        }
        pending_.fetch_sub(1, std::memory_order_acq_rel);
    }
}

void SpinPool::run(const std::function<void(int)>& part) {
    if (workers_.empty()) {
        part(0);
        return;
    }
    for (std::exception_ptr& f : failures_) f = nullptr;
    job_ = &part;
    pending_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
    {
        // Under the mutex, so that a worker about to sleep cannot miss it.
        std::lock_guard<std::mutex> lock(mutex_);
        generation_.fetch_add(1, std::memory_order_acq_rel);
    }
    wake_.notify_all();
    try {
        part(0);
    } catch (...) {
        failures_[0] = std::current_exception();
    }
    while (pending_.load(std::memory_order_acquire) != 0) cpu_relax();
    for (const std::exception_ptr& f : failures_) {
        if (f) std::rethrow_exception(f);
    }
}

}  // namespace pidail
