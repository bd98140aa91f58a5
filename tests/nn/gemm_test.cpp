// The blocked products against Eigen's, for every transpose combination
// and for shapes that take each path: one small call, blocks of C's
// columns, blocks of the shared dimension, a transposed copy of A, and a
// plain BLAS call for products too large to cut.
#include "nn/gemm.hpp"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <tuple>

namespace pidail {
namespace {

using MatrixF = Eigen::MatrixXf;
using MatrixD = Eigen::MatrixXd;

class Gemm : public ::testing::TestWithParam<std::tuple<bool, bool, GemmShape>> {};

TEST_P(Gemm, MatchesEigenWithBetaZeroAndOne) {
    const auto [ta, tb, s] = GetParam();
    const MatrixD a = MatrixD::Random(ta ? s.k : s.m, ta ? s.m : s.k);
    const MatrixD b = MatrixD::Random(tb ? s.n : s.k, tb ? s.k : s.n);
    const MatrixD op_a = ta ? MatrixD(a.transpose()) : a;
    const MatrixD op_b = tb ? MatrixD(b.transpose()) : b;
    const MatrixD c0 = MatrixD::Random(s.m, s.n);
    const MatrixD want0 = op_a * op_b;
    const MatrixD want1 = want0 + c0;

    // Float: every path, within rounding of sums of up to 256 terms.
    const MatrixF af = a.cast<float>();
    const MatrixF bf = b.cast<float>();
    MatrixF cf = MatrixF::Constant(s.m, s.n, 1e30f);  // beta = 0 must ignore what is there
    gemm(ta, tb, s, af.data(), af.rows(), bf.data(), bf.rows(), 0.0f, cf.data(), cf.rows());
    EXPECT_LT((cf.cast<double>() - want0).cwiseAbs().maxCoeff(), 1e-4 * static_cast<double>(s.k));
    cf = c0.cast<float>();
    gemm(ta, tb, s, af.data(), af.rows(), bf.data(), bf.rows(), 1.0f, cf.data(), cf.rows());
    EXPECT_LT((cf.cast<double>() - want1).cwiseAbs().maxCoeff(), 1e-4 * static_cast<double>(s.k));

    // Double: the same paths, to double rounding.
    MatrixD cd = MatrixD::Constant(s.m, s.n, 1e300);
    gemm(ta, tb, s, a.data(), a.rows(), b.data(), b.rows(), 0.0, cd.data(), cd.rows());
    EXPECT_LT((cd - want0).cwiseAbs().maxCoeff(), 1e-12 * static_cast<double>(s.k));
    cd = c0;
    gemm(ta, tb, s, a.data(), a.rows(), b.data(), b.rows(), 1.0, cd.data(), cd.rows());
    EXPECT_LT((cd - want1).cwiseAbs().maxCoeff(), 1e-12 * static_cast<double>(s.k));
}

INSTANTIATE_TEST_SUITE_P(Paths, Gemm,
                         ::testing::Combine(::testing::Bool(), ::testing::Bool(),
                                            ::testing::Values(GemmShape{64, 256, 8},   // small: one call
                                                              GemmShape{64, 256, 64},  // C's columns in 2 blocks
                                                              GemmShape{64, 64,
                                                                        256},  // k in 2 blocks when B is transposed
                                                              GemmShape{64, 250, 70},   // ragged blocks
                                                              GemmShape{256, 256, 256}  // too large to cut
                                                              )));

}  // namespace
}  // namespace pidail
