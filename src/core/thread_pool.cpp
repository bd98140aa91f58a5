#include "core/thread_pool.hpp"

#include <algorithm>
#include <system_error>

#include "core/error.hpp"

namespace pidail {

int resolve_thread_count(int32_t requested) {
    if (requested > 0) return std::min(requested, kMaxThreads);
    const unsigned cores = std::thread::hardware_concurrency();
    return cores == 0 ? 1 : static_cast<int>(std::min(cores, static_cast<unsigned>(kMaxThreads)));
}

void fail_thread_start(int started, int wanted, const std::exception& cause) {
    fail(ErrorKind::out_of_memory, "could not start worker thread ", started + 1, " of ", wanted, ": ", cause.what(),
         " (a limit on threads, processes or address space); ask for fewer threads");
}

ThreadPool::ThreadPool(int threads) {
    const int extra = std::max(threads, 1) - 1;
    workers_.reserve(static_cast<size_t>(extra));
    const auto stop_started = [this] {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stopping_ = true;
        }
        wake_.notify_all();
        for (std::thread& w : workers_) w.join();
    };
    try {
        for (int i = 0; i < extra; ++i) workers_.emplace_back([this] { worker_loop(); });
    } catch (const std::system_error& e) {
        // Could not start every thread (resource limits): stop the ones that
        // did start, then report the failure.
        stop_started();
        fail_thread_start(static_cast<int>(workers_.size()), extra, e);
    } catch (...) {
        stop_started();
        throw;
    }
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& w : workers_) w.join();
}

void ThreadPool::work_on_current_job(std::unique_lock<std::mutex>& lock) {
    // Called with the lock held; takes tasks one at a time until none are left.
    while (job_ != nullptr && next_task_ < job_tasks_ && !failure_) {
        const int64_t task = next_task_++;
        const std::function<void(int64_t)>& job = *job_;
        lock.unlock();
        try {
            job(task);
        } catch (...) {
            lock.lock();
            if (!failure_) failure_ = std::current_exception();
            continue;
        }
        lock.lock();
    }
}

void ThreadPool::worker_loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    // Generations start at 0 and a run makes them 1 or more: a worker that
    // starts after the first run() began still joins that run.
    uint64_t seen = 0;
    for (;;) {
        wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
        if (stopping_) return;
        seen = generation_;
        ++busy_workers_;
        work_on_current_job(lock);
        --busy_workers_;
        if (busy_workers_ == 0) done_.notify_all();
    }
}

void ThreadPool::run(int64_t tasks, const std::function<void(int64_t)>& task) {
    if (tasks <= 0) return;
    if (workers_.empty() || tasks == 1) {
        for (int64_t i = 0; i < tasks; ++i) task(i);
        return;
    }
    std::unique_lock<std::mutex> lock(mutex_);
    job_ = &task;
    job_tasks_ = tasks;
    next_task_ = 0;
    failure_ = nullptr;
    ++generation_;
    wake_.notify_all();
    work_on_current_job(lock);
    // Every task is taken; wait for workers still running theirs. A worker
    // that wakes late finds no task left and leaves at once.
    done_.wait(lock, [&] { return busy_workers_ == 0; });
    job_ = nullptr;
    std::exception_ptr failure = failure_;
    failure_ = nullptr;
    lock.unlock();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace pidail
