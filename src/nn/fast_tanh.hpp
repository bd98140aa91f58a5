// tanh (and the activations' backward steps) over arrays of floats, vectorised (compiled for AVX-512, AVX2 and
// the baseline, chosen at load time): the network's activation is a third
// of a small network's training step, and Eigen's own tanh is built for
// the baseline ISA only. Accurate to a few float ulps (tests compare it
// with std::tanh over [-10, 10]); tanh(+-inf) = +-1, NaN stays NaN.
#pragma once

#include <cstdint>

namespace pidail {

void fast_tanh(float* values, int64_t count);

// The activations' backward step in place: grad *= 1 - y^2 (tanh) or
// grad *= [y > 0] (ReLU), from the activated values y. Same ISA clones.
void tanh_backward(const float* y, float* grad, int64_t count);
void relu_backward(const float* y, float* grad, int64_t count);

}  // namespace pidail
