#include "core/random.hpp"

#include <cmath>

namespace pidail {
namespace {

uint64_t splitmix64(uint64_t& state) {
    uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

uint64_t rotl(uint64_t x, int k) {
    return (x << k) | (x >> (64 - k));
}

}  // namespace

Rng::Rng(uint64_t seed, uint64_t stream) {
    // Mixing the stream number in through a second splitmix step keeps
    // (seed, 1) and (seed + 1, 0) unrelated.
    uint64_t state = seed;
    uint64_t mixed = splitmix64(state) ^ (stream * 0xd1b54a32d192ed03ULL);
    for (uint64_t& word : s_) word = splitmix64(mixed);
}

uint64_t Rng::next() {
    const uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
}

double Rng::uniform01() {
    return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

uint64_t Rng::below(uint64_t bound) {
    // Multiply-and-reject: the high word of a 128-bit product is uniform once
    // the low word is outside the short first interval.
    unsigned __int128 product = static_cast<unsigned __int128>(next()) * bound;
    auto low = static_cast<uint64_t>(product);
    if (low < bound) {
        const uint64_t threshold = (0 - bound) % bound;
        while (low < threshold) {
            product = static_cast<unsigned __int128>(next()) * bound;
            low = static_cast<uint64_t>(product);
        }
    }
    return static_cast<uint64_t>(product >> 64);
}

double standard_normal(Rng& rng) {
    const double u1 = 1.0 - rng.uniform01();  // in (0, 1]: log is finite
    const double u2 = rng.uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

namespace {

template <class T>
void fill_normals(Rng& rng, T* out, int64_t n) {
    for (int64_t i = 0; i < n; i += 2) {
        const double u1 = 1.0 - rng.uniform01();
        const double u2 = rng.uniform01();
        const double r = std::sqrt(-2.0 * std::log(u1));
        const double angle = 6.283185307179586 * u2;
        out[i] = static_cast<T>(r * std::cos(angle));
        if (i + 1 < n) out[i + 1] = static_cast<T>(r * std::sin(angle));
    }
}

}  // namespace

void standard_normals(Rng& rng, float* out, int64_t n) {
    fill_normals(rng, out, n);
}

void standard_normals(Rng& rng, double* out, int64_t n) {
    fill_normals(rng, out, n);
}

}  // namespace pidail
