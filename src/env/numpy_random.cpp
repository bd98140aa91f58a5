#include "env/numpy_random.hpp"

#include <cmath>

namespace pidail {

namespace {

// numpy/random/bit_generator.pyx: the SeedSequence constants.
constexpr uint32_t kInitA = 0x43b0d7e5u;
constexpr uint32_t kMultA = 0x931e8875u;
constexpr uint32_t kInitB = 0x8b51f9ddu;
constexpr uint32_t kMultB = 0x58f38dedu;
constexpr uint32_t kMixMultL = 0xca01f9ddu;
constexpr uint32_t kMixMultR = 0x4973f715u;
constexpr int kXShift = 16;
constexpr int kPoolSize = 4;

uint32_t hashmix(uint32_t value, uint32_t& hash_const) {
    value ^= hash_const;
    hash_const *= kMultA;
    value *= hash_const;
    value ^= value >> kXShift;
    return value;
}

uint32_t mix(uint32_t x, uint32_t y) {
    uint32_t result = kMixMultL * x - kMixMultR * y;
    result ^= result >> kXShift;
    return result;
}

// The entropy pool of SeedSequence(seed), no spawn key.
std::vector<uint32_t> entropy_pool(uint64_t seed) {
    std::vector<uint32_t> entropy{static_cast<uint32_t>(seed)};
    if ((seed >> 32) != 0) entropy.push_back(static_cast<uint32_t>(seed >> 32));
    std::vector<uint32_t> pool(kPoolSize);
    uint32_t hash_const = kInitA;
    for (size_t i = 0; i < pool.size(); ++i) pool[i] = hashmix(i < entropy.size() ? entropy[i] : 0u, hash_const);
    for (size_t src = 0; src < pool.size(); ++src) {
        for (size_t dst = 0; dst < pool.size(); ++dst) {
            if (src != dst) pool[dst] = mix(pool[dst], hashmix(pool[src], hash_const));
        }
    }
    // Entropy beyond the pool size would be mixed in here; a uint64 seed
    // has at most two words.
    return pool;
}

constexpr unsigned __int128 kPcgMultiplier =
    (static_cast<unsigned __int128>(0x2360ED051FC65DA4ULL) << 64) | 0x4385DF649FCCF645ULL;

unsigned __int128 join(uint64_t high, uint64_t low) {
    return (static_cast<unsigned __int128>(high) << 64) | low;
}

// numpy's ziggurat for the standard normal (Marsaglia and Tsang, 2000, with
// 256 layers as in Julia's randn, whence numpy took it): layers of equal
// area kZigV under exp(-x^2/2), the base layer reaching kZigR with the tail
// beyond it. numpy's tables were generated from these two constants; the
// paper's v = 0.00492867323399 is this area truncated and gives tables a few
// parts in 1e12 off, so the full value is needed.
constexpr int kZigLayers = 256;
constexpr double kZigR = 3.6541528853610087963519472518;
constexpr double kZigInvR = 1.0 / kZigR;  // numpy's ziggurat_nor_inv_r, the same double
constexpr double kZigV = 0.0049286732339746519;
// Magnitudes are 52-bit integers; ki and wi are scaled to them.
constexpr double kZigScale = 4503599627370496.0;  // 2^52
// The layer where numpy's generating machine's exp() differed from glibc's:
// exp(-x^2/2) at that layer's edge lies 0.4965 ulp above a double, which
// glibc returns and numpy's table holds the double above. Each edge is
// computed from the next one out, so that ulp reaches layers 1-37 of all
// three tables and a seventh of all draws; it is reproduced, not fixed.
constexpr int kZigUlpLayer = 38;

struct ZigguratTables {
    // ki: magnitudes below which layer idx accepts at once (the ratio of the
    // next edge in to this one); wi: layer width per unit of magnitude; fi:
    // the density at the layer's edge.
    uint64_t ki[kZigLayers];
    double wi[kZigLayers];
    double fi[kZigLayers];
};

double gauss_pdf(double x) {
    return std::exp(-0.5 * x * x);
}

ZigguratTables build_ziggurat() {
    // x[j] is layer j's right edge: x[255] = r, inwards to x[1], x[0] = 0 at
    // the top. Each edge follows from the next one out, x(i) = f^-1(v / x(i+1)
    // + f(x(i+1))), with f^-1(y) = sqrt(-2 log y). np.round is half-to-even,
    // and so is nearbyint in the default rounding mode; ties do occur.
    double x[kZigLayers];
    ZigguratTables t{};
    x[kZigLayers - 1] = kZigR;
    t.fi[kZigLayers - 1] = gauss_pdf(kZigR);
    for (int j = kZigLayers - 2; j > 0; --j) {
        x[j] = std::sqrt(-2.0 * std::log(t.fi[j + 1] + kZigV / x[j + 1]));
        t.fi[j] = gauss_pdf(x[j]);
        if (j == kZigUlpLayer) t.fi[j] = std::nextafter(t.fi[j], 2.0);
    }
    x[0] = 0.0;
    t.fi[0] = 1.0;
    for (int j = 1; j < kZigLayers; ++j) {
        t.ki[j] = static_cast<uint64_t>(std::nearbyint(x[j - 1] / x[j] * kZigScale));
        t.wi[j] = x[j] / kZigScale;
    }
    // Layer 0 is the base strip plus the tail: a rectangle of area v whose
    // width is v / f(r).
    const double f_r = t.fi[kZigLayers - 1];
    t.ki[0] = static_cast<uint64_t>(std::nearbyint(kZigR * f_r / kZigV * kZigScale));
    t.wi[0] = kZigV / f_r / kZigScale;
    return t;
}

const ZigguratTables& ziggurat() {
    static const ZigguratTables tables = build_ziggurat();
    return tables;
}

}  // namespace

std::vector<uint64_t> seed_sequence_state(uint64_t seed, int words) {
    const std::vector<uint32_t> pool = entropy_pool(seed);
    std::vector<uint64_t> out(static_cast<size_t>(words));
    uint32_t hash_const = kInitB;
    for (int i = 0; i < 2 * words; ++i) {
        uint32_t value = pool[static_cast<size_t>(i) % pool.size()];
        value ^= hash_const;
        hash_const *= kMultB;
        value *= hash_const;
        value ^= value >> kXShift;
        // Pairs of 32-bit words viewed as little-endian uint64.
        out[static_cast<size_t>(i / 2)] |= static_cast<uint64_t>(value) << (32 * (i % 2));
    }
    return out;
}

NumpyPcg64::NumpyPcg64(uint64_t seed) {
    const std::vector<uint64_t> s = seed_sequence_state(seed, 4);
    // pcg64_set_seed: initstate = s0:s1, initseq = s2:s3; pcg64_srandom_r.
    const unsigned __int128 initstate = join(s[0], s[1]);
    const unsigned __int128 initseq = join(s[2], s[3]);
    state_ = 0;
    inc_ = (initseq << 1) | 1;
    state_ = state_ * kPcgMultiplier + inc_;
    state_ += initstate;
    state_ = state_ * kPcgMultiplier + inc_;
}

uint64_t NumpyPcg64::next_u64() {
    state_ = state_ * kPcgMultiplier + inc_;
    // XSL-RR: xor the halves, rotate right by the top six bits.
    const auto folded = static_cast<uint64_t>(state_ >> 64) ^ static_cast<uint64_t>(state_);
    const auto rot = static_cast<unsigned>(state_ >> 122);
    return (folded >> rot) | (folded << ((64u - rot) & 63u));
}

uint32_t NumpyPcg64::next_u32() {
    // numpy's pcg64_next32: the low half of a fresh draw now, the high
    // half kept for the next call.
    if (has_u32_) {
        has_u32_ = false;
        return buffered_u32_;
    }
    const uint64_t next = next_u64();
    has_u32_ = true;
    buffered_u32_ = static_cast<uint32_t>(next >> 32);
    return static_cast<uint32_t>(next);
}

double NumpyPcg64::next_double() {
    return static_cast<double>(next_u64() >> 11) * (1.0 / 9007199254740992.0);
}

double NumpyPcg64::uniform(double low, double high) {
    return low + (high - low) * next_double();
}

int64_t NumpyPcg64::integers(int64_t low, int64_t high) {
    // [low, high): numpy draws off + bounded(rng) with rng = high - 1 - low.
    const uint64_t range = static_cast<uint64_t>(high) - static_cast<uint64_t>(low) - 1u;
    uint64_t drawn = 0;
    if (range == 0) {
        drawn = 0;
    } else if (range <= 0xFFFFFFFFull) {
        if (range == 0xFFFFFFFFull) {
            drawn = next_u32();
        } else {
            // Lemire's multiply-and-reject on 32-bit draws.
            const auto excl = static_cast<uint32_t>(range + 1);
            uint64_t m = static_cast<uint64_t>(next_u32()) * excl;
            auto leftover = static_cast<uint32_t>(m);
            if (leftover < excl) {
                const uint32_t threshold = (0xFFFFFFFFu - static_cast<uint32_t>(range)) % excl;
                while (leftover < threshold) {
                    m = static_cast<uint64_t>(next_u32()) * excl;
                    leftover = static_cast<uint32_t>(m);
                }
            }
            drawn = m >> 32;
        }
    } else if (range == ~0ull) {
        drawn = next_u64();
    } else {
        const uint64_t excl = range + 1;
        unsigned __int128 m = static_cast<unsigned __int128>(next_u64()) * excl;
        auto leftover = static_cast<uint64_t>(m);
        if (leftover < excl) {
            const uint64_t threshold = (~0ull - range) % excl;
            while (leftover < threshold) {
                m = static_cast<unsigned __int128>(next_u64()) * excl;
                leftover = static_cast<uint64_t>(m);
            }
        }
        drawn = static_cast<uint64_t>(m >> 64);
    }
    return static_cast<int64_t>(static_cast<uint64_t>(low) + drawn);
}

double NumpyPcg64::standard_normal() {
    // numpy's random_standard_normal: the low 8 bits choose the layer, the
    // next one the sign, the 52 above it the magnitude.
    const ZigguratTables& z = ziggurat();
    for (;;) {
        const uint64_t r = next_u64();
        const auto idx = static_cast<size_t>(r & 0xffu);
        const bool negative = ((r >> 8) & 1u) != 0;
        const uint64_t rabs = (r >> 9) & 0x000fffffffffffffULL;
        double x = static_cast<double>(rabs) * z.wi[idx];
        if (negative) x = -x;
        if (rabs < z.ki[idx]) return x;  // inside the layer's rectangle: 99.3% of draws
        if (idx == 0) {
            // The tail beyond r (Marsaglia's method, on 1 - U so that log
            // never sees 0); its sign comes from another bit of the magnitude.
            for (;;) {
                const double xx = -kZigInvR * std::log1p(-next_double());
                const double yy = -std::log1p(-next_double());
                if (yy + yy > xx * xx) return ((rabs >> 8) & 1u) != 0 ? -(kZigR + xx) : kZigR + xx;
            }
        }
        // The wedge between the rectangle and the curve.
        if ((z.fi[idx - 1] - z.fi[idx]) * next_double() + z.fi[idx] < std::exp(-0.5 * x * x)) return x;
    }
}

NumpyPcg64::State NumpyPcg64::state() const {
    State s;
    s.state_high = static_cast<uint64_t>(state_ >> 64);
    s.state_low = static_cast<uint64_t>(state_);
    s.inc_high = static_cast<uint64_t>(inc_ >> 64);
    s.inc_low = static_cast<uint64_t>(inc_);
    s.has_u32 = has_u32_;
    s.buffered_u32 = buffered_u32_;
    return s;
}

void NumpyPcg64::set_state(const State& s) {
    state_ = join(s.state_high, s.state_low);
    inc_ = join(s.inc_high, s.inc_low);
    has_u32_ = s.has_u32;
    buffered_u32_ = s.buffered_u32;
}

}  // namespace pidail
