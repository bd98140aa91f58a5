// pidail::ThreadPool: every task index exactly once for any task and thread
// count, real parallelism, exceptions carried back to run() with the pool
// still usable, empty runs, and many back-to-back runs without deadlock.
#include "core/thread_pool.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "core/spin_pool.hpp"

namespace pidail {
namespace {

TEST(ThreadPool, SizeCountsTheCallingThread) {
    EXPECT_EQ(ThreadPool(1).size(), 1);
    EXPECT_EQ(ThreadPool(2).size(), 2);
    EXPECT_EQ(ThreadPool(3).size(), 3);
    EXPECT_EQ(ThreadPool(0).size(), 1);  // below 1: just the caller
}

TEST(ThreadPool, ResolveThreadCount) {
    EXPECT_EQ(resolve_thread_count(1), 1);
    EXPECT_EQ(resolve_thread_count(5), 5);
    EXPECT_GE(resolve_thread_count(0), 1);
    EXPECT_LE(resolve_thread_count(0), 256);
}

TEST(ThreadPool, BlockCount) {
    EXPECT_EQ(block_count(0, 2048), 0);
    EXPECT_EQ(block_count(1, 2048), 1);
    EXPECT_EQ(block_count(2048, 2048), 1);
    EXPECT_EQ(block_count(2049, 2048), 2);
    EXPECT_EQ(block_count(20000, 16384), 2);
}

TEST(ThreadPool, EveryTaskRunsExactlyOnce) {
    for (int threads : {1, 2, 3, 8}) {
        ThreadPool pool(threads);
        for (int64_t tasks :
             {int64_t{1}, int64_t{2}, int64_t{3}, int64_t{7}, int64_t{8}, int64_t{9}, int64_t{64}, int64_t{1000}}) {
            std::vector<std::atomic<int>> runs(static_cast<size_t>(tasks));
            for (auto& r : runs) r.store(0);
            pool.run(tasks, [&](int64_t i) {
                ASSERT_GE(i, 0);
                ASSERT_LT(i, tasks);
                runs[static_cast<size_t>(i)].fetch_add(1);
            });
            for (int64_t i = 0; i < tasks; ++i) {
                EXPECT_EQ(runs[static_cast<size_t>(i)].load(), 1)
                    << "task " << i << " of " << tasks << " with " << threads << " threads";
            }
        }
    }
}

TEST(ThreadPool, ReturnsOnlyWhenEveryTaskHasFinished) {
    ThreadPool pool(3);
    std::atomic<int> finished{0};
    pool.run(6, [&](int64_t i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2 * (i % 3)));
        finished.fetch_add(1);
    });
    EXPECT_EQ(finished.load(), 6);
}

// Runs `threads` tasks that each wait until `threads` tasks are running at
// once, which only happens if the workers and the caller really take tasks
// together; returns whether that happened and how many threads took part. A
// deadline keeps a pool that runs them one after another from hanging: the
// first task to give up makes the rest give up at once.
struct Meeting {
    bool all_met = true;
    size_t thread_ids = 0;
    bool caller_took_one = false;
};

Meeting meet_on_every_thread(ThreadPool& pool, int threads) {
    std::atomic<int> running{0};
    std::atomic<bool> gave_up{false};
    std::mutex ids_mutex;
    std::set<std::thread::id> ids;
    pool.run(threads, [&](int64_t) {
        {
            std::lock_guard<std::mutex> lock(ids_mutex);
            ids.insert(std::this_thread::get_id());
        }
        running.fetch_add(1);
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
        while (running.load() < threads && !gave_up.load()) {
            if (std::chrono::steady_clock::now() > deadline) gave_up.store(true);
            std::this_thread::yield();
        }
    });
    Meeting m;
    m.all_met = !gave_up.load();
    m.thread_ids = ids.size();
    m.caller_took_one = ids.count(std::this_thread::get_id()) == 1;
    return m;
}

TEST(ThreadPool, RunsTasksInParallelOnEveryThread) {
    for (int threads : {2, 3}) {
        ThreadPool pool(threads);
        // Give the workers time to start, and a first run, so that only the
        // steady state is tested here.
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        pool.run(threads, [](int64_t) {});
        const Meeting m = meet_on_every_thread(pool, threads);
        EXPECT_TRUE(m.all_met) << threads << " threads";
        EXPECT_EQ(m.thread_ids, static_cast<size_t>(threads));
        EXPECT_TRUE(m.caller_took_one) << "the caller takes tasks too";
    }
}

// The first run() right after construction must use the workers as well:
// the library builds a pool per call (nearest_centers, build_dendrogram), and
// for nearest_centers and the distance matrix of complete and average linkage
// that first run is all the parallel work there is.
TEST(ThreadPool, FirstRunAfterConstructionUsesEveryThread) {
    for (int threads : {2, 3}) {
        ThreadPool pool(threads);
        const Meeting m = meet_on_every_thread(pool, threads);
        EXPECT_TRUE(m.all_met) << threads << " threads: the tasks ran one after another";
        EXPECT_EQ(m.thread_ids, static_cast<size_t>(threads));
    }
}

