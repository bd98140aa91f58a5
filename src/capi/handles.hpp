// The C handle types: thin structs owning the C++ objects behind them.
#pragma once

#include <utility>

#include "data/dataset.hpp"
#include "pidail/dataset.h"

struct pidail_dataset {
    explicit pidail_dataset(pidail::Dataset d) : value(std::move(d)) {}
    pidail::Dataset value;
};

#include "cluster/clustering.hpp"
#include "pidail/cluster.h"

struct pidail_clustering {
    explicit pidail_clustering(pidail::Clustering c) : value(std::move(c)) {}
    pidail::Clustering value;
};

#include "pidail/prune.h"
#include "prune/prune.hpp"

struct pidail_prune_report {
    explicit pidail_prune_report(pidail::PruneReport r) : value(std::move(r)) {}
    pidail::PruneReport value;
};

#include "env/env.hpp"
#include "env/vector_env.hpp"
#include "pidail/env.h"

struct pidail_env {
    explicit pidail_env(std::unique_ptr<pidail::Env> e) : value(std::move(e)) {}
    std::unique_ptr<pidail::Env> value;
};

struct pidail_vec_env {
    explicit pidail_vec_env(std::unique_ptr<pidail::VectorEnv> v) : value(std::move(v)) {}
    std::unique_ptr<pidail::VectorEnv> value;
};

#include "env/policy.hpp"
#include "pidail/learn.h"

// Policies are immutable, so handles may share one (pidail_policy_clone).
// The handle a progress report lends is `lent`: pidail_policy_free leaves it
// alone, so a host freeing one frees nothing; once its callback returns, its
// policy is let go (`value` empty) and the handle itself lives until the
// learner's call ends, so a host that kept it gets Error(state), not a crash.
struct pidail_policy {
    explicit pidail_policy(std::shared_ptr<const pidail::Policy> p, bool lent_for_a_callback = false)
        : value(std::move(p)), lent(lent_for_a_callback) {}
    std::shared_ptr<const pidail::Policy> value;
    bool lent = false;

    const pidail::Policy& get() const {
        if (!value) {
            pidail::fail(pidail::ErrorKind::state,
                         "this policy was lent to a progress report whose callback has returned; keep one with "
                         "pidail_policy_clone during the callback");
        }
        return *value;
    }
};
