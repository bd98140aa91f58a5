#include "learn/demo_checks.hpp"

#include "core/error.hpp"

namespace pidail {

void check_demos_fit(const Env& env, const Dataset& demos, const std::string& learner) {
    if (demos.size() == 0)
        fail(ErrorKind::invalid_argument, "demos is empty; ", learner, " needs demonstrated transitions");
    const DatasetShape& s = demos.shape();
    const Space& a = env.action_space();
    const bool same_actions = a.kind == SpaceKind::discrete ? s.kind == ActionKind::discrete && s.action_count == a.n
                                                            : s.kind == ActionKind::continuous && s.action_dim == a.dim;
    if (s.obs_dim != env.obs_dim() || !same_actions) {
        fail(ErrorKind::shape, "the demonstrations (", s.obs_dim, " observation values, ", describe_actions(s),
             " actions) do not match the env's (", env.obs_dim(), ", ", a.describe(), ")");
    }
    if (a.kind != SpaceKind::box) return;
    const std::vector<float>& actions = demos.columns().continuous_actions;
    const auto dim = static_cast<size_t>(a.dim);
    for (size_t k = 0; k < actions.size(); ++k) {
        const size_t j = k % dim;
        const float v = actions[k];
        if (!(v >= a.low[j] && v <= a.high[j])) {
            fail(ErrorKind::invalid_argument, "demos action [", k / dim, "][", j, "] is ", v,
                 ", outside the env's bounds [", a.low[j], ", ", a.high[j],
                 "]; clip the demonstrations to the action space first");
        }
    }
}

}  // namespace pidail
