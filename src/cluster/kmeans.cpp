// Lloyd's k-means as scikit-learn runs it (sklearn/cluster/_kmeans.py,
// _kmeans_single_lloyd), with optional Hamerly bounds:
//   repeat up to max_iter times:
//     assign every point to its nearest centre;
//     move each centre to the mean of its points (an empty cluster takes the
//     point farthest from its own centre);
//     stop if no label changed ("strict convergence"), or if the squared
//     centre movements sum to at most tol * mean feature variance;
//   without strict convergence, assign once more so that labels match the
//   final centres; inertia from those labels and centres.
// Hamerly's bounds (an upper bound on each point's distance to its centre, a
// lower bound on the distance to every other centre) let a point skip the
// distance computations when the bounds prove its label cannot change.
//
// Work is split into fixed blocks of points; each block writes its own
// labels and partial centre sums, which are combined in block order, so the
// result does not depend on the number of threads.
#include "cluster/kmeans.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cluster/center_panel.hpp"
#include "cluster/feature_scaling.hpp"
#include "core/error.hpp"
#include "core/thread_pool.hpp"

namespace pidail {
namespace {

constexpr int64_t kBlock = 2048;

struct Run {
    const PointMatrix& x;
    int32_t k;
    int64_t blocks;
    ThreadPool& pool;

    std::vector<float> centers;          // k x d
    std::vector<int32_t> labels;         // n
    std::vector<double> upper;           // n: >= distance to own centre
    std::vector<double> lower;           // n: <= distance to any other centre
    std::vector<float> norms;            // n: ||x||^2
    std::vector<double> block_sums;      // blocks x k x d
    std::vector<int64_t> block_counts;   // blocks x k
    std::vector<int64_t> block_changed;  // blocks
    std::vector<double> half_gap;        // k: half the distance to the nearest other centre
    CenterPanel panel;

    Run(const PointMatrix& points, int32_t clusters, ThreadPool& p)
        : x(points), k(clusters), blocks(block_count(points.rows, kBlock)), pool(p) {
        const auto n = static_cast<size_t>(x.rows);
        labels.assign(n, -1);
        upper.assign(n, 0.0);
        lower.assign(n, 0.0);
        norms.resize(n);
        block_sums.resize(static_cast<size_t>(blocks) * static_cast<size_t>(k) * static_cast<size_t>(x.cols));
        block_counts.resize(static_cast<size_t>(blocks) * static_cast<size_t>(k));
        block_changed.resize(static_cast<size_t>(blocks));
        half_gap.resize(static_cast<size_t>(k));
        pool.run(blocks, [&](int64_t b) {
            for (int64_t i = b * kBlock; i < end_of(b); ++i)
                norms[static_cast<size_t>(i)] = squared_norm(x.row(i), x.cols);
        });
    }

    int64_t end_of(int64_t b) const { return std::min(x.rows, (b + 1) * kBlock); }
    const float* center(int32_t c) const { return centers.data() + static_cast<int64_t>(c) * x.cols; }

    // Assigns points [begin, end) through the panel, setting both bounds.
    void assign_full(int64_t begin, int64_t end, int64_t& changed, std::vector<int32_t>& best,
                     std::vector<float>& best_score, std::vector<float>& second) {
        const int64_t count = end - begin;
        best.resize(static_cast<size_t>(count));
        best_score.resize(static_cast<size_t>(count));
        second.resize(static_cast<size_t>(count));
        panel.nearest_two(x.row(begin), count, best.data(), best_score.data(), second.data());
        for (int64_t i = 0; i < count; ++i) store(begin + i, best[i], best_score[i], second[i], changed);
    }

    void store(int64_t i, int32_t label, float best_score, float second_score, int64_t& changed) {
        const auto u = static_cast<size_t>(i);
        if (labels[u] != label) ++changed;
        labels[u] = label;
        upper[u] = std::sqrt(squared_distance(x.row(i), center(label), x.cols));
        lower[u] = std::sqrt(std::max(0.0, static_cast<double>(second_score) + static_cast<double>(norms[u])));
        (void)best_score;
    }

