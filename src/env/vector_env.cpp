#include "env/vector_env.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <new>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "core/thread_pool.hpp"

namespace pidail {

namespace {

// A second thread pays for itself only with enough work per call: handing
// work over and moving the outputs between caches costs a few microseconds
// (64 CartPoles ran 3 times slower on 2 threads than on 1). Each thread gets
// at least this many seconds of stepping, judged from the environment's own
// estimate of a step: 250 CartPole-like copies, 5 LunarLanders, 1 or 2
// legged robots.
constexpr double kMinSecondsPerThread = 5e-5;

int threads_for(int32_t requested, size_t copies, double step_seconds) {
    const double per_thread = std::max(1.0, std::ceil(kMinSecondsPerThread / std::max(step_seconds, 1e-12)));
    const auto most = static_cast<int>(std::max(1.0, std::floor(static_cast<double>(copies) / per_thread)));
    return std::min(resolve_thread_count(requested), most);
}

}  // namespace

VectorEnv::VectorEnv(std::vector<std::unique_ptr<Env>> envs, int32_t threads)
    : envs_(std::move(envs)),
      needs_reset_(envs_.size(), 0),
      pool_(threads_for(threads, envs_.size(), envs_.empty() ? 0.0 : envs_.front()->step_seconds())) {
    for (const std::unique_ptr<Env>& e : envs_) {
        auto* c = dynamic_cast<CartPole*>(e.get());
        if (c == nullptr) {
            cartpoles_.clear();
            break;
        }
        cartpoles_.push_back(c);
    }
}

void VectorEnv::reset(uint64_t seed, float* obs) {
    if (seed != kSeedNone) check_seed_range(seed, envs_.size(), "copies");
    const int32_t dim = envs_.front()->obs_dim();
    for_each_copy([&](int64_t i) {
        const uint64_t s = seed == kSeedNone ? kSeedNone : seed + static_cast<uint64_t>(i);
        envs_[static_cast<size_t>(i)]->reset(s, obs + i * dim);
        needs_reset_[static_cast<size_t>(i)] = 0;
    });
    was_reset_ = true;
}

void VectorEnv::step(const float* actions, float* obs, double* rewards, uint8_t* terminated, uint8_t* truncated) {
    if (!was_reset_) fail(ErrorKind::state, "the vector environment was never reset: reset it first");
    const int32_t dim = envs_.front()->obs_dim();
    const int32_t action_size = envs_.front()->action_space().size();
    const auto n = static_cast<int64_t>(envs_.size());
    // Every action is checked before any copy moves, so a bad one changes
    // nothing. The copies share one action space (same id and options), so
    // the check reads only the actions.
    const Env& first = *envs_.front();
    for (int64_t i = 0; i < n; ++i) {
        const float* a = actions + i * action_size;
        if (needs_reset_[static_cast<size_t>(i)] != 0 || first.action_valid(a)) continue;
        const std::string name = message("actions[", i * action_size, " ..]: action");
        envs_[static_cast<size_t>(i)]->check_action(a, static_cast<size_t>(action_size), name.c_str());
    }
    if (!cartpoles_.empty()) {
        for_each_share([&](int64_t begin, int64_t end) {
            CartPole::step_copies(cartpoles_.data(), begin, end, actions, obs, rewards, terminated, truncated,
                                  needs_reset_.data());
        });
        return;
    }
    // A copy that fails (a simulation that diverges, a host callback that
    // errs) must not stop the others, or what was stepped would depend on
    // how the copies were shared among threads: every copy runs, failures
    // are kept per copy and reported after.
    failures_.assign(envs_.size(), nullptr);
    for_each_copy([&](int64_t i) {
        const auto c = static_cast<size_t>(i);
        try {
            Env& e = *envs_[c];
            float* o = obs + i * dim;
            if (needs_reset_[c] != 0) {
                e.reset(kSeedNone, o);
                needs_reset_[c] = 0;
                rewards[i] = 0.0;
                terminated[i] = 0;
                truncated[i] = 0;
                return;
            }
            const StepResult r = e.step_checked(actions + i * action_size, o);
            rewards[i] = r.reward;
            terminated[i] = r.terminated ? 1 : 0;
            truncated[i] = r.truncated ? 1 : 0;
            needs_reset_[c] = r.terminated || r.truncated ? 1 : 0;
        } catch (...) {
            failures_[c] = std::current_exception();
        }
    });
    report_failures(rewards, terminated, truncated);
}

void VectorEnv::report_failures(double* rewards, uint8_t* terminated, uint8_t* truncated) {
    int64_t first = -1;
    int64_t count = 0;
    for (size_t c = 0; c < failures_.size(); ++c) {
        if (!failures_[c]) continue;
        // The failed copy's episode is over: it reads as cut off (reward 0,
        // truncated) and resets on the next call like any ended episode.
        rewards[c] = 0.0;
        terminated[c] = 0;
        truncated[c] = 1;
        needs_reset_[c] = 1;
        if (first < 0) first = static_cast<int64_t>(c);
        ++count;
    }
    if (first < 0) return;
    const std::exception_ptr failure = failures_[static_cast<size_t>(first)];
    failures_.clear();
    const std::string others = message(" (", count, " of ", envs_.size(),
                                       " copies failed; every other copy stepped, and the failed ones reset on the "
                                       "next call)");
    try {
        std::rethrow_exception(failure);
    } catch (const Error& e) {
        fail(e.kind(), "copy ", first, ": ", e.what(), others);
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const std::exception& e) {
        fail(ErrorKind::internal, "copy ", first, ": ", e.what(), others);
    }
}

}  // namespace pidail