TEST(ThreadPool, RunOfNoTasksIsANoOp) {
    for (int threads : {1, 3}) {
        ThreadPool pool(threads);
        int calls = 0;
        pool.run(0, [&](int64_t) { ++calls; });
        pool.run(-5, [&](int64_t) { ++calls; });
        EXPECT_EQ(calls, 0);
        // Still works afterwards.
        std::atomic<int> after{0};
        pool.run(10, [&](int64_t) { after.fetch_add(1); });
        EXPECT_EQ(after.load(), 10);
    }
}

TEST(ThreadPool, AnExceptionIsRethrownAndThePoolStaysUsable) {
    for (int threads : {1, 2, 3, 8}) {
        ThreadPool pool(threads);
        for (int64_t tasks : {int64_t{1}, int64_t{5}, int64_t{100}}) {
            const int64_t bad = tasks / 2;
            std::atomic<int> ran{0};
            try {
                pool.run(tasks, [&](int64_t i) {
                    ran.fetch_add(1);
                    if (i == bad) throw std::runtime_error("task " + std::to_string(i) + " failed");
                });
                ADD_FAILURE() << "run() returned normally; " << threads << " threads, " << tasks << " tasks";
            } catch (const std::runtime_error& e) {
                EXPECT_EQ(std::string(e.what()), "task " + std::to_string(bad) + " failed");
            }
            EXPECT_GE(ran.load(), 1);
            EXPECT_LE(ran.load(), tasks);

            // The next run sees no trace of the failure.
            std::vector<std::atomic<int>> runs(50);
            for (auto& r : runs) r.store(0);
            pool.run(50, [&](int64_t i) { runs[static_cast<size_t>(i)].fetch_add(1); });
            for (size_t i = 0; i < runs.size(); ++i) ASSERT_EQ(runs[i].load(), 1) << i;
        }
    }
}

TEST(ThreadPool, EveryTaskThrowingStillReturnsOneException) {
    ThreadPool pool(3);
    int caught = 0;
    try {
        pool.run(64, [](int64_t i) { throw std::logic_error(std::to_string(i)); });
    } catch (const std::logic_error&) {
        ++caught;
    }
    EXPECT_EQ(caught, 1);
    std::atomic<int> after{0};
    pool.run(64, [&](int64_t) { after.fetch_add(1); });
    EXPECT_EQ(after.load(), 64);
}

TEST(ThreadPool, ManyConsecutiveRunsDoNotDeadlock) {
    ThreadPool pool(3);
    int64_t expected = 0;
    std::atomic<int64_t> total{0};
    for (int r = 0; r < 2000; ++r) {
        const int64_t tasks = 1 + r % 7;
        expected += tasks * (tasks - 1) / 2 + tasks * r;
        pool.run(tasks, [&](int64_t i) { total.fetch_add(i + r); });
        // The run's work is complete when run() returns, not later.
        ASSERT_EQ(total.load(), expected) << "run " << r;
    }
}

TEST(ThreadPool, ManyPoolsStartAndStop) {
    // Destruction right after construction, with workers possibly not yet
    // waiting, and after a run.
    for (int i = 0; i < 200; ++i) {
        ThreadPool idle(1 + i % 4);
        ThreadPool used(1 + (i + 1) % 4);
        std::atomic<int> n{0};
        used.run(5, [&](int64_t) { n.fetch_add(1); });
        ASSERT_EQ(n.load(), 5);
    }
}

// Under a limit the system refuses threads: the pools report out_of_memory
// with the system's reason instead of a std::system_error (which the C API
// would call a bug). Run in a child process, since the limit is the
// process's; sanitizers reserve more address space than any limit leaves.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
TEST(ThreadPool, ARefusedThreadIsOutOfMemory) {
    GTEST_SKIP() << "address-space limits and sanitizers do not mix";
}
#else
template <class Pool>
int start_under_a_limit() {
    const pid_t child = fork();
    if (child == 0) {
        long pages = 0;
        std::FILE* statm = std::fopen("/proc/self/statm", "r");
        if (statm == nullptr || std::fscanf(statm, "%ld", &pages) != 1) _exit(10);
        std::fclose(statm);
        // Room for a few threads' 8 MiB stacks, not for 200.
        const rlim_t room =
            static_cast<rlim_t>(pages) * static_cast<rlim_t>(sysconf(_SC_PAGESIZE)) + (rlim_t{48} << 20);
        const rlimit limit{room, room};
        if (setrlimit(RLIMIT_AS, &limit) != 0) _exit(11);
        try {
            Pool pool(200);
            _exit(12);  // the limit did not bite
        } catch (const Error& e) {
            const bool named = std::strstr(e.what(), "could not start worker thread") != nullptr &&
                               std::strstr(e.what(), "of 199") != nullptr;
            _exit(e.kind() == ErrorKind::out_of_memory && named ? 0 : 13);
        } catch (...) {
            _exit(14);
        }
    }
    int status = 0;
    waitpid(child, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

TEST(ThreadPool, ARefusedThreadIsOutOfMemory) {
    EXPECT_EQ(start_under_a_limit<ThreadPool>(), 0);
    EXPECT_EQ(start_under_a_limit<SpinPool>(), 0);
}
#endif

}  // namespace
}  // namespace pidail
