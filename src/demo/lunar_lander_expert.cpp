#include "demo/lunar_lander_expert.hpp"

#include <algorithm>
#include <cmath>

namespace pidail {

LunarLanderExpert::LunarLanderExpert(bool continuous)
    : Policy(8, continuous ? Space::box({-1.0f, -1.0f}, {1.0f, 1.0f}) : Space::discrete(4)), continuous_(continuous) {}

void LunarLanderExpert::corrections(const float* obs, double& angle_correction, double& hover_correction) {
    double s[8];
    for (int i = 0; i < 8; ++i) s[i] = static_cast<double>(obs[i]);
    double angle_targ = s[0] * 0.5 + s[2] * 1.0;  // point towards the centre
    angle_targ = std::clamp(angle_targ, -0.4, 0.4);
    const double hover_targ = 0.55 * std::fabs(s[0]);
    angle_correction = (angle_targ - s[4]) * 0.5 - s[5] * 1.0;
    hover_correction = (hover_targ - s[1]) * 0.5 - s[3] * 0.5;
    if (s[6] != 0.0 || s[7] != 0.0) {  // legs down: only soften the landing
        angle_correction = 0.0;
        hover_correction = -s[3] * 0.5;
    }
}

int32_t LunarLanderExpert::act_discrete(const float* obs) const {
    double angle_correction = 0.0;
    double hover_correction = 0.0;
    corrections(obs, angle_correction, hover_correction);
    if (hover_correction > std::fabs(angle_correction) && hover_correction > 0.05) return 2;  // main engine
    if (angle_correction < -0.05) return 3;                                                   // right engine
    if (angle_correction > 0.05) return 1;                                                    // left engine
    return 0;
}

void LunarLanderExpert::act(const float* obs, float* action) const {
    if (!continuous_) {
        action[0] = static_cast<float>(act_discrete(obs));
        return;
    }
    double angle_correction = 0.0;
    double hover_correction = 0.0;
    corrections(obs, angle_correction, hover_correction);
    action[0] = static_cast<float>(std::clamp(hover_correction * 20 - 1, -1.0, 1.0));
    action[1] = static_cast<float>(std::clamp(-angle_correction * 20, -1.0, 1.0));
}

}  // namespace pidail
