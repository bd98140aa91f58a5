// The four robots of Gymnasium's v5 locomotion tasks, from the geometry of
// their MuJoCo models (hopper.xml, walker2d_v5.xml, half_cheetah.xml,
// ant.xml): bodies, capsules, joints, ranges, gears, damping, armature,
// stiffness, friction and margins, and each model's timestep and frame skip.
#pragma once

#include "env/legged/robot_spec.hpp"

namespace pidail::legged {

RobotSpec hopper_spec();
RobotSpec walker2d_spec();
RobotSpec half_cheetah_spec();
RobotSpec ant_spec();

}  // namespace pidail::legged
