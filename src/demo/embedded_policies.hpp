// The policy files compiled into the library (src/demo/experts/*.pidail):
// the trained experts of the robots, with checkpoints from partway through
// their training. The build lists the folder; each file's bytes are
// included as they are, so the experts are those files exactly.
#pragma once

#include <cstddef>
#include <cstdint>

namespace pidail {

struct EmbeddedPolicy {
    const char* env_id;  // the environment it was trained on
    int64_t steps;       // a checkpoint's environment steps; 0 for the final policy
    const unsigned char* data;
    size_t size;
};

// Every embedded policy, finals and checkpoints, in no particular order.
const EmbeddedPolicy* embedded_policies(size_t* count);

}  // namespace pidail
