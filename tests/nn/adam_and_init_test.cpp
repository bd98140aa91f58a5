// Adam against a computation by hand, gradient clipping, and the three
// initialisations' defining properties.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../data/expect_pidail_error.hpp"
#include "core/random.hpp"
#include "nn/adam.hpp"
#include "nn/mlp.hpp"

namespace pidail {
namespace {

TEST(Adam, TwoStepsMatchTheFormulaByHand) {
    AdamOptions o;
    o.learning_rate = 0.1;
    o.weight_decay = 0.5;
    BasicAdam<double> adam(2, o);
    std::vector<double> p{1.0, -2.0};
    std::vector<double> g{0.5, 0.25};
    adam.step(p, g);
    // Step 1: g' = g + 0.5 p = (1.0, -0.75); m = 0.1 g', v = 0.001 g'^2;
    // m_hat = g', v_hat = g'^2, so p -= 0.1 * g' / (|g'| + 1e-8).
    EXPECT_NEAR(p[0], 1.0 - 0.1 * 1.0 / (1.0 + 1e-8), 1e-12);
    EXPECT_NEAR(p[1], -2.0 + 0.1 * 0.75 / (0.75 + 1e-8), 1e-12);
    const double p0 = p[0];
    g = {0.5, 0.25};
    adam.step(p, g);
    // Step 2 for p[0]: g' = 0.5 + 0.5 p0; m = 0.9 m1 + 0.1 g'; v = 0.999 v1 + 0.001 g'^2.
    const double g2 = 0.5 + 0.5 * p0;
    const double m = 0.9 * 0.1 * 1.0 + 0.1 * g2;
    const double v = 0.999 * 0.001 * 1.0 + 0.001 * g2 * g2;
    const double expected = p0 - (0.1 / (1 - 0.81)) * m / (std::sqrt(v) / std::sqrt(1 - 0.999 * 0.999) + 1e-8);
    EXPECT_NEAR(p[0], expected, 1e-12);
    EXPECT_EQ(adam.steps(), 2);
}

TEST(Adam, ClipsTheGlobalGradientNorm) {
    AdamOptions o;
    o.max_grad_norm = 1.0;
    BasicAdam<double> adam(2, o);
    std::vector<double> p{0.0, 0.0};
    std::vector<double> g{3.0, 4.0};  // norm 5
    adam.step(p, g);
    EXPECT_NEAR(g[0], 3.0 / (5.0 + 1e-6), 1e-12);
    EXPECT_NEAR(g[1], 4.0 / (5.0 + 1e-6), 1e-12);
    std::vector<double> small{0.3, 0.4};  // norm 0.5: untouched
    adam.step(p, small);
    EXPECT_EQ(small[0], 0.3);
}

TEST(Init, OrthogonalXavierAndHe) {
    Rng rng(1, 0);
    BasicMlp<double> net({6, 10, 4}, Activation::tanh);
    net.initialise(Init::orthogonal, rng, 0.01);
    // Tall 10 x 6: orthonormal columns times sqrt(2); wide 4 x 10: rows times 0.01.
    const Eigen::MatrixXd w0 = net.weights(0);
    EXPECT_TRUE((w0.transpose() * w0).isApprox(2.0 * Eigen::MatrixXd::Identity(6, 6), 1e-12));
    const Eigen::MatrixXd w1 = net.weights(1);
    EXPECT_TRUE((w1 * w1.transpose()).isApprox(1e-4 * Eigen::MatrixXd::Identity(4, 4), 1e-12));
    EXPECT_EQ(net.biases(0).squaredNorm(), 0.0);

    BasicMlp<double> wide({400, 300, 2}, Activation::relu);
    wide.initialise(Init::xavier, rng, 1.0);
    const double bound = std::sqrt(6.0 / 700.0);
    EXPECT_LE(wide.weights(0).cwiseAbs().maxCoeff(), bound);
    EXPECT_NEAR(wide.weights(0).array().square().mean(), bound * bound / 3.0, 0.02 * bound * bound);
    wide.initialise(Init::he, rng, 1.0);
    EXPECT_NEAR(wide.weights(0).array().square().mean(), 2.0 / 400.0, 0.02 * 2.0 / 400.0);
    // The same seed gives the same weights.
    Rng a(9, 0);
    Rng b(9, 0);
    BasicMlp<double> n1({3, 5, 2}, Activation::tanh);
    BasicMlp<double> n2({3, 5, 2}, Activation::tanh);
    n1.initialise(Init::orthogonal, a, 1.0);
    n2.initialise(Init::orthogonal, b, 1.0);
    EXPECT_EQ(n1.parameters(), n2.parameters());
}

// Widths up to 65,536 each could still ask for billions of parameters: the
// network is refused by its size before anything is allocated.
TEST(Mlp, ANetworkPastTheParameterLimitIsRefused) {
    EXPECT_PIDAIL_ERROR(ErrorKind::out_of_memory, "a network of 4 x 65536 x 65536 x 2 holds 4295491586 parameters",
                        Mlp({4, 65536, 65536, 2}, Activation::relu));
    EXPECT_NO_THROW(check_network_size({8191, 16384}));  // 16,384 x 8,192 = 2^27 exactly
    EXPECT_PIDAIL_ERROR(ErrorKind::out_of_memory, "at most 134217728 (2^27)", check_network_size({8192, 16384}));
}

// torch.nn.Linear's initialisation: weights and biases uniform in
// +-1 / sqrt(fan-in), so their variance is 1 / (3 fan-in).
TEST(Init, TorchLinear) {
    Rng rng(3, 0);
    BasicMlp<double> net({400, 300, 2}, Activation::relu);
    net.initialise(Init::torch_linear, rng, 5.0);  // the gain is ignored
    const double bound0 = 1.0 / std::sqrt(400.0);
    EXPECT_LE(net.weights(0).cwiseAbs().maxCoeff(), bound0);
    EXPECT_NEAR(net.weights(0).array().square().mean(), bound0 * bound0 / 3.0, 0.02 * bound0 * bound0);
    EXPECT_LE(net.biases(0).cwiseAbs().maxCoeff(), bound0);
    EXPECT_GT(net.biases(0).cwiseAbs().maxCoeff(), 0.9 * bound0);  // biases drawn too, not 0
    const double bound1 = 1.0 / std::sqrt(300.0);
    EXPECT_LE(net.weights(1).cwiseAbs().maxCoeff(), bound1);
    EXPECT_GT(net.weights(1).cwiseAbs().maxCoeff(), 0.9 * bound1);
}

TEST(Mlp, BatchAndSingleForwardAgree) {
    Rng rng(2, 0);
    Mlp net({8, 64, 64, 4}, Activation::tanh);
    net.initialise(Init::orthogonal, rng, 0.01f);
    Eigen::MatrixXf x = Eigen::MatrixXf::Random(8, 3);
    const Eigen::MatrixXf y = net.forward(x);
    std::vector<float> scratch(static_cast<size_t>(net.scratch_size()));
    for (int j = 0; j < 3; ++j) {
        float out[4];
        net.forward_one(x.col(j).data(), out, scratch.data());
        for (int i = 0; i < 4; ++i) EXPECT_NEAR(out[i], y(i, j), 1e-6f);
    }
}

}  // namespace
}  // namespace pidail
