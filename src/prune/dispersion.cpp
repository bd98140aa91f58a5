#include "prune/dispersion.hpp"

#include <lapacke.h>

#include <cmath>

#include "core/error.hpp"

namespace pidail {

double categorical_dispersion(const std::vector<int64_t>& counts, Dispersion measure) {
    int64_t total = 0;
    for (const int64_t c : counts) total += c;
    if (total <= 1) return 0.0;
    double out = 0.0;
    for (const int64_t c : counts) {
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

// Lower triangle of the covariance (column-major dim x dim), from centred rows.
std::vector<double> covariance(const VectorGroup& g, const std::vector<double>& mean) {
    const auto d = static_cast<size_t>(g.dim);
    std::vector<double> cov(d * d, 0.0);
    std::vector<double> e(d);
    for (int64_t i = 0; i < g.count; ++i) {
        const float* row = g.rows[i];
        for (size_t j = 0; j < d; ++j) e[j] = static_cast<double>(row[j]) - mean[j];
        for (size_t c = 0; c < d; ++c) {
            const double ec = e[c];
            double* column = cov.data() + c * d;
            for (size_t r = c; r < d; ++r) column[r] += e[r] * ec;
        }
    }
    for (double& v : cov) v /= static_cast<double>(g.count);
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
