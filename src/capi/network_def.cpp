#include "capi/network_def.hpp"

#include "capi/barrier.hpp"
#include "core/error.hpp"

namespace pidail::capi {

void write_network(pidail_network_def& n, const std::vector<int32_t>& hidden, Activation activation) {
    n.n_hidden = static_cast<int32_t>(hidden.size());
    for (size_t i = 0; i < hidden.size(); ++i) n.hidden[i] = hidden[i];
    n.activation = activation == Activation::tanh ? PIDAIL_ACTIVATION_TANH : PIDAIL_ACTIVATION_RELU;
}

void read_network(const pidail_network_def& n, const char* path, std::vector<int32_t>& hidden, Activation& activation) {
    if (n.n_hidden < 1 || n.n_hidden > 8) {
        fail(ErrorKind::invalid_argument, path, ".n_hidden is ", n.n_hidden, "; expected 1 .. 8");
    }
    for (int32_t i = 0; i < n.n_hidden; ++i) {
        if (n.hidden[i] < 1 || n.hidden[i] > (1 << 16)) {
            fail(ErrorKind::invalid_argument, path, ".hidden[", i, "] is ", n.hidden[i], "; expected 1 .. 65536");
        }
    }
    const int32_t a = enum_value(n.activation);
    switch (a) {
        case PIDAIL_ACTIVATION_TANH: activation = Activation::tanh; break;
        case PIDAIL_ACTIVATION_RELU: activation = Activation::relu; break;
        default:
            fail(ErrorKind::invalid_argument, path, ".activation is ", a,
                 "; expected PIDAIL_ACTIVATION_TANH or _RELU (0..1)");
    }
    hidden.assign(n.hidden, n.hidden + n.n_hidden);
}

}  // namespace pidail::capi
