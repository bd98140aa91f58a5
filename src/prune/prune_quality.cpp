#include "core/error.hpp"
#include "prune/prune.hpp"

namespace pidail {

PruneQuality prune_quality(const PruneReport& report, const Dataset& ds) {
    if (!ds.has_deviated()) {
        fail(ErrorKind::unsupported, "ds has no deviated flags, so there is nothing to score the pruning against");
    }
    if (static_cast<int64_t>(report.keep.size()) != ds.size()) {
        fail(ErrorKind::shape, "ds holds ", ds.size(), " transitions but the report is of ", report.keep.size(),
             ": pass the dataset that was pruned");
    }
    PruneQuality q;
    const std::vector<uint8_t>& deviated = ds.columns().deviated;
    for (size_t i = 0; i < report.keep.size(); ++i) {
        const bool removed = report.keep[i] == 0;
        const bool bad = deviated[i] != 0;
        if (removed) {
            ++(bad ? q.true_pos : q.false_pos);
        } else {
            ++(bad ? q.false_neg : q.true_neg);
        }
    }
    auto ratio = [](int64_t a, int64_t b) { return b == 0 ? 0.0 : static_cast<double>(a) / static_cast<double>(b); };
    q.precision = ratio(q.true_pos, q.true_pos + q.false_pos);
    q.recall = ratio(q.true_pos, q.true_pos + q.false_neg);
    q.f1 = q.precision + q.recall == 0.0 ? 0.0 : 2.0 * q.precision * q.recall / (q.precision + q.recall);
    return q;
}

}  // namespace pidail
