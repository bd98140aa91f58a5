// Tabular learners over a discretisation of the observations: cluster
// labels (a fitted clustering labels new observations through predict) or a
// uniform grid over the demonstrations' range. Tabular BC keeps, per state,
// the demonstrators' majority action (discrete) or mean action
// (continuous); tabular Q-learning (discrete actions) learns Q(state,
// action) from the demonstrations' transitions and then from interaction.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "cluster/clustering.hpp"
#include "cluster/nearest_centre.hpp"
#include "core/progress.hpp"
#include "data/dataset.hpp"
#include "env/env.hpp"
#include "env/policy.hpp"

namespace pidail {

// Observation -> state index in [0, states()).
class Discretizer {
public:
    virtual ~Discretizer() = default;
    virtual int32_t states() const = 0;
    virtual int32_t state_of(const float* obs) const = 0;
};

// bins per dimension over [low, high] of each feature (values outside go to
// the first or last bin).
class GridDiscretizer final : public Discretizer {
public:
    GridDiscretizer(std::vector<float> low, std::vector<float> high, int32_t bins);
    int32_t states() const override { return states_; }
    int32_t state_of(const float* obs) const override;
    const std::vector<float>& low() const { return low_; }
    const std::vector<float>& high() const { return high_; }
    int32_t bins() const { return bins_; }

private:
    std::vector<float> low_, high_;
    int32_t bins_ = 0;
    int32_t states_ = 0;
};

// The clusters of a fitted clustering: a new observation's state is its
// nearest centre by the clustering's own rule (no allocation per call).
class ClusterDiscretizer final : public Discretizer {
public:
    explicit ClusterDiscretizer(NearestCentre model) : model_(std::move(model)) {}
    int32_t states() const override { return model_.count(); }
    int32_t state_of(const float* obs) const override { return model_.label_of(obs); }
    const NearestCentre& model() const { return model_; }

private:
    NearestCentre model_;
};

// Acts by its table: the action stored for the observation's state.
class TabularPolicy final : public Policy {
public:
    // discrete: one action index per state; continuous: dim floats per state.
    TabularPolicy(std::shared_ptr<const Discretizer> states, Space actions, int32_t obs_dim, std::vector<float> table);
    void act(const float* obs, float* action) const override;
    int32_t act_discrete(const float* obs) const override;
    const std::vector<float>& table() const { return table_; }
    const Discretizer& discretizer() const { return *states_; }

private:
    std::shared_ptr<const Discretizer> states_;
    std::vector<float> table_;
};

struct TabularOptions {
    int32_t grid_bins = 0;  // > 0: a uniform grid; 0: the clustering given
    double learning_rate = 0.1;
    double gamma = 0.99;
    double epsilon = 0.1;  // exploration of Q-learning
    int64_t q_steps = 0;   // 0: tabular BC; > 0: Q-learning with this many env steps
    uint64_t seed = 0;
    Progress progress;
};

// `clustering` (may be null when grid_bins > 0) must have been fitted to
// observations of the demonstrations' size; `env` is needed for Q-learning
// (discrete actions only). Error(invalid_argument) naming the option for a
// bad value or a missing piece.
std::unique_ptr<TabularPolicy> train_tabular(const Dataset& demos, std::shared_ptr<const Clustering> clustering,
                                             const TabularOptions& options, Env* env, const char* name = "options");

}  // namespace pidail
