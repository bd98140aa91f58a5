// Vectorised float math over arrays, compiled for AVX-512, AVX2 and the
// baseline and chosen at load time (Eigen's own tanh and exp are built for
// the baseline ISA only): the activation and the softmax are a third of a
// small network's training step.
#pragma once

#include <cstdint>

namespace pidail {

// tanh in place, within a few float ulps (tests compare it with std::tanh
// over [-10, 10]); tanh(+-inf) = +-1, NaN stays NaN.
void fast_tanh(float* values, int64_t count);

// exp in place for values <= 0 (a softmax's shifted logits), within a few
// ulps; below -88 the result is 0.
void fast_exp_nonpositive(float* values, int64_t count);

// A layer's output y (rows x cols, column-major, one sample per column)
// plus the biases (rows values) in place, then tanh, ReLU or nothing: one
// pass over the batch instead of two.
void add_bias(float* y, const float* bias, int64_t rows, int64_t cols);
void add_bias_tanh(float* y, const float* bias, int64_t rows, int64_t cols);
void add_bias_relu(float* y, const float* bias, int64_t rows, int64_t cols);

// out[i] = the sum of row i of m (rows x cols, column-major), summed over
// the columns in order: the biases' gradient.
void row_sums(const float* m, int64_t rows, int64_t cols, float* out);

// The activations' backward step in place: grad *= 1 - y^2 (tanh) or
// grad *= [y > 0] (ReLU), from the activated values y. Same ISA clones.
void tanh_backward(const float* y, float* grad, int64_t count);
void relu_backward(const float* y, float* grad, int64_t count);

}  // namespace pidail
