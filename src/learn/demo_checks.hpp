// What a learner that acts in an env checks of the demonstrations it
// imitates: that there are some, that they have the env's spaces, and that
// continuous actions lie within the env's bounds — a policy squashed into
// the bounds can never take the others, and a discriminator would tell
// them from the generator's by that alone.
#pragma once

#include <string>

#include "data/dataset.hpp"
#include "env/env.hpp"

namespace pidail {

// Error(invalid_argument) for no demonstrations (`learner` names who needs
// them) or a box action outside the bounds (its row, column and value);
// Error(shape) for other spaces than the env's.
void check_demos_fit(const Env& env, const Dataset& demos, const std::string& learner);

}  // namespace pidail
