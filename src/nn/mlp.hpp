// A multilayer perceptron with runtime layer sizes and hand-written
// backward passes (no autograd): hidden layers y = act(W x + b) with tanh or
// ReLU, a linear output layer. A batch is a matrix with one sample per
// column, so every layer is one matrix product (Eigen, column-major).
// Parameters and gradients each live in one flat array, which is what the
// optimiser and the weight files see; the per-layer matrices are views into
// it. Templated on the scalar: float for training and inference, double for
// the finite-difference gradient checks.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "core/random.hpp"

namespace pidail {

enum class Activation { tanh, relu };

// Most parameters one network may hold: 2^27, 512 MiB of floats (training
// keeps about four times that, with the gradients and Adam's two moments).
// Layer widths alone (up to 65,536 each) would allow 4 x 10^9 per layer.
constexpr int64_t kMaxNetworkParameters = int64_t{1} << 27;

// Error(out_of_memory) naming the sizes when a network of `sizes` (input,
// hidden..., output) would hold more than kMaxNetworkParameters.
void check_network_size(const std::vector<int32_t>& sizes);

// Error(numeric) when a value in `parameters` is NaN or infinite: training
// diverged. `what` names the learner and the network for the message
// ("SQIL's Q-network"); the message names the first bad index and value.
void check_finite_parameters(const std::vector<float>& parameters, const char* what);

enum class Init { orthogonal, xavier, he, torch_linear };

template <class T>
class BasicMlp {
public:
    using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
    using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;
    using MatrixMap = Eigen::Map<Matrix>;
    using ConstMatrixMap = Eigen::Map<const Matrix>;
    using VectorMap = Eigen::Map<Vector>;
    using ConstVectorMap = Eigen::Map<const Vector>;

    BasicMlp() = default;
    // sizes: input, hidden..., output (at least 2 entries, each >= 1).
    // Error(invalid_argument) for anything else.
    BasicMlp(std::vector<int32_t> sizes, Activation activation);

    const std::vector<int32_t>& sizes() const { return sizes_; }
    Activation activation() const { return activation_; }
    int32_t inputs() const { return sizes_.front(); }
    int32_t outputs() const { return sizes_.back(); }
    int layers() const { return static_cast<int>(sizes_.size()) - 1; }
    int64_t parameter_count() const { return static_cast<int64_t>(params_.size()); }

    std::vector<T>& parameters() { return params_; }
    const std::vector<T>& parameters() const { return params_; }
    std::vector<T>& gradients() { return grads_; }
    const std::vector<T>& gradients() const { return grads_; }

    // Layer l's weights (sizes[l+1] x sizes[l]) and biases.
    MatrixMap weights(int l);
    ConstMatrixMap weights(int l) const;
    VectorMap biases(int l);
    ConstVectorMap biases(int l) const;

    // Fresh weights from `rng`; biases 0. Orthogonal (SB3's default): hidden
    // layers with gain sqrt(2), the output layer with `output_gain`; Xavier
    // (Glorot uniform) and He (normal, fan-in) ignore the gains. torch_linear
    // is torch.nn.Linear's own initialisation, which SB3's SAC keeps: weights
    // and biases uniform in +-1 / sqrt(fan-in) (no gains either).
    void initialise(Init init, Rng& rng, T output_gain);

    // Forward pass over a batch (inputs() x B); keeps what backward needs.
    const Matrix& forward(const Eigen::Ref<const Matrix>& x);
    // Given dL/d(output) for the last forward batch, sets gradients() to
    // dL/d(parameters) (overwriting) and returns dL/d(input) if asked.
    void backward(const Eigen::Ref<const Matrix>& d_output, Matrix* d_input = nullptr);
    // dL/d(input) alone, gradients() left as they were: what a loss needs
    // from a network it reads but does not train (SAC's actor from its
    // critics), at half the products of backward().
    void backward_input(const Eigen::Ref<const Matrix>& d_output, Matrix& d_input);

    // One sample, no allocation: `scratch` must hold scratch_size() values.
    void forward_one(const T* x, T* y, T* scratch) const;
    int64_t scratch_size() const;

private:
    void allocate();

    std::vector<int32_t> sizes_;
    Activation activation_ = Activation::tanh;
    std::vector<T> params_;
    std::vector<T> grads_;
    std::vector<int64_t> offsets_;  // per layer: where W starts; b follows W
    // The last forward batch: inputs, and each layer's activated outputs.
    std::vector<Matrix> activations_;
    Matrix delta_;
    std::vector<Matrix> back_;
};

using Mlp = BasicMlp<float>;

}  // namespace pidail
