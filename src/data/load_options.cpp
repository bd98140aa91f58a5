#include "data/load_options.hpp"

#include "core/checked_math.hpp"
#include "core/error.hpp"
#include "core/system_memory.hpp"
#include "data/dataset.hpp"

namespace pidail {

uint64_t LoadOptions::effective_memory_limit() const {
    return memory_limit != 0 ? memory_limit : default_memory_limit();
}

void check_memory_plan(const LoadOptions& options, const DatasetShape& shape, uint64_t transitions,
                       const char* source) {
    const uint64_t limit = options.effective_memory_limit();
    uint64_t bytes = 0;
    if (!checked_mul(transitions, shape.bytes_per_transition(), &bytes) || bytes > limit) {
        fail(ErrorKind::out_of_memory, "'", source, "' holds ", transitions, " transitions of ",
             shape.bytes_per_transition(), " bytes each, more than the memory limit of ", limit,
             " bytes (raise memory_limit in pidail_dataset_load_def to load it)");
    }
}

}  // namespace pidail
