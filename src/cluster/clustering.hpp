// A finished clustering: labels, and what is needed to label new points
// (centres or cluster means plus the feature scaling) and, for agglomerative
// clusterings, to cut the same dendrogram again. This is what the C handle
// pidail_clustering holds.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "cluster/agglomerative.hpp"
#include "cluster/dendrogram.hpp"
#include "cluster/feature_scaling.hpp"
#include "cluster/kmeans.hpp"
#include "cluster/metric.hpp"
#include "cluster/nearest_centre.hpp"
#include "cluster/points.hpp"

namespace pidail {

// Where to cut a dendrogram: exactly one of the two is set (threshold > 0
// with clusters = 0, or clusters >= 1 with threshold = 0).
struct CutRequest {
    double distance_threshold = 0.0;
    int64_t n_clusters = 2;
};

class Clustering {
public:
    enum class Kind { kmeans, agglomerative };

    // Scales (if asked), checks and fits; `name` names the options struct
    // and `points` the matrix in messages.
    static Clustering fit_kmeans(const StridedPoints& points, KMeansOptions options, bool standardize,
                                 const char* name = "def");
    static Clustering fit_agglomerative(const StridedPoints& points, const AgglomerativeOptions& options,
                                        bool standardize, const CutRequest& cut, const char* name = "def");

    Kind kind() const { return kind_; }
    int64_t size() const { return static_cast<int64_t>(labels_.size()); }
    int32_t count() const { return count_; }
    int32_t cols() const { return cols_; }
    const std::vector<int32_t>& labels() const { return labels_; }
    double inertia() const { return inertia_; }
    int32_t iterations() const { return iterations_; }

    // count x cols, in the caller's feature space.
    std::vector<float> centers() const;

    // Agglomerative only (callers check kind()).
    const std::vector<Merge>& dendrogram() const { return tree_->merges; }
    Clustering cut(const CutRequest& request, const char* threshold_name, const char* clusters_name) const;

    std::vector<int32_t> predict(const StridedPoints& points, const char* name) const;
    // The one-point labelling rule predict applies (for policies acting by
    // cluster, and what their files store).
    NearestCentre nearest_centre() const;

private:
    // What all cuts of one agglomerative fit share.
    struct Tree {
        PointMatrix points;  // scaled as clustered
        std::vector<Merge> merges;
        Metric metric = Metric::l2;
    };

    static Clustering from_tree(std::shared_ptr<const Tree> tree, const FeatureScaling& scaling, int64_t clusters,
                                int32_t threads);

    Kind kind_ = Kind::kmeans;
    int32_t cols_ = 0;
    int32_t count_ = 0;
    int32_t threads_ = 0;
    int32_t iterations_ = 0;
    std::vector<int32_t> labels_;
    std::vector<float> centers_;  // count x cols in the clustered space
    double inertia_ = 0.0;
    FeatureScaling scaling_;
    std::shared_ptr<const Tree> tree_;
};

// The cluster count a request gives for a dendrogram of n points; throws
// Error(invalid_argument) naming the fields for a request that sets both,
// neither, or a value out of range.
int64_t resolve_cut(const CutRequest& request, const std::vector<Merge>& z, int64_t n, const char* threshold_name,
                    const char* clusters_name);

}  // namespace pidail
