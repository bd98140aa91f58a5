// A small pool of worker threads for data-parallel loops. Work is split into
// tasks whose boundaries the caller fixes independently of the thread count,
// and each task writes only its own results; reductions then combine the
// per-task results in task order. That is what makes every result
// bit-identical whatever `threads` is.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace pidail {

// Most threads a pool starts; more would only add scheduling overhead (and
// a mistaken 100000 must not try to start that many).
constexpr int32_t kMaxThreads = 256;

// 0 means one thread per core; a positive count is used as given, up to
// kMaxThreads.
int resolve_thread_count(int32_t requested);

// What a pool throws when the system refuses a thread (a limit on threads,
// processes or address space): Error(out_of_memory) naming how many of how
// many started and the system's reason, instead of a bare std::system_error
// that the C API could only call a bug.
[[noreturn]] void fail_thread_start(int started, int wanted, const std::exception& cause);

class ThreadPool {
public:
    explicit ThreadPool(int threads);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int size() const { return static_cast<int>(workers_.size()) + 1; }

    // Calls task(i) for every i in [0, tasks), spread over the workers and
    // the calling thread; returns when all are done. The first exception a
    // task throws is rethrown here (the remaining tasks are skipped).
    void run(int64_t tasks, const std::function<void(int64_t)>& task);

private:
    void worker_loop();
    void work_on_current_job(std::unique_lock<std::mutex>& lock);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable done_;
    const std::function<void(int64_t)>* job_ = nullptr;
    int64_t job_tasks_ = 0;
    int64_t next_task_ = 0;
    int busy_workers_ = 0;
    uint64_t generation_ = 0;
    bool stopping_ = false;
    std::exception_ptr failure_;
};

// Number of fixed-size blocks covering `count` items.
inline int64_t block_count(int64_t count, int64_t block) {
    return (count + block - 1) / block;
}

}  // namespace pidail
