// SQIL for box actions (Reddy et al. 2020), as the `imitation` library runs
// it with SAC: every batch is part demonstrations, rewarded 1, and part the
// agent's own transitions, rewarded 0 whatever the env paid; the rest is
// SAC unchanged (the actor, twin critics, learned temperature, warm-up).
// The env's rewards are never learned from, only reported.
#pragma once

#include "data/dataset.hpp"
#include "learn/sac/sac.hpp"

namespace pidail {

struct SqilSacOptions : SacOptions {
    // The share of each batch drawn from the demonstrations, (0, 1);
    // imitation's 0.5. At least one sample comes from each side.
    double demo_fraction = 0.5;
};

// The demonstrations as SQIL's critics read them: each action mapped from
// the env's bounds onto [-1, 1] (the inverse of scale_to_bounds), reward 1,
// terminated as recorded. Errors as train_sqil_sac's for the demonstrations.
ContinuousReplay sqil_demo_replay(const Env& env, const Dataset& demos);

// Each batch: the first round(size * demo_fraction) samples (at least one,
// at most size - 1) uniformly from the demonstrations, the rest uniformly
// from the agent's replay with their rewards set to 0.
class SqilBatches final : public BatchSource {
public:
    SqilBatches(const ContinuousReplay& demos, const ContinuousReplay& agent, double demo_fraction)
        : demos_(demos), agent_(agent), fraction_(demo_fraction) {}
    bool ready(int32_t) const override { return agent_.size() > 0; }
    void sample(Rng& rng, int32_t size, SacBatch& out) override;

private:
    const ContinuousReplay& demos_;
    const ContinuousReplay& agent_;
    double fraction_;
};

// Error(invalid_argument) naming `name`'s field for demo_fraction out of range
// (SAC's options as check_sac_options reports them).
void check_sqil_sac_options(const SqilSacOptions& o, const char* name);

// Error(shape) when the demonstrations' spaces are not the env's (continuous
// actions of the env's dimension, the env's observation size);
// Error(invalid_argument) for no demonstrations, or an action outside the
// env's bounds (its row and value named: the critics would learn from
// actions the actor can never take). Else as train_sac.
SacResult train_sqil_sac(Env& env, const Dataset& demos, const SqilSacOptions& options, const char* name = "options");
// The same acting in every copy of a vector env (see train_sac).
SacResult train_sqil_sac(VectorEnv& vec, const Dataset& demos, const SqilSacOptions& options,
                         const char* name = "options");

}  // namespace pidail
