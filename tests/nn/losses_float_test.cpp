// The float softmax losses (one vectorised exp pass) against the double
// ones (std::exp, checked by finite differences in gradient_check_test),
// on logits wide enough to reach the exp's clamp.
#include <gtest/gtest.h>

#include <vector>

#include "nn/losses.hpp"

namespace pidail {
namespace {

TEST(FloatSoftmaxLosses, AgreeWithTheDoubleOnes) {
    const Eigen::MatrixXd logits = 40.0 * Eigen::MatrixXd::Random(5, 37);
    std::vector<int32_t> targets(37);
    for (size_t j = 0; j < targets.size(); ++j) targets[j] = static_cast<int32_t>(j % 5);
    const Eigen::MatrixXf logits_f = logits.cast<float>();

    Eigen::MatrixXd gd = Eigen::MatrixXd::Zero(5, 37);
    Eigen::MatrixXf gf = Eigen::MatrixXf::Zero(5, 37);
    const double ce_d = cross_entropy<double>(logits_f.cast<double>(), targets.data(), 1.0, gd);
    const float ce_f = cross_entropy<float>(logits_f, targets.data(), 1.0f, gf);
    EXPECT_NEAR(ce_f, ce_d, 1e-5 * ce_d);
    EXPECT_LT((gf.cast<double>() - gd).cwiseAbs().maxCoeff(), 1e-6);

    gd.setZero();
    gf.setZero();
    const double h_d = categorical_entropy<double>(logits_f.cast<double>(), 0.5, gd);
    const float h_f = categorical_entropy<float>(logits_f, 0.5f, gf);
    EXPECT_GT(h_d, 0.0);
    EXPECT_NEAR(h_f, h_d, 1e-5);
    EXPECT_LT((gf.cast<double>() - gd).cwiseAbs().maxCoeff(), 1e-6);
}

}  // namespace
}  // namespace pidail
