// splitmix64 for the benchmarks' data: a tiny portable generator, so the
// data is the same with every standard library (std::normal_distribution is
// not) and the Python comparison scripts can describe it.
#pragma once

#include <cmath>
#include <cstdint>

namespace pidail::bench {

struct SplitMix {
    uint64_t state;
    uint64_t next() {
        uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }       // [0, 1)
    float uniform_float() { return static_cast<float>(next() >> 40) * 0x1.0p-24f; }  // [0, 1)
    double normal() {                                                                // Box-Muller, one value per call
        const double u1 = 1.0 - uniform();                                           // (0, 1]
        const double u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
    }
};

}  // namespace pidail::bench
