#include "cluster/dendrogram.hpp"

#include <algorithm>
#include <numeric>

namespace pidail {
namespace {

// Union-find over the points with path halving; roots are points.
class PointSets {
public:
    explicit PointSets(int64_t n) : parent_(static_cast<size_t>(n)) {
        std::iota(parent_.begin(), parent_.end(), int64_t{0});
    }
    int64_t find(int64_t p) {
        while (parent_[static_cast<size_t>(p)] != p) {
            int64_t& up = parent_[static_cast<size_t>(p)];
            up = parent_[static_cast<size_t>(up)];
            p = up;
        }
        return p;
    }
    int64_t join(int64_t a, int64_t b) {
        a = find(a);
        b = find(b);
        parent_[static_cast<size_t>(b)] = a;
        return a;
    }

private:
    std::vector<int64_t> parent_;
};

}  // namespace

std::vector<Merge> make_dendrogram(std::vector<SlotMerge> merges, int64_t n) {
    std::stable_sort(merges.begin(), merges.end(),
                     [](const SlotMerge& l, const SlotMerge& r) { return l.distance < r.distance; });
    PointSets sets(n);
    // The cluster id and size currently owned by each set's root.
    std::vector<int64_t> id(static_cast<size_t>(n));
    std::vector<int64_t> size(static_cast<size_t>(n), 1);
    std::iota(id.begin(), id.end(), int64_t{0});
    std::vector<Merge> z(merges.size());
    for (size_t i = 0; i < merges.size(); ++i) {
        const int64_t rx = sets.find(merges[i].x);
        const int64_t ry = sets.find(merges[i].y);
        const int64_t ix = id[static_cast<size_t>(rx)];
        const int64_t iy = id[static_cast<size_t>(ry)];
        Merge& m = z[i];
        m.a = std::min(ix, iy);
        m.b = std::max(ix, iy);
        m.distance = merges[i].distance;
        m.size = size[static_cast<size_t>(rx)] + size[static_cast<size_t>(ry)];
        const int64_t root = sets.join(rx, ry);
        id[static_cast<size_t>(root)] = n + static_cast<int64_t>(i);
        size[static_cast<size_t>(root)] = m.size;
    }
    return z;
}

int64_t clusters_at_threshold(const std::vector<Merge>& z, int64_t n, double threshold) {
    int64_t at_or_above = 0;
    for (const Merge& m : z) at_or_above += m.distance >= threshold ? 1 : 0;
    return std::min<int64_t>(n, at_or_above + 1);
}

std::vector<int32_t> cut_dendrogram(const std::vector<Merge>& z, int64_t n, int64_t clusters) {
    // A point of each cluster id, so merges can be replayed on points.
    std::vector<int64_t> point_of(static_cast<size_t>(n) + z.size());
    std::iota(point_of.begin(), point_of.begin() + n, int64_t{0});
    for (size_t i = 0; i < z.size(); ++i) point_of[static_cast<size_t>(n) + i] = point_of[static_cast<size_t>(z[i].a)];
    PointSets sets(n);
    const auto applied = static_cast<size_t>(n - clusters);
    for (size_t i = 0; i < applied && i < z.size(); ++i) {
        sets.join(point_of[static_cast<size_t>(z[i].a)], point_of[static_cast<size_t>(z[i].b)]);
    }
    std::vector<int32_t> label_of_root(static_cast<size_t>(n), -1);
    std::vector<int32_t> labels(static_cast<size_t>(n));
    int32_t next = 0;
    for (int64_t p = 0; p < n; ++p) {
        int32_t& l = label_of_root[static_cast<size_t>(sets.find(p))];
        if (l < 0) l = next++;
        labels[static_cast<size_t>(p)] = l;
    }
    return labels;
}

}  // namespace pidail
