// Every backward pass against central finite differences, in double: the
// MLP's parameter and input gradients (tanh and ReLU), and each loss's
// gradient with respect to its inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "core/random.hpp"
#include "nn/losses.hpp"
#include "nn/mlp.hpp"

namespace pidail {
namespace {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

Matrix random_matrix(Eigen::Index rows, Eigen::Index cols, Rng& rng, double scale = 1.0) {
    Matrix m(rows, cols);
    for (Eigen::Index j = 0; j < cols; ++j) {
        for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = scale * (2.0 * rng.uniform01() - 1.0);
    }
    return m;
}

// Central difference of f at x[i] with step h.
double numeric(const std::function<double()>& f, double& x, double h = 1e-6) {
    const double keep = x;
    x = keep + h;
    const double up = f();
    x = keep - h;
    const double down = f();
    x = keep;
    return (up - down) / (2 * h);
}

void expect_close(double analytic, double numeric_value, const char* what, size_t i) {
    EXPECT_NEAR(analytic, numeric_value, 1e-6 * (1.0 + std::fabs(numeric_value))) << what << " " << i;
}

class MlpGradients : public ::testing::TestWithParam<Activation> {};

TEST_P(MlpGradients, ParametersAndInputsMatchFiniteDifferences) {
    Rng rng(4, 0);
    BasicMlp<double> net({5, 7, 6, 3}, GetParam());
    net.initialise(Init::orthogonal, rng, 1.0);
    for (int l = 0; l < net.layers(); ++l) net.biases(l).setRandom();  // non-zero biases exercise db
    Matrix x = random_matrix(5, 4, rng);
    const Matrix w = random_matrix(3, 4, rng);  // loss = sum(w .* output)
    auto loss = [&] { return (net.forward(x).array() * w.array()).sum(); };
    loss();
    Matrix d_input;
    net.backward(w, &d_input);
    const std::vector<double> analytic = net.gradients();
    std::vector<double>& p = net.parameters();
    for (size_t i = 0; i < p.size(); ++i) expect_close(analytic[i], numeric(loss, p[i]), "parameter", i);
    for (Eigen::Index i = 0; i < x.size(); ++i) {
        expect_close(d_input(i), numeric(loss, x.data()[i]), "input", static_cast<size_t>(i));
    }
}

// backward_input: the same input gradient as backward's, and the
// parameters' gradients left as the last backward set them.
TEST_P(MlpGradients, InputAloneMatchesTheFullBackwardAndLeavesTheGradients) {
    Rng rng(5, 0);
    BasicMlp<double> net({4, 9, 8, 2}, GetParam());
    net.initialise(Init::torch_linear, rng, 1.0);
    const Matrix x = random_matrix(4, 6, rng);
    const Matrix w = random_matrix(2, 6, rng);
    net.forward(x);
    Matrix full;
    net.backward(w, &full);
    const std::vector<double> kept = net.gradients();
    Matrix alone;
    net.forward(x);
    net.backward_input(2.0 * w, alone);
    EXPECT_TRUE(alone.isApprox(2.0 * full, 1e-14));
    EXPECT_EQ(net.gradients(), kept);
}

INSTANTIATE_TEST_SUITE_P(Activations, MlpGradients, ::testing::Values(Activation::tanh, Activation::relu));

TEST(LossGradients, CrossEntropyAndCategoricalEntropy) {
    Rng rng(5, 0);
    Matrix z = random_matrix(4, 6, rng, 2.0);
    const std::vector<int32_t> targets{0, 3, 1, 1, 2, 0};
    Matrix g = Matrix::Zero(4, 6);
    const double ce = cross_entropy<double>(z, targets.data(), 1.0, g);
    auto f_ce = [&] {
        Matrix tmp = Matrix::Zero(4, 6);
        return cross_entropy<double>(z, targets.data(), 1.0, tmp);
    };
    EXPECT_NEAR(ce, f_ce(), 1e-15);
    for (Eigen::Index i = 0; i < z.size(); ++i) expect_close(g(i), numeric(f_ce, z.data()[i]), "ce", size_t(i));
    // By hand for one column: -log softmax.
    const double by_hand = -(z(0, 0) - std::log(z.col(0).array().exp().sum()));
    Matrix one = z.col(0);
    Matrix g1 = Matrix::Zero(4, 1);
    EXPECT_NEAR(cross_entropy<double>(one, targets.data(), 1.0, g1), by_hand, 1e-12);

    Matrix gh = Matrix::Zero(4, 6);
    categorical_entropy<double>(z, 1.0, gh);
    auto f_h = [&] {
        Matrix tmp = Matrix::Zero(4, 6);
        return categorical_entropy<double>(z, 1.0, tmp);
    };
    for (Eigen::Index i = 0; i < z.size(); ++i) expect_close(gh(i), numeric(f_h, z.data()[i]), "entropy", size_t(i));
    // Uniform logits have entropy log K.
    Matrix flat = Matrix::Zero(4, 1);
    Matrix gf = Matrix::Zero(4, 1);
    EXPECT_NEAR(categorical_entropy<double>(flat, 1.0, gf), std::log(4.0), 1e-15);
}

TEST(LossGradients, GaussianLogLikelihoodAndEntropy) {
    Rng rng(6, 0);
    Matrix mu = random_matrix(3, 5, rng);
    Vector log_std = random_matrix(3, 1, rng, 0.5);
    const Matrix a = random_matrix(3, 5, rng, 1.5);
    Matrix gm = Matrix::Zero(3, 5);
    Vector gs = Vector::Zero(3);
    gaussian_nll<double>(mu, log_std, a, 1.0, gm, gs);
    auto f = [&] {
        Matrix t1 = Matrix::Zero(3, 5);
        Vector t2 = Vector::Zero(3);
        return gaussian_nll<double>(mu, log_std, a, 1.0, t1, t2);
    };
    for (Eigen::Index i = 0; i < mu.size(); ++i) expect_close(gm(i), numeric(f, mu.data()[i]), "nll mean", size_t(i));
    for (Eigen::Index i = 0; i < 3; ++i) expect_close(gs(i), numeric(f, log_std.data()[i]), "nll log_std", size_t(i));
    // One sample, one dimension, by hand.
    Matrix m1(1, 1);
    m1(0, 0) = 0.5;
    Vector s1(1);
    s1(0) = std::log(2.0);
    Matrix a1(1, 1);
    a1(0, 0) = 1.5;
    Matrix g1 = Matrix::Zero(1, 1);
    Vector gs1 = Vector::Zero(1);
    EXPECT_NEAR(gaussian_nll<double>(m1, s1, a1, 1.0, g1, gs1), 1.0 / 8.0 + std::log(2.0) + 0.5 * std::log(2 * M_PI),
                1e-12);

    Vector ge = Vector::Zero(3);
    const double h = gaussian_entropy<double>(log_std, 1.0, ge);
    EXPECT_NEAR(h, log_std.sum() + 1.5 * std::log(2 * M_PI * M_E), 1e-12);
    for (Eigen::Index i = 0; i < 3; ++i) EXPECT_EQ(ge(i), 1.0);
}

TEST(LossGradients, MeanSquaredErrorAndHuber) {
    Rng rng(7, 0);
    Matrix y = random_matrix(2, 5, rng, 3.0);
    const Matrix t = random_matrix(2, 5, rng, 3.0);
    Matrix g = Matrix::Zero(2, 5);
    mse<double>(y, t, 1.0, g);
    auto f = [&] {
        Matrix tmp = Matrix::Zero(2, 5);
        return mse<double>(y, t, 1.0, tmp);
    };
    for (Eigen::Index i = 0; i < y.size(); ++i) expect_close(g(i), numeric(f, y.data()[i]), "mse", size_t(i));
    Matrix gh = Matrix::Zero(2, 5);
    huber<double>(y, t, 1.0, 1.0, gh);
    auto fh = [&] {
        Matrix tmp = Matrix::Zero(2, 5);
        return huber<double>(y, t, 1.0, 1.0, tmp);
    };
    int linear = 0;
    for (Eigen::Index i = 0; i < y.size(); ++i) {
        expect_close(gh(i), numeric(fh, y.data()[i]), "huber", size_t(i));
        linear += std::fabs(y(i) - t(i)) > 1.0;
    }
    EXPECT_GT(linear, 0);  // both branches are exercised
    EXPECT_LT(linear, 10);
    // By hand: errors 0.5 and 3 with delta 1: (0.125 + 2.5) / 2.
    Matrix y2(1, 2);
    y2 << 0.5, 3.0;
    const Matrix t2 = Matrix::Zero(1, 2);
    Matrix g2 = Matrix::Zero(1, 2);
    EXPECT_NEAR(huber<double>(y2, t2, 1.0, 1.0, g2), (0.125 + 2.5) / 2, 1e-15);
    EXPECT_NEAR(g2(0), 0.25, 1e-15);
    EXPECT_NEAR(g2(1), 0.5, 1e-15);
}

}  // namespace
}  // namespace pidail
