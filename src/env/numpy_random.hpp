// numpy's default random stream, reproduced bit for bit: what
// gymnasium's reset(seed=s) draws from (np.random.Generator(PCG64(
// SeedSequence(s)))). Built-in environments use it so that a seed gives
// Gymnasium's initial states, terrain and pushes exactly.
//
// SeedSequence: numpy's entropy pool of four 32-bit words (hashmix/mix with
// its published constants) and generate_state; PCG64: the 128-bit LCG with
// multiplier 0x2360ED051FC65DA44385DF649FCCF645 and the XSL-RR output;
// Generator.random / uniform / integers as numpy 1.24 computes them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pidail {

// SeedSequence(entropy).generate_state(words, np.uint64) for an integer seed
// (its 32-bit words, least significant first, as numpy splits it).
std::vector<uint64_t> seed_sequence_state(uint64_t seed, int words);

class NumpyPcg64 {
public:
    // np.random.Generator(np.random.PCG64(np.random.SeedSequence(seed))).
    explicit NumpyPcg64(uint64_t seed = 0);

    uint64_t next_u64();
    // numpy's next_uint32: half of a 64-bit draw, the other half buffered.
    uint32_t next_u32();
    // Generator.random(): (next >> 11) * 2^-53, in [0, 1).
    double next_double();
    // Generator.uniform(low, high): low + (high - low) * random().
    double uniform(double low, double high);
    // Generator.integers(low, high) (high exclusive, int64 dtype): numpy's
    // masked-Lemire bounded draw of a 64-bit range.
    int64_t integers(int64_t low, int64_t high);

    // The generator's whole state, for get_state / set_state.
    struct State {
        uint64_t state_high = 0, state_low = 0, inc_high = 0, inc_low = 0;
        bool has_u32 = false;
        uint32_t buffered_u32 = 0;
    };
    State state() const;
    void set_state(const State& s);

private:
    unsigned __int128 state_ = 0;
    unsigned __int128 inc_ = 0;
    bool has_u32_ = false;
    uint32_t buffered_u32_ = 0;
};

}  // namespace pidail
