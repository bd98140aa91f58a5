#include "env/space.hpp"

#include <cmath>
#include <utility>

#include "core/error.hpp"

namespace pidail {

Space Space::discrete(int32_t n) {
    Space s;
    s.kind = SpaceKind::discrete;
    s.n = n;
    s.dim = 1;
    return s;
}

Space Space::box(std::vector<float> low, std::vector<float> high) {
    Space s;
    s.kind = SpaceKind::box;
    s.dim = static_cast<int32_t>(low.size());
    s.low = std::move(low);
    s.high = std::move(high);
    return s;
}

bool Space::contains(const float* value) const {
    if (kind == SpaceKind::discrete) {
        // In range first, so that the conversion below is defined.
        if (!(value[0] >= 0.0f && value[0] < static_cast<float>(n))) return false;
        return static_cast<float>(static_cast<int32_t>(value[0])) == value[0];
    }
    for (int32_t j = 0; j < dim; ++j) {
        if (!(value[j] >= low[static_cast<size_t>(j)] && value[j] <= high[static_cast<size_t>(j)])) return false;
    }
    return true;
}

std::string Space::describe() const {
    return kind == SpaceKind::discrete ? message("Discrete(", n, ")") : message("Box(", dim, ")");
}

void check_space(const Space& s, const char* name) {
    if (s.kind == SpaceKind::discrete) {
        if (s.n < 1) fail(ErrorKind::invalid_argument, name, ".n is ", s.n, "; a discrete space needs n >= 1");
        return;
    }
    if (s.dim < 1) fail(ErrorKind::invalid_argument, name, ".dim is ", s.dim, "; a box needs dim >= 1");
    if (s.low.size() != static_cast<size_t>(s.dim) || s.high.size() != static_cast<size_t>(s.dim)) {
        fail(ErrorKind::invalid_argument, name, " has ", s.low.size(), " low and ", s.high.size(),
             " high bounds for dim ", s.dim);
    }
    for (int32_t j = 0; j < s.dim; ++j) {
        const float lo = s.low[static_cast<size_t>(j)];
        const float hi = s.high[static_cast<size_t>(j)];
        if (std::isnan(lo) || std::isnan(hi) || lo > hi) {
            fail(ErrorKind::invalid_argument, name, " bounds [", j, "] are [", lo, ", ", hi,
                 "]; expected low <= high, no NaN");
        }
    }
}

}  // namespace pidail
