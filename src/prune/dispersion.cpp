#include "prune/dispersion.hpp"

#include <Eigen/Core>
#include <lapacke.h>

#include <cmath>

#include "core/error.hpp"

namespace pidail {

double categorical_dispersion(const int64_t* counts, int32_t actions, Dispersion measure) {
    int64_t total = 0;
    for (int32_t a = 0; a < actions; ++a) total += counts[a];
    if (total <= 1) return 0.0;
    double out = 0.0;
    for (int32_t a = 0; a < actions; ++a) {
        const int64_t c = counts[a];
        if (c == 0) continue;
        const double p = static_cast<double>(c) / static_cast<double>(total);
        out += measure == Dispersion::variance ? p * p : -p * std::log(p);
    }
    // A group with one action only is exactly 0, never -0 or a rounding residue.
    if (measure == Dispersion::variance) out = 1.0 - out;
    return out > 0.0 ? out : 0.0;
}

namespace {

std::vector<double> group_mean(const VectorGroup& g) {
    std::vector<double> mean(static_cast<size_t>(g.dim), 0.0);
    for (int64_t i = 0; i < g.count; ++i) {
        const float* row = g.rows[i];
        for (int32_t j = 0; j < g.dim; ++j) mean[static_cast<size_t>(j)] += static_cast<double>(row[j]);
    }
    for (double& m : mean) m /= static_cast<double>(g.count);
    return mean;
}

double mean_variance(const VectorGroup& g, const std::vector<double>& mean) {
    double sum = 0.0;
    for (int64_t i = 0; i < g.count; ++i) {
        const float* row = g.rows[i];
        for (int32_t j = 0; j < g.dim; ++j) {
            const double e = static_cast<double>(row[j]) - mean[static_cast<size_t>(j)];
            sum += e * e;
        }
    }
    return sum / (static_cast<double>(g.count) * static_cast<double>(g.dim));
}

// The covariance (dim x dim, column-major, lower triangle filled) of the
// centred rows, as one matrix product: Eigen's blocked kernel is several
// times faster than a loop of rank-one updates at the dimensions of
// observations (27 here).
std::vector<double> covariance(const VectorGroup& g, const std::vector<double>& mean) {
    const Eigen::Index m = g.count;
    const Eigen::Index d = g.dim;
    Eigen::MatrixXd centred(d, m);  // one sample per column: contiguous writes
    for (Eigen::Index i = 0; i < m; ++i) {
        const float* row = g.rows[i];
        for (Eigen::Index j = 0; j < d; ++j) centred(j, i) = static_cast<double>(row[j]) - mean[static_cast<size_t>(j)];
    }
    std::vector<double> cov(static_cast<size_t>(d * d), 0.0);
    Eigen::Map<Eigen::MatrixXd> s(cov.data(), d, d);
    s.selfadjointView<Eigen::Lower>().rankUpdate(centred, 1.0 / static_cast<double>(m));
    return cov;
}

double gaussian_entropy(const VectorGroup& g, const std::vector<double>& mean) {
    const int32_t d = g.dim;
    std::vector<double> cov = covariance(g, mean);
    double trace = 0.0;
    for (int32_t j = 0; j < d; ++j) trace += cov[static_cast<size_t>(j) * d + j];
    const double ridge = kEntropyRidge * trace / d + kEntropyRidgeFloor;
    for (int32_t j = 0; j < d; ++j) cov[static_cast<size_t>(j) * d + j] += ridge;
    const lapack_int info = LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', d, cov.data(), d);
    if (info != 0) {
        // S + ridge is positive definite in exact arithmetic; only values near
        // the limits of double could make the factorisation fail.
        fail(ErrorKind::numeric, "the covariance of a group of ", g.count, " samples of dimension ", d,
             " is not positive definite even with a ridge of ", ridge, " (LAPACK dpotrf info ", info, ")");
    }
    double log_det = 0.0;
    for (int32_t j = 0; j < d; ++j) log_det += 2.0 * std::log(cov[static_cast<size_t>(j) * d + j]);
    constexpr double kTwoPiE = 17.079468445347132;  // 2 pi e
    return 0.5 * (d * std::log(kTwoPiE) + log_det);
}

}  // namespace

double vector_dispersion(const VectorGroup& group, Dispersion measure) {
    if (group.count <= 1 || group.dim <= 0) return 0.0;
    const std::vector<double> mean = group_mean(group);
    return measure == Dispersion::variance ? mean_variance(group, mean) : gaussian_entropy(group, mean);
}

}  // namespace pidail
