// Options shared by the dataset file loaders.
#pragma once

#include <cstdint>

namespace pidail {

enum class FileFormat { automatic, npz, minari, d4rl };

struct LoadOptions {
    FileFormat format = FileFormat::automatic;
    // Most bytes the loaded dataset may take; 0 means default_memory_limit().
    uint64_t memory_limit = 0;
    // D4RL files without `timeouts`: also end an episode after this many
    // steps (D4RL's own `_max_episode_steps` rule); 0: only at terminals.
    int64_t max_episode_steps = 0;

    uint64_t effective_memory_limit() const;
};

struct DatasetShape;

// Throws Error(out_of_memory) when `transitions` transitions of `shape` would
// take more than the limit; `source` names the file for the message.
void check_memory_plan(const LoadOptions& options, const DatasetShape& shape, uint64_t transitions, const char* source);

}  // namespace pidail
