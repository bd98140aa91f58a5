#include "prune/group_measures.hpp"

namespace pidail {

double action_dispersion(const Dataset& ds, const int64_t* members, int64_t count, Dispersion measure) {
    const DatasetShape& shape = ds.shape();
    const DatasetColumns& c = ds.columns();
    if (shape.kind == ActionKind::discrete) {
        std::vector<int64_t> counts(static_cast<size_t>(shape.action_count), 0);
        for (int64_t i = 0; i < count; ++i)
            ++counts[static_cast<size_t>(c.discrete_actions[static_cast<size_t>(members[i])])];
        return categorical_dispersion(counts, measure);
    }
    const auto dim = static_cast<size_t>(shape.action_dim);
    std::vector<const float*> rows(static_cast<size_t>(count));
    for (int64_t i = 0; i < count; ++i)
        rows[static_cast<size_t>(i)] = c.continuous_actions.data() + static_cast<size_t>(members[i]) * dim;
    return vector_dispersion(VectorGroup{rows.data(), count, shape.action_dim}, measure);
}

double outcome_dispersion(const Dataset& ds, const std::vector<const float*>& outcomes, const int64_t* members,
                          int64_t count, Dispersion measure) {
    std::vector<const float*> rows(static_cast<size_t>(count));
    for (int64_t i = 0; i < count; ++i) rows[static_cast<size_t>(i)] = outcomes[static_cast<size_t>(members[i])];
    return vector_dispersion(VectorGroup{rows.data(), count, ds.shape().obs_dim}, measure);
}

}  // namespace pidail