    // One assignment pass; `bounded` uses Hamerly's test to skip points.
    // Returns how many labels changed.
    int64_t assign(bool bounded) {
        panel.load(centers.data(), k, x.cols);
        if (bounded) update_half_gaps();
        pool.run(blocks, [&](int64_t b) {
            int64_t changed = 0;
            std::vector<int32_t> best;
            std::vector<float> best_score, second;
            const int64_t begin = b * kBlock;
            const int64_t end = end_of(b);
            if (!bounded) {
                assign_full(begin, end, changed, best, best_score, second);
            } else {
                // Gather the points whose bounds do not settle them, then
                // run the panel kernel over them together.
                std::vector<int64_t> open;
                for (int64_t i = begin; i < end; ++i) {
                    const auto u = static_cast<size_t>(i);
                    const int32_t a = labels[u];
                    const double bound = std::max(half_gap[static_cast<size_t>(a)], lower[u]);
                    if (upper[u] <= bound) continue;
                    upper[u] = std::sqrt(squared_distance(x.row(i), center(a), x.cols));
                    if (upper[u] <= bound) continue;
                    open.push_back(i);
                }
                std::vector<float> rows(open.size() * static_cast<size_t>(x.cols));
                for (size_t o = 0; o < open.size(); ++o) std::copy_n(x.row(open[o]), x.cols, rows.begin() + o * x.cols);
                const auto count = static_cast<int64_t>(open.size());
                best.resize(open.size());
                best_score.resize(open.size());
                second.resize(open.size());
                panel.nearest_two(rows.data(), count, best.data(), best_score.data(), second.data());
                for (size_t o = 0; o < open.size(); ++o) store(open[o], best[o], best_score[o], second[o], changed);
            }
            block_changed[static_cast<size_t>(b)] = changed;
        });
        int64_t changed = 0;
        for (int64_t c : block_changed) changed += c;
        return changed;
    }

    void update_half_gaps() {
        const int32_t d = x.cols;
        for (int32_t a = 0; a < k; ++a) {
            double nearest = std::numeric_limits<double>::infinity();
            for (int32_t b = 0; b < k; ++b) {
                if (b != a) nearest = std::min(nearest, squared_distance(center(a), center(b), d));
            }
            half_gap[static_cast<size_t>(a)] = 0.5 * std::sqrt(nearest);
        }
    }

    // Means of the clusters under the current labels, with scikit-learn's
    // relocation of empty clusters; returns each centre's movement.
    std::vector<double> update_centers() {
        const int32_t d = x.cols;
        const size_t kd = static_cast<size_t>(k) * static_cast<size_t>(d);
        pool.run(blocks, [&](int64_t b) {
            double* sums = block_sums.data() + static_cast<size_t>(b) * kd;
            int64_t* counts = block_counts.data() + static_cast<size_t>(b) * static_cast<size_t>(k);
            std::fill(sums, sums + kd, 0.0);
            std::fill(counts, counts + k, int64_t{0});
            for (int64_t i = b * kBlock; i < end_of(b); ++i) {
                const int32_t a = labels[static_cast<size_t>(i)];
                const float* row = x.row(i);
                double* s = sums + static_cast<int64_t>(a) * d;
                for (int32_t j = 0; j < d; ++j) s[j] += static_cast<double>(row[j]);
                ++counts[a];
            }
        });
        std::vector<double> sums(kd, 0.0);
        std::vector<int64_t> counts(static_cast<size_t>(k), 0);
        pool.run(k, [&](int64_t c) {
            double* s = sums.data() + c * d;
            for (int64_t b = 0; b < blocks; ++b) {
                const double* part = block_sums.data() + static_cast<size_t>(b) * kd + c * d;
                for (int32_t j = 0; j < d; ++j) s[j] += part[j];
                counts[static_cast<size_t>(c)] += block_counts[static_cast<size_t>(b * k + c)];
            }
        });
        relocate_empty_clusters(sums, counts);

        std::vector<double> moved(static_cast<size_t>(k), 0.0);
        for (int32_t c = 0; c < k; ++c) {
            const int64_t count = counts[static_cast<size_t>(c)];
            if (count == 0) continue;  // keeps its centre (only if relocation had no point to give)
            float* centre = centers.data() + static_cast<int64_t>(c) * d;
            double shift = 0.0;
            for (int32_t j = 0; j < d; ++j) {
                const auto updated =
                    static_cast<float>(sums[static_cast<size_t>(c) * d + j] / static_cast<double>(count));
                const double diff = static_cast<double>(updated) - static_cast<double>(centre[j]);
                shift += diff * diff;
                centre[j] = updated;
            }
            moved[static_cast<size_t>(c)] = std::sqrt(shift);
        }
        return moved;
    }

