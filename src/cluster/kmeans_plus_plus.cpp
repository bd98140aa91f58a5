// scikit-learn's greedy k-means++ (sklearn/cluster/_kmeans.py,
// _kmeans_plusplus): the first centre uniformly at random; every later one
// the best of 2 + floor(ln k) candidates drawn with probability proportional
// to the squared distance from the nearest centre so far, "best" meaning
// the one leaving the lowest potential (sum of those squared distances).
#include <algorithm>
#include <cmath>
#include <limits>

#include "cluster/center_panel.hpp"
#include "cluster/kmeans.hpp"
#include "core/random.hpp"
#include "core/thread_pool.hpp"

namespace pidail {
namespace {

constexpr int64_t kBlock = 2048;

// Seeding reports progress about once per this many point-coordinate
// distance terms (a few milliseconds), so a small problem is never slowed
// by calls and a large one can be watched and cancelled.
constexpr int64_t kTermsPerReport = int64_t{1} << 24;

// numpy's searchsorted(cumsum(weights), target) (the first index whose
// running sum reaches the target), clipped to the last index, over weights
// summed block by block so that the sums do not depend on threads.
int64_t draw_index(const std::vector<double>& weights, const std::vector<double>& block_sums, double target) {
    const auto n = static_cast<int64_t>(weights.size());
    double running = 0.0;
    for (size_t b = 0; b < block_sums.size(); ++b) {
        if (running + block_sums[b] >= target) {
            const int64_t begin = static_cast<int64_t>(b) * kBlock;
            const int64_t end = std::min(n, begin + kBlock);
            for (int64_t i = begin; i < end; ++i) {
                running += weights[static_cast<size_t>(i)];
                if (running >= target) return i;
            }
            return end - 1;
        }
        running += block_sums[b];
    }
    return n - 1;
}

}  // namespace

std::vector<float> kmeans_plus_plus(const PointMatrix& x, int32_t k, uint64_t seed, uint64_t stream, ThreadPool& pool,
                                    const Progress& progress) {
    const int64_t n = x.rows;
    const int32_t d = x.cols;
    const int32_t trials = 2 + static_cast<int32_t>(std::log(static_cast<double>(k)));
    const int64_t blocks = block_count(n, kBlock);
    Rng rng(seed, stream);

    std::vector<float> centers(static_cast<size_t>(k) * static_cast<size_t>(d));
    std::vector<float> norms(static_cast<size_t>(n));
    pool.run(blocks, [&](int64_t b) {
        for (int64_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) {
            norms[static_cast<size_t>(i)] = squared_norm(x.row(i), d);
        }
    });

    // Squared distance of every point to its nearest chosen centre, and the
    // per-block sums that the potential and the draws are made of.
    std::vector<float> closest(static_cast<size_t>(n), std::numeric_limits<float>::infinity());
    std::vector<double> weights(static_cast<size_t>(n));
    std::vector<double> block_sums(static_cast<size_t>(blocks));
    CenterPanel panel;
    std::vector<float> candidate_sq;
    std::vector<double> block_pot;

    // Loads the candidates into the panel and fills candidate_sq and the
    // per-block potentials of each.
    auto score_candidates = [&](const std::vector<int64_t>& ids) {
        const auto t = static_cast<int32_t>(ids.size());
        std::vector<float> rows(static_cast<size_t>(t) * static_cast<size_t>(d));
        for (int32_t c = 0; c < t; ++c) std::copy_n(x.row(ids[static_cast<size_t>(c)]), d, rows.begin() + c * d);
        panel.load(rows.data(), t, d);
        const auto padded = static_cast<size_t>(panel.padded());
        candidate_sq.resize(static_cast<size_t>(n) * padded);
        block_pot.resize(static_cast<size_t>(blocks) * padded);
        pool.run(blocks, [&](int64_t b) {
            const int64_t begin = b * kBlock;
            const int64_t count = std::min(n, begin + kBlock) - begin;
            panel.potentials(x.row(begin), norms.data() + begin, closest.data() + begin, count,
                             candidate_sq.data() + static_cast<size_t>(begin) * padded,
                             block_pot.data() + static_cast<size_t>(b) * padded);
        });
    };
    auto adopt_candidate = [&](int32_t c) {
        const auto padded = static_cast<size_t>(panel.padded());
        pool.run(blocks, [&](int64_t b) {
            const int64_t begin = b * kBlock;
            const int64_t end = std::min(n, begin + kBlock);
            double sum = 0.0;
            for (int64_t i = begin; i < end; ++i) {
                float& near = closest[static_cast<size_t>(i)];
                near = std::min(near, candidate_sq[static_cast<size_t>(i) * padded + static_cast<size_t>(c)]);
                weights[static_cast<size_t>(i)] = static_cast<double>(near);
                sum += static_cast<double>(near);
            }
            block_sums[static_cast<size_t>(b)] = sum;
        });
    };

    const auto first = static_cast<int64_t>(rng.below(static_cast<uint64_t>(n)));
    std::copy_n(x.row(first), d, centers.begin());
    score_candidates({first});
    adopt_candidate(0);
    double potential = 0.0;
    for (double s : block_sums) potential += s;

    std::vector<int64_t> ids(static_cast<size_t>(trials));
    std::vector<double> pots(static_cast<size_t>(trials));
    const int64_t terms_per_centre = std::max<int64_t>(1, n * d * trials);
    const int64_t report_every = std::max<int64_t>(1, kTermsPerReport / terms_per_centre);
    for (int32_t c = 1; c < k; ++c) {
        if (progress.enabled() && c % report_every == 0) {
            static const char* const names[] = {"run"};
            const double values[] = {static_cast<double>(stream)};
            ProgressReport r;
            r.stage = "kmeans_seeding";
            r.done = c;
            r.total = k;
            r.n_metrics = 1;
            r.metric_names = names;
            r.metric_values = values;
            progress.report(r, "k-means++ seeding");
        }
        for (int64_t& id : ids) id = draw_index(weights, block_sums, rng.uniform01() * potential);
        score_candidates(ids);
        const auto padded = static_cast<size_t>(panel.padded());
        std::fill(pots.begin(), pots.end(), 0.0);
        for (int64_t b = 0; b < blocks; ++b) {
            for (int32_t t = 0; t < trials; ++t) {
                pots[static_cast<size_t>(t)] += block_pot[static_cast<size_t>(b) * padded + static_cast<size_t>(t)];
            }
        }
        const auto best = static_cast<int32_t>(std::min_element(pots.begin(), pots.end()) - pots.begin());
        adopt_candidate(best);
        potential = pots[static_cast<size_t>(best)];
        std::copy_n(x.row(ids[static_cast<size_t>(best)]), d, centers.begin() + static_cast<int64_t>(c) * d);
    }
    return centers;
}

}  // namespace pidail
