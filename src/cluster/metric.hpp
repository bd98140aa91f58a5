// The agglomerative clusterer's vocabulary.
#pragma once

namespace pidail {

enum class Metric { l2, l1, cosine };
enum class Linkage { single, complete, average, ward };

const char* metric_name(Metric m);
const char* linkage_name(Linkage l);

}  // namespace pidail
