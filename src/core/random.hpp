// The library's seeded random numbers: xoshiro256** seeded through
// splitmix64. Both are fully specified bit-level algorithms, so a seed gives
// the same stream on every platform and compiler, unlike the distributions
// of <random>, whose outputs the standard leaves to each implementation.
#pragma once

#include <cstdint>

namespace pidail {

class Rng {
public:
    // A stream per (seed, stream) pair: restarts and workers each take their
    // own stream number, so their draws never depend on scheduling.
    explicit Rng(uint64_t seed, uint64_t stream = 0);

    uint64_t next();
    // Uniform in [0, 1) with 53 random bits.
    double uniform01();
    // Uniform in [0, bound), without modulo bias (Lemire's method); bound > 0.
    uint64_t below(uint64_t bound);

private:
    uint64_t s_[4];
};

// A standard normal draw by Box-Muller from two uniforms (one value per
// call; libm's log and cos, so the last bits may differ between platforms).
double standard_normal(Rng& rng);

// n standard normal draws, both of each Box-Muller pair used (half the
// uniforms and logarithms of n standard_normal calls; a stream of its own,
// not standard_normal's values).
void standard_normals(Rng& rng, float* out, int64_t n);
void standard_normals(Rng& rng, double* out, int64_t n);

}  // namespace pidail
