// The parts of a Minari dataset's data/metadata.json the importer needs:
// the storage format and the observation and action spaces, which Minari
// writes as JSON strings inside the JSON (double-encoded), with Python's bare
// Infinity/-Infinity/NaN tokens in Box limits.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pidail {

struct MinariSpace {
    // `absent` when metadata.json has no such key; `type` is Minari's space
    // name ("Box", "Discrete", "Dict", "Tuple", "MultiDiscrete", ...).
    bool absent = true;
    std::string type;
    int64_t n = 0;               // Discrete
    int64_t start = 0;           // Discrete
    std::vector<int64_t> shape;  // Box
};

struct MinariMetadata {
    bool present = false;     // whether metadata.json exists
    std::string path;         // where it was looked for
    std::string data_format;  // "hdf5", "arrow", "parquet"; empty when not given
    MinariSpace observation_space;
    MinariSpace action_space;
};

// Reads `path` (a metadata.json); a missing file gives present = false, a
// malformed one Error(format) naming the file and the key.
MinariMetadata read_minari_metadata(const std::string& path);

// Parses `text`, the contents of a metadata.json; `path` names it in the
// result and in messages. Malformed text is Error(format), never anything
// else (read_minari_metadata's parser, also the fuzz target's entry point).
MinariMetadata parse_minari_metadata(const std::string& text, const std::string& path);

}  // namespace pidail