    // Each empty cluster is re-seeded at one of the points farthest from
    // their current centre (farthest first, to the lowest empty cluster
    // first); the point leaves its old cluster's sum but keeps its label
    // until the next assignment, as in scikit-learn.
    void relocate_empty_clusters(std::vector<double>& sums, std::vector<int64_t>& counts) {
        std::vector<int32_t> empty;
        for (int32_t c = 0; c < k; ++c) {
            if (counts[static_cast<size_t>(c)] == 0) empty.push_back(c);
        }
        if (empty.empty()) return;
        const int32_t d = x.cols;
        std::vector<double> distance(static_cast<size_t>(x.rows));
        pool.run(blocks, [&](int64_t b) {
            for (int64_t i = b * kBlock; i < end_of(b); ++i) {
                distance[static_cast<size_t>(i)] =
                    squared_distance(x.row(i), center(labels[static_cast<size_t>(i)]), d);
            }
        });
        std::vector<int64_t> order(static_cast<size_t>(x.rows));
        for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int64_t>(i);
        const auto take = std::min<size_t>(empty.size(), order.size());
        std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(take), order.end(),
                          [&](int64_t a, int64_t b) {
                              const double da = distance[static_cast<size_t>(a)];
                              const double db = distance[static_cast<size_t>(b)];
                              return da > db || (da == db && a < b);
                          });
        for (size_t e = 0; e < take; ++e) {
            const int64_t far = order[e];
            const int32_t from = labels[static_cast<size_t>(far)];
            const int32_t to = empty[e];
            const float* row = x.row(far);
            for (int32_t j = 0; j < d; ++j) {
                sums[static_cast<size_t>(from) * d + j] -= static_cast<double>(row[j]);
                sums[static_cast<size_t>(to) * d + j] = static_cast<double>(row[j]);
            }
            --counts[static_cast<size_t>(from)];
            counts[static_cast<size_t>(to)] = 1;
        }
    }

    // After centres moved by `moved`, keep the bounds valid (triangle
    // inequality): the upper bound grows by the own centre's movement, the
    // lower bound shrinks by the largest movement of any other centre.
    void shift_bounds(const std::vector<double>& moved) {
        int32_t far1 = 0;
        for (int32_t c = 1; c < k; ++c) {
            if (moved[static_cast<size_t>(c)] > moved[static_cast<size_t>(far1)]) far1 = c;
        }
        double far2 = 0.0;
        for (int32_t c = 0; c < k; ++c) {
            if (c != far1) far2 = std::max(far2, moved[static_cast<size_t>(c)]);
        }
        const double far1_moved = moved[static_cast<size_t>(far1)];
        pool.run(blocks, [&](int64_t b) {
            for (int64_t i = b * kBlock; i < end_of(b); ++i) {
                const auto u = static_cast<size_t>(i);
                const int32_t a = labels[u];
                upper[u] += moved[static_cast<size_t>(a)];
                lower[u] -= a == far1 ? far2 : far1_moved;
            }
        });
    }

