#include "nn/mlp.hpp"

#include <Eigen/QR>

#include <cmath>
#include <type_traits>

#include "core/error.hpp"
#include "nn/fast_math.hpp"
#include "nn/gemm.hpp"

namespace pidail {

namespace {

// In place on contiguous values. Float networks use the vectorised tanh
// (built per ISA); double ones (the gradient checks) Eigen's.
template <class T>
void activate_values(Activation a, T* z, int64_t n) {
    Eigen::Map<Eigen::Array<T, Eigen::Dynamic, 1>> v(z, n);
    if (a == Activation::relu) {
        v = v.max(T(0));
    } else if constexpr (std::is_same_v<T, float>) {
        fast_tanh(z, n);
    } else {
        v = v.tanh();
    }
}

// A layer's product plus its biases, activated unless it is the output
// layer, in place: one fused pass for float networks.
template <class T>
void add_bias_and_activate(Activation a, bool activate, const T* bias, typename BasicMlp<T>::Matrix& y) {
    if constexpr (std::is_same_v<T, float>) {
        if (!activate) {
            add_bias(y.data(), bias, y.rows(), y.cols());
        } else if (a == Activation::tanh) {
            add_bias_tanh(y.data(), bias, y.rows(), y.cols());
        } else {
            add_bias_relu(y.data(), bias, y.rows(), y.cols());
        }
    } else {
        y.colwise() += Eigen::Map<const typename BasicMlp<T>::Vector>(bias, y.rows());
        if (activate) activate_values<T>(a, y.data(), y.size());
    }
}

template <class T>
void bias_gradient(const typename BasicMlp<T>::Matrix& delta, T* db) {
    if constexpr (std::is_same_v<T, float>) {
        row_sums(delta.data(), delta.rows(), delta.cols(), db);
    } else {
        Eigen::Map<typename BasicMlp<T>::Vector>(db, delta.rows()) = delta.rowwise().sum();
    }
}

// Multiplies the gradient by the activation's derivative, from the
// activated values (tanh' = 1 - y^2, relu' = [y > 0]).
template <class T>
void activation_backward(Activation a, const typename BasicMlp<T>::Matrix& y, typename BasicMlp<T>::Matrix& g) {
    if constexpr (std::is_same_v<T, float>) {
        if (a == Activation::tanh) {
            tanh_backward(y.data(), g.data(), g.size());
        } else {
            relu_backward(y.data(), g.data(), g.size());
        }
    } else if (a == Activation::tanh) {
        g.array() *= T(1) - y.array().square();
    } else {
        g.array() *= (y.array() > T(0)).template cast<T>();
    }
}

}  // namespace

void check_network_size(const std::vector<int32_t>& sizes) {
    int64_t total = 0;
    std::string shape;
    for (size_t l = 0; l < sizes.size(); ++l) {
        shape += (l == 0 ? "" : " x ") + std::to_string(sizes[l]);
        if (l > 0) total += static_cast<int64_t>(sizes[l]) * (static_cast<int64_t>(sizes[l - 1]) + 1);
    }
    if (total > kMaxNetworkParameters) {
        fail(ErrorKind::out_of_memory, "a network of ", shape, " holds ", total, " parameters; at most ",
             kMaxNetworkParameters, " (2^27) are allowed");
    }
}

void check_finite_parameters(const std::vector<float>& parameters, const char* what) {
    for (size_t i = 0; i < parameters.size(); ++i) {
        if (!std::isfinite(parameters[i])) {
            fail(ErrorKind::numeric, what, " diverged: parameter ", i, " of ", parameters.size(), " is ", parameters[i],
                 " (a smaller learning rate or gradient-norm clip usually helps)");
        }
    }
}

template <class T>
BasicMlp<T>::BasicMlp(std::vector<int32_t> sizes, Activation activation)
    : sizes_(std::move(sizes)), activation_(activation) {
    if (sizes_.size() < 2) fail(ErrorKind::invalid_argument, "a network needs an input and an output size");
    constexpr int32_t kMaxWidth = 1 << 16;
    for (size_t i = 0; i < sizes_.size(); ++i) {
        if (sizes_[i] < 1 || sizes_[i] > kMaxWidth) {
            fail(ErrorKind::invalid_argument, "layer size ", i, " is ", sizes_[i], "; expected 1 .. ", kMaxWidth);
        }
    }
    check_network_size(sizes_);
    allocate();
}

template <class T>
void BasicMlp<T>::allocate() {
    offsets_.clear();
    int64_t total = 0;
    for (int l = 0; l < layers(); ++l) {
        offsets_.push_back(total);
        total += static_cast<int64_t>(sizes_[static_cast<size_t>(l) + 1]) * (sizes_[static_cast<size_t>(l)] + 1);
    }
    params_.assign(static_cast<size_t>(total), T(0));
    grads_.assign(static_cast<size_t>(total), T(0));
}

template <class T>
typename BasicMlp<T>::MatrixMap BasicMlp<T>::weights(int l) {
    return MatrixMap(params_.data() + offsets_[static_cast<size_t>(l)], sizes_[static_cast<size_t>(l) + 1],
                     sizes_[static_cast<size_t>(l)]);
}

template <class T>
typename BasicMlp<T>::ConstMatrixMap BasicMlp<T>::weights(int l) const {
    return ConstMatrixMap(params_.data() + offsets_[static_cast<size_t>(l)], sizes_[static_cast<size_t>(l) + 1],
                          sizes_[static_cast<size_t>(l)]);
}

template <class T>
typename BasicMlp<T>::VectorMap BasicMlp<T>::biases(int l) {
    const int64_t out = sizes_[static_cast<size_t>(l) + 1];
    return VectorMap(params_.data() + offsets_[static_cast<size_t>(l)] + out * sizes_[static_cast<size_t>(l)], out);
}

template <class T>
typename BasicMlp<T>::ConstVectorMap BasicMlp<T>::biases(int l) const {
    const int64_t out = sizes_[static_cast<size_t>(l) + 1];
    return ConstVectorMap(params_.data() + offsets_[static_cast<size_t>(l)] + out * sizes_[static_cast<size_t>(l)],
                          out);
}

template <class T>
void BasicMlp<T>::initialise(Init init, Rng& rng, T output_gain) {
    for (int l = 0; l < layers(); ++l) {
        const int64_t out = sizes_[static_cast<size_t>(l) + 1];
        const int64_t in = sizes_[static_cast<size_t>(l)];
        MatrixMap w = weights(l);
        biases(l).setZero();
        if (init == Init::xavier) {
            const double bound = std::sqrt(6.0 / static_cast<double>(in + out));
            for (int64_t j = 0; j < in; ++j) {
                for (int64_t i = 0; i < out; ++i) w(i, j) = static_cast<T>(bound * (2.0 * rng.uniform01() - 1.0));
            }
            continue;
        }
        if (init == Init::torch_linear) {
            // kaiming_uniform_(a = sqrt(5)) gives the weights' bound 1 / sqrt(fan-in), and the bias
            // takes the same bound.
            const double bound = 1.0 / std::sqrt(static_cast<double>(in));
            for (int64_t j = 0; j < in; ++j) {
                for (int64_t i = 0; i < out; ++i) w(i, j) = static_cast<T>(bound * (2.0 * rng.uniform01() - 1.0));
            }
            VectorMap b = biases(l);
            for (int64_t i = 0; i < out; ++i) b(i) = static_cast<T>(bound * (2.0 * rng.uniform01() - 1.0));
            continue;
        }
        if (init == Init::he) {
            const double sd = std::sqrt(2.0 / static_cast<double>(in));
            for (int64_t j = 0; j < in; ++j) {
                for (int64_t i = 0; i < out; ++i) w(i, j) = static_cast<T>(sd * standard_normal(rng));
            }
            continue;
        }
        // Orthogonal, as torch.nn.init.orthogonal_: QR of a Gaussian matrix
        // of the taller shape, signs fixed by R's diagonal, transposed if wide.
        const int64_t rows = std::max(out, in);
        const int64_t cols = std::min(out, in);
        Eigen::MatrixXd g(rows, cols);
        for (int64_t j = 0; j < cols; ++j) {
            for (int64_t i = 0; i < rows; ++i) g(i, j) = standard_normal(rng);
        }
        const Eigen::HouseholderQR<Eigen::MatrixXd> qr(g);
        Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(rows, cols);
        const Eigen::MatrixXd r = qr.matrixQR().topRows(cols).template triangularView<Eigen::Upper>();
        for (int64_t j = 0; j < cols; ++j) {
            if (r(j, j) < 0) q.col(j) = -q.col(j);
        }
        const double gain = l + 1 == layers() ? static_cast<double>(output_gain) : std::sqrt(2.0);
        if (out >= in) {
            w = (gain * q).template cast<T>();
        } else {
            w = (gain * q.transpose()).template cast<T>();
        }
    }
}

template <class T>
const typename BasicMlp<T>::Matrix& BasicMlp<T>::forward(const Eigen::Ref<const Matrix>& x) {
    if (x.rows() != inputs()) {
        fail(ErrorKind::shape, "the batch has ", x.rows(), " features but the network takes ", inputs());
    }
    activations_.resize(static_cast<size_t>(layers()) + 1);
    activations_[0] = x;
    for (int l = 0; l < layers(); ++l) {
        const Matrix& in = activations_[static_cast<size_t>(l)];
        Matrix& y = activations_[static_cast<size_t>(l) + 1];
        const int64_t out = sizes_[static_cast<size_t>(l) + 1];
        y.resize(out, in.cols());
        gemm(false, false, {out, in.cols(), in.rows()}, weights(l).data(), out, in.data(), in.rows(), T(0), y.data(),
             out);
        add_bias_and_activate<T>(activation_, l + 1 < layers(), biases(l).data(), y);
    }
    return activations_.back();
}

template <class T>
void BasicMlp<T>::backward(const Eigen::Ref<const Matrix>& d_output, Matrix* d_input) {
    if (activations_.empty() || d_output.rows() != outputs() || d_output.cols() != activations_.back().cols()) {
        fail(ErrorKind::state, "backward needs the gradient of the last forward batch's outputs");
    }
    delta_ = d_output;
    back_.resize(2);
    for (int l = layers() - 1; l >= 0; --l) {
        const Matrix& in = activations_[static_cast<size_t>(l)];
        MatrixMap dw(grads_.data() + offsets_[static_cast<size_t>(l)], sizes_[static_cast<size_t>(l) + 1],
                     sizes_[static_cast<size_t>(l)]);
        VectorMap db(grads_.data() + offsets_[static_cast<size_t>(l)] + dw.size(), dw.rows());
        const int64_t out = dw.rows();
        const int64_t batch = delta_.cols();
        gemm(false, true, {out, in.rows(), batch}, delta_.data(), out, in.data(), in.rows(), T(0), dw.data(), out);
        bias_gradient<T>(delta_, db.data());
        if (l == 0 && d_input == nullptr) break;
        // Into a kept buffer: no allocation per step once sizes settle.
        Matrix& back = back_[static_cast<size_t>(l % 2)];
        back.resize(in.rows(), batch);
        gemm(true, false, {in.rows(), batch, out}, weights(l).data(), out, delta_.data(), out, T(0), back.data(),
             in.rows());
        if (l > 0) activation_backward<T>(activation_, in, back);
        if (l == 0) {
            *d_input = back;
        } else {
            delta_.swap(back);
        }
    }
}

template <class T>
void BasicMlp<T>::backward_input(const Eigen::Ref<const Matrix>& d_output, Matrix& d_input) {
    if (activations_.empty() || d_output.rows() != outputs() || d_output.cols() != activations_.back().cols()) {
        fail(ErrorKind::state, "backward_input needs the gradient of the last forward batch's outputs");
    }
    delta_ = d_output;
    back_.resize(2);
    for (int l = layers() - 1; l >= 0; --l) {
        const Matrix& in = activations_[static_cast<size_t>(l)];
        const int64_t out = sizes_[static_cast<size_t>(l) + 1];
        const int64_t batch = delta_.cols();
        Matrix& back = l == 0 ? d_input : back_[static_cast<size_t>(l % 2)];
        back.resize(in.rows(), batch);
        gemm(true, false, {in.rows(), batch, out}, weights(l).data(), out, delta_.data(), out, T(0), back.data(),
             in.rows());
        if (l > 0) {
            activation_backward<T>(activation_, in, back);
            delta_.swap(back);
        }
    }
}

template <class T>
int64_t BasicMlp<T>::scratch_size() const {
    int64_t widest = 0;
    for (const int32_t s : sizes_) widest = std::max<int64_t>(widest, s);
    return 2 * widest;
}

template <class T>
void BasicMlp<T>::forward_one(const T* x, T* y, T* scratch) const {
    const int64_t widest = scratch_size() / 2;
    T* a = scratch;
    T* b = scratch + widest;
    const T* in = x;
    for (int l = 0; l < layers(); ++l) {
        const int64_t out = sizes_[static_cast<size_t>(l) + 1];
        T* dst = l + 1 == layers() ? y : (l % 2 == 0 ? a : b);
        Eigen::Map<Vector> o(dst, out);
        o.noalias() = weights(l) * ConstVectorMap(in, sizes_[static_cast<size_t>(l)]);
        o += biases(l);
        if (l + 1 < layers()) activate_values<T>(activation_, dst, out);
        in = dst;
    }
}

template class BasicMlp<float>;
template class BasicMlp<double>;

}  // namespace pidail
