// The vectorised tanh against std::tanh, and the float network against the
// double one it must agree with.
#include "nn/fast_tanh.hpp"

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

TEST(FastTanh, FloatNetworkAgreesWithTheDoubleOne) {
    Rng rng(8, 0);
    BasicMlp<double> ref({8, 64, 64, 4}, Activation::tanh);
    ref.initialise(Init::orthogonal, rng, 1.0);
    Mlp net({8, 64, 64, 4}, Activation::tanh);
    for (size_t i = 0; i < net.parameters().size(); ++i) {
        net.parameters()[i] = static_cast<float>(ref.parameters()[i]);
    }
    Eigen::MatrixXd x = Eigen::MatrixXd::Random(8, 37);  // 37: a ragged tail
    const Eigen::MatrixXd want = ref.forward(x);
    const Eigen::MatrixXf got = net.forward(x.cast<float>());
    EXPECT_LT((got.cast<double>() - want).cwiseAbs().maxCoeff(), 2e-5);
}

}  // namespace
}  // namespace pidail
