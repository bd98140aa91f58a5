// Gymnasium's heuristic LunarLander controller (lunar_lander.heuristic), the
// same logic for the discrete and the continuous version: aim the angle at
// the pad, hover at a height that shrinks near it, cut the engines on
// touchdown.
#pragma once

#include "env/policy.hpp"

namespace pidail {

class LunarLanderExpert final : public Policy {
public:
    explicit LunarLanderExpert(bool continuous);
    void act(const float* obs, float* action) const override;
    int32_t act_discrete(const float* obs) const override;

private:
    // The heuristic's two corrections (Gymnasium's angle_todo and hover_todo),
    // from an observation.
    static void corrections(const float* s, double& angle_correction, double& hover_correction);
    bool continuous_;
};

}  // namespace pidail
