#include "cluster/clustering.hpp"

#include <cmath>
#include <limits>

#include "cluster/center_panel.hpp"
#include "cluster/nearest_centre.hpp"
#include "core/error.hpp"

namespace pidail {
namespace {

// Per-cluster means of the points (double sums, stored as float) and the
// sum of squared distances to them.
void cluster_means(const PointMatrix& x, const std::vector<int32_t>& labels, int32_t count, std::vector<float>& means,
                   double& inertia) {
    const int32_t d = x.cols;
    std::vector<double> sums(static_cast<size_t>(count) * static_cast<size_t>(d), 0.0);
    std::vector<int64_t> sizes(static_cast<size_t>(count), 0);
    for (int64_t i = 0; i < x.rows; ++i) {
        const int32_t l = labels[static_cast<size_t>(i)];
        for (int32_t j = 0; j < d; ++j) sums[static_cast<size_t>(l) * d + j] += static_cast<double>(x.row(i)[j]);
        ++sizes[static_cast<size_t>(l)];
    }
    means.resize(sums.size());
    for (int32_t c = 0; c < count; ++c) {
        for (int32_t j = 0; j < d; ++j) {
            const size_t at = static_cast<size_t>(c) * d + j;
            means[at] = static_cast<float>(sums[at] / static_cast<double>(sizes[static_cast<size_t>(c)]));
        }
    }
    inertia = 0.0;
    for (int64_t i = 0; i < x.rows; ++i) {
        const float* m = means.data() + static_cast<int64_t>(labels[static_cast<size_t>(i)]) * d;
        inertia += squared_distance(x.row(i), m, d);
    }
}

PointMatrix scaled_copy(const StridedPoints& points, const FeatureScaling** scaling_out, FeatureScaling& scaling,
                        bool center, bool standardize, const char* name) {
    PointMatrix x = copy_points(points, name);
    scaling = FeatureScaling::fit(x, center, standardize);
    scaling.apply(x);
    check_point_magnitudes(x, name);
    *scaling_out = &scaling;
    return x;
}

}  // namespace

int64_t resolve_cut(const CutRequest& r, const std::vector<Merge>& z, int64_t n, const char* threshold_name,
                    const char* clusters_name) {
    const double t = r.distance_threshold;
    if (!std::isfinite(t) || t < 0.0) {
        fail(ErrorKind::invalid_argument, threshold_name, " is ", t, "; it must be finite and > 0 (or 0 to cut by ",
             clusters_name, ")");
    }
    if (t > 0.0 && r.n_clusters != 0) {
        fail(ErrorKind::invalid_argument, threshold_name, " is ", t, " and ", clusters_name, " is ", r.n_clusters,
             "; set exactly one: ", clusters_name, " = 0 to cut by distance");
    }
    if (t > 0.0) return clusters_at_threshold(z, n, t);
    if (r.n_clusters == 0) {
        fail(ErrorKind::invalid_argument, threshold_name, " is 0 and ", clusters_name,
             " is 0; set one of them: a threshold > 0 or a cluster count >= 1");
    }
    if (r.n_clusters < 1 || r.n_clusters > n) {
        fail(ErrorKind::invalid_argument, clusters_name, " is ", r.n_clusters,
             "; it must be 1 .. the number of points (", n, ")");
    }
    return r.n_clusters;
}

Clustering Clustering::fit_kmeans(const StridedPoints& points, KMeansOptions options, bool standardize,
                                  const char* name) {
    Clustering c;
    const FeatureScaling* scaling = nullptr;
    // Centring never changes a k-means result but keeps the float32
    // distance expansion accurate, so it is always done.
    const PointMatrix x = scaled_copy(points, &scaling, c.scaling_, true, standardize, "x");
    if (!options.init.empty()) {
        if (options.init.size() == static_cast<size_t>(options.k) * static_cast<size_t>(x.cols)) {
            for (size_t r = 0; r < options.init.size(); r += static_cast<size_t>(x.cols)) {
                scaling->apply_row(options.init.data() + r, options.init.data() + r, x.cols);
            }
        }
    }
    KMeansResult result = pidail::fit_kmeans(x, options, name);
    c.kind_ = Kind::kmeans;
    c.cols_ = x.cols;
    c.count_ = options.k;
    c.threads_ = options.threads;
    c.iterations_ = result.iterations;
    c.labels_ = std::move(result.labels);
    c.centers_ = std::move(result.centers);
    c.inertia_ = result.inertia;
    return c;
}

Clustering Clustering::fit_agglomerative(const StridedPoints& points, const AgglomerativeOptions& options,
                                         bool standardize, const CutRequest& cut, const char* name) {
    FeatureScaling scaling;
    const FeatureScaling* unused = nullptr;
    auto tree = std::make_shared<Tree>();
    tree->points = scaled_copy(points, &unused, scaling, false, standardize, "x");
    tree->metric = options.linkage == Linkage::ward ? Metric::l2 : options.metric;
    const int64_t n = tree->points.rows;
    if (tree->metric == Metric::cosine) reject_zero_points(tree->points, "x", standardize);
    // Check the cut before the expensive part (the count for a threshold
    // needs the tree, so it is resolved again after).
    const std::string threshold_name = message(name, "->distance_threshold");
    const std::string clusters_name = message(name, "->n_clusters");
    resolve_cut(cut, {}, n, threshold_name.c_str(), clusters_name.c_str());
    tree->merges = build_dendrogram(tree->points, options, name);
    const int64_t clusters = resolve_cut(cut, tree->merges, n, threshold_name.c_str(), clusters_name.c_str());
    return from_tree(std::move(tree), scaling, clusters, options.threads);
}

Clustering Clustering::from_tree(std::shared_ptr<const Tree> tree, const FeatureScaling& scaling, int64_t clusters,
                                 int32_t threads) {
    Clustering c;
    c.kind_ = Kind::agglomerative;
    c.cols_ = tree->points.cols;
    c.threads_ = threads;
    c.scaling_ = scaling;
    c.labels_ = cut_dendrogram(tree->merges, tree->points.rows, clusters);
    c.count_ = static_cast<int32_t>(clusters);
    cluster_means(tree->points, c.labels_, c.count_, c.centers_, c.inertia_);
    c.tree_ = std::move(tree);
    return c;
}

Clustering Clustering::cut(const CutRequest& request, const char* threshold_name, const char* clusters_name) const {
    const int64_t clusters = resolve_cut(request, tree_->merges, tree_->points.rows, threshold_name, clusters_name);
    return from_tree(tree_, scaling_, clusters, threads_);
}

std::vector<float> Clustering::centers() const {
    std::vector<float> out(centers_.size());
    for (size_t r = 0; r < centers_.size(); r += static_cast<size_t>(cols_)) {
        scaling_.invert_row(centers_.data() + r, out.data() + r, cols_);
    }
    return out;
}

NearestCentre Clustering::nearest_centre() const {
    return NearestCentre(scaling_, centers_, cols_, kind_ == Kind::kmeans ? Metric::l2 : tree_->metric);
}

std::vector<int32_t> Clustering::predict(const StridedPoints& points, const char* name) const {
    PointMatrix x = copy_points(points, name);
    if (x.cols != cols_) {
        fail(ErrorKind::shape, name, "->cols is ", x.cols, " but the clustering was fit on points of ", cols_,
             " columns");
    }
    scaling_.apply(x);
    check_point_magnitudes(x, name);
    const Metric metric = kind_ == Kind::kmeans ? Metric::l2 : tree_->metric;
    if (metric == Metric::cosine) reject_zero_points(x, name, !scaling_.identity());
    if (metric == Metric::l2) return nearest_centers(x, centers_, count_, threads_);
    const NearestCentre model = nearest_centre();
    std::vector<int32_t> labels(static_cast<size_t>(x.rows));
    for (int64_t i = 0; i < x.rows; ++i) labels[static_cast<size_t>(i)] = model.label_of_scaled(x.row(i));
    return labels;
}

}  // namespace pidail
