// Observation and action spaces, as Gymnasium describes them: Discrete(n)
// (actions 0 .. n-1) or Box(low, high) of `dim` float32 values.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pidail {

enum class SpaceKind { discrete, box };

struct Space {
    SpaceKind kind = SpaceKind::box;
    int32_t n = 0;                 // discrete: number of actions
    int32_t dim = 0;               // box: number of values (discrete: 1)
    std::vector<float> low, high;  // box: dim bounds each (may be infinite)

    static Space discrete(int32_t n);
    static Space box(std::vector<float> low, std::vector<float> high);

    // Values per element: dim for a box, 1 for discrete.
    int32_t size() const { return kind == SpaceKind::box ? dim : 1; }

    // Whether a box value lies within its bounds (and is not NaN).
    bool contains(const float* value) const;

    // "Discrete(2)" or "Box(4)", for messages.
    std::string describe() const;
};

// Throws Error(invalid_argument) naming `name` for a space that cannot be
// (n or dim < 1, bounds of the wrong length, NaN, low > high).
void check_space(const Space& space, const char* name);

}  // namespace pidail