    double inertia() {
        std::vector<double> parts(static_cast<size_t>(blocks));
        pool.run(blocks, [&](int64_t b) {
            double s = 0.0;
            for (int64_t i = b * kBlock; i < end_of(b); ++i) {
                s += squared_distance(x.row(i), center(labels[static_cast<size_t>(i)]), x.cols);
            }
            parts[static_cast<size_t>(b)] = s;
        });
        double total = 0.0;
        for (double p : parts) total += p;
        return total;
    }
};

bool use_bounds(KMeansAlgorithm algorithm, int32_t k) {
    switch (algorithm) {
        case KMeansAlgorithm::lloyd: return false;
        case KMeansAlgorithm::hamerly: return true;
        case KMeansAlgorithm::automatic: break;
    }
    return k > 1;
}

struct ProgressContext {
    const Progress& progress;
    int64_t done = 0;
    int64_t total = 0;
};

KMeansResult run_lloyd(const PointMatrix& x, std::vector<float> initial, const KMeansOptions& o, double tol,
                       ThreadPool& pool, int32_t run_index, ProgressContext& report) {
    Run run(x, o.k, pool);
    run.centers = std::move(initial);
    const bool bounded = use_bounds(o.algorithm, o.k);
    bool strict = false;
    int32_t iteration = 0;
    for (; iteration < o.max_iter; ++iteration) {
        const int64_t changed = run.assign(bounded && iteration > 0);
        const std::vector<double> moved = run.update_centers();
        if (bounded) run.shift_bounds(moved);
        double shift = 0.0;
        for (double m : moved) shift += m * m;
        ++report.done;
        if (report.progress.enabled()) {
            static const char* const names[] = {"run", "iteration", "center_shift", "labels_changed"};
            const double values[] = {static_cast<double>(run_index), static_cast<double>(iteration + 1), shift,
                                     static_cast<double>(changed)};
            ProgressReport r;
            r.stage = "kmeans";
            r.done = report.done;
            r.total = report.total;
            r.n_metrics = 4;
            r.metric_names = names;
            r.metric_values = values;
            report.progress.report(r, "k-means");
        }
        if (iteration > 0 && changed == 0) {
            strict = true;
            break;
        }
        if (shift <= tol) break;
    }
    if (!strict) run.assign(bounded);
    KMeansResult result;
    result.inertia = run.inertia();
    result.iterations = std::min(iteration + 1, o.max_iter);
    result.labels = std::move(run.labels);
    result.centers = std::move(run.centers);
    return result;
}

void check_options(const PointMatrix& x, const KMeansOptions& o, const char* name) {
    if (o.k < 1 || o.k > x.rows) {
        fail(ErrorKind::invalid_argument, name, "->k is ", o.k, "; it must be 1 .. the number of points (", x.rows,
             ")");
    }
    if (o.n_init < 1) fail(ErrorKind::invalid_argument, name, "->n_init is ", o.n_init, "; it must be at least 1");
    if (o.max_iter < 1)
        fail(ErrorKind::invalid_argument, name, "->max_iter is ", o.max_iter, "; it must be at least 1");
    if (!(o.tol >= 0.0) || !std::isfinite(o.tol)) {
        fail(ErrorKind::invalid_argument, name, "->tol is ", o.tol, "; it must be finite and >= 0");
    }
    if (o.threads < 0) fail(ErrorKind::invalid_argument, name, "->threads is ", o.threads, "; it must be >= 0");
    if (!o.init.empty()) {
        if (o.init.size() != static_cast<size_t>(o.k) * static_cast<size_t>(x.cols)) {
            fail(ErrorKind::shape, name, "->init holds ", o.init.size(), " values; k x cols is ",
                 static_cast<int64_t>(o.k) * x.cols);
        }
        for (size_t i = 0; i < o.init.size(); ++i) {
            if (!std::isfinite(o.init[i])) {
                fail(ErrorKind::invalid_argument, name, "->init has ", o.init[i], " at row ", i / x.cols, ", column ",
                     i % x.cols, "; centres must be finite");
            }
        }
    }
}

}  // namespace

KMeansResult fit_kmeans(const PointMatrix& x, const KMeansOptions& o, const char* name) {
    check_options(x, o, name);
    ThreadPool pool(resolve_thread_count(o.threads));
    const double tol = o.tol * mean_feature_variance(x);
    const int32_t runs = o.init.empty() ? o.n_init : 1;
    ProgressContext report{o.progress, 0, static_cast<int64_t>(runs) * o.max_iter};
    KMeansResult best;
    for (int32_t r = 0; r < runs; ++r) {
        std::vector<float> initial =
            o.init.empty() ? kmeans_plus_plus(x, o.k, o.seed, static_cast<uint64_t>(r), pool, o.progress) : o.init;
        KMeansResult result = run_lloyd(x, std::move(initial), o, tol, pool, r, report);
        if (r == 0 || result.inertia < best.inertia) best = std::move(result);
    }
    return best;
}

std::vector<int32_t> nearest_centers(const PointMatrix& x, const std::vector<float>& centers, int32_t k,
                                     int32_t threads) {
    CenterPanel panel;
    panel.load(centers.data(), k, x.cols);
    std::vector<int32_t> labels(static_cast<size_t>(x.rows));
    ThreadPool pool(resolve_thread_count(threads));
    pool.run(block_count(x.rows, kBlock), [&](int64_t b) {
        const int64_t begin = b * kBlock;
        const int64_t count = std::min(x.rows, begin + kBlock) - begin;
        std::vector<float> best_score(static_cast<size_t>(count)), second(static_cast<size_t>(count));
        panel.nearest_two(x.row(begin), count, labels.data() + begin, best_score.data(), second.data());
    });
    return labels;
}

}  // namespace pidail
