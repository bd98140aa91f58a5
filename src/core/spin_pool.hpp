// A pool for short, frequent parallel calls: a vector environment steps
// every few microseconds, far too often to wake sleeping threads each time
// (ThreadPool's condition variables cost about as much as the work). Here
// workers spin on an atomic generation counter for a while after each call
// (about 100 microseconds) before falling asleep, so back-to-back calls
// start at once. Each call runs part(p) for every part p of size(), part 0
// on the calling thread; callers give each part a fixed share of the work,
// so results never depend on timing.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace pidail {

class SpinPool {
public:
    explicit SpinPool(int threads);
    ~SpinPool();
    SpinPool(const SpinPool&) = delete;
    SpinPool& operator=(const SpinPool&) = delete;

    int size() const { return static_cast<int>(workers_.size()) + 1; }

    // Runs part(0) .. part(size() - 1) in parallel and returns when all are
    // done; the first exception a part throws is rethrown here.
    void run(const std::function<void(int)>& part);

private:
    void worker_loop(int part);

    std::vector<std::thread> workers_;
    std::vector<std::exception_ptr> failures_;
    std::atomic<uint64_t> generation_{0};
    std::atomic<int> pending_{0};
    std::atomic<bool> stopping_{false};
    const std::function<void(int)>* job_ = nullptr;
    std::mutex mutex_;
    std::condition_variable wake_;
};

}  // namespace pidail
