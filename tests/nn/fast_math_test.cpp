// The vectorised float kernels against the standard library and plain
// loops, and the float network against the double one it must agree with.
#include "nn/fast_math.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/random.hpp"
#include "nn/mlp.hpp"

namespace pidail {
namespace {

TEST(FastTanh, WithinAFewUlpsOfStdTanhOverMinusTenToTen) {
    std::vector<float> x;
    for (int i = -200000; i <= 200000; ++i) x.push_back(static_cast<float>(i) * 5e-5f);  // [-10, 10]
    x.push_back(1e-30f);
    x.push_back(-3e-8f);
    x.push_back(0.125f);
    x.push_back(std::nextafter(0.125f, 0.0f));
    std::vector<float> y = x;
    fast_tanh(y.data(), static_cast<int64_t>(y.size()));
    double worst = 0.0;
    for (size_t i = 0; i < x.size(); ++i) {
        const double want = std::tanh(static_cast<double>(x[i]));
        const double err = std::fabs(static_cast<double>(y[i]) - want) / std::max(std::fabs(want), 1e-30);
        worst = std::max(worst, err);
    }
    EXPECT_LT(worst, 6e-7) << "largest relative error";
    float special[5] = {0.0f, -0.0f, std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                        std::numeric_limits<float>::quiet_NaN()};
    fast_tanh(special, 5);
    EXPECT_EQ(special[0], 0.0f);
    EXPECT_TRUE(std::signbit(special[1]));
    EXPECT_EQ(special[2], 1.0f);
    EXPECT_EQ(special[3], -1.0f);
    EXPECT_TRUE(std::isnan(special[4]));
}

TEST(FastExp, WithinTwoUlpsOfStdExpDownToMinus87) {
    std::vector<float> x;
    for (int i = 0; i <= 870000; ++i) x.push_back(static_cast<float>(i) * -1e-4f);  // [-87, 0]
    x.push_back(-1e-30f);
    std::vector<float> y = x;
    fast_exp_nonpositive(y.data(), static_cast<int64_t>(y.size()));
    double worst = 0.0;
    for (size_t i = 0; i < x.size(); ++i) {
        const double want = std::exp(static_cast<double>(x[i]));
        worst = std::max(worst, std::fabs(static_cast<double>(y[i]) - want) / want);
    }
    EXPECT_LT(worst, 1.2e-7) << "largest relative error";
    EXPECT_EQ(y[0], 1.0f);
    float far[3] = {-88.5f, -1000.0f, -std::numeric_limits<float>::infinity()};
    fast_exp_nonpositive(far, 3);
    for (const float v : far) {
        EXPECT_GE(v, 0.0f);
        EXPECT_LT(v, 1e-37f);
    }
}

// The fused bias-and-activation pass against a plain loop, for row counts
// that are whole vectors (64) and that are not (5, 21).
TEST(FusedBias, MatchesBiasThenActivationElementByElement) {
    Rng rng(4, 0);
    for (const int64_t rows : {64, 5, 21}) {
        const int64_t cols = 7;
        std::vector<float> y(static_cast<size_t>(rows * cols));
        std::vector<float> bias(static_cast<size_t>(rows));
        for (float& v : y) v = static_cast<float>(6.0 * rng.uniform01() - 3.0);
        for (float& v : bias) v = static_cast<float>(2.0 * rng.uniform01() - 1.0);
        std::vector<float> plain = y;
        std::vector<float> tanh_y = y;
        std::vector<float> relu_y = y;
        add_bias(plain.data(), bias.data(), rows, cols);
        add_bias_tanh(tanh_y.data(), bias.data(), rows, cols);
        add_bias_relu(relu_y.data(), bias.data(), rows, cols);
        for (int64_t j = 0; j < cols; ++j) {
            for (int64_t i = 0; i < rows; ++i) {
                const auto k = static_cast<size_t>(j * rows + i);
                const float z = y[k] + bias[static_cast<size_t>(i)];
                ASSERT_EQ(plain[k], z) << rows << " rows, at " << i << ", " << j;
                ASSERT_EQ(relu_y[k], std::max(z, 0.0f)) << rows << " rows, at " << i << ", " << j;
                ASSERT_NEAR(tanh_y[k], std::tanh(z), 3e-7) << rows << " rows, at " << i << ", " << j;
            }
        }
    }
}

TEST(RowSums, EqualTheInOrderSumOfEveryRow) {
    Rng rng(5, 0);
    for (const int64_t rows : {86, 16, 3}) {  // 86: a block of 64 rows, one vector of 16, 6 single rows
        const int64_t cols = 33;
        std::vector<float> m(static_cast<size_t>(rows * cols));
        for (float& v : m) v = static_cast<float>(2.0 * rng.uniform01() - 1.0);
        std::vector<float> sums(static_cast<size_t>(rows), -1.0f);
        row_sums(m.data(), rows, cols, sums.data());
        for (int64_t i = 0; i < rows; ++i) {
            float want = 0.0f;
            for (int64_t j = 0; j < cols; ++j) want += m[static_cast<size_t>(j * rows + i)];
            ASSERT_EQ(sums[static_cast<size_t>(i)], want) << rows << " rows, row " << i;
        }
    }
}

// Forward and backward of the float network (BLAS products, fused bias
// passes, row sums) against the double one (Eigen throughout).
TEST(FloatNetwork, AgreesWithTheDoubleOneForwardAndBackward) {
    for (const Activation activation : {Activation::tanh, Activation::relu}) {
        Rng rng(8, 0);
        BasicMlp<double> ref({8, 64, 64, 4}, activation);
        ref.initialise(Init::orthogonal, rng, 1.0);
        Mlp net({8, 64, 64, 4}, activation);
        for (size_t i = 0; i < net.parameters().size(); ++i) {
            net.parameters()[i] = static_cast<float>(ref.parameters()[i]);
        }
        Eigen::MatrixXd x = Eigen::MatrixXd::Random(8, 37);  // 37: a ragged tail
        const Eigen::MatrixXd want = ref.forward(x);
        const Eigen::MatrixXf got = net.forward(x.cast<float>());
        EXPECT_LT((got.cast<double>() - want).cwiseAbs().maxCoeff(), 2e-5);
        const Eigen::MatrixXd d_out = Eigen::MatrixXd::Random(4, 37);
        Eigen::MatrixXd d_in_want;
        Eigen::MatrixXf d_in_got;
        ref.backward(d_out, &d_in_want);
        net.backward(d_out.cast<float>(), &d_in_got);
        EXPECT_LT((d_in_got.cast<double>() - d_in_want).cwiseAbs().maxCoeff(), 1e-4);
        double worst = 0.0;
        for (size_t i = 0; i < net.gradients().size(); ++i) {
            worst = std::max(worst, std::fabs(static_cast<double>(net.gradients()[i]) - ref.gradients()[i]));
        }
        EXPECT_LT(worst, 1e-4) << "largest parameter-gradient difference";
    }
}

}  // namespace
}  // namespace pidail
