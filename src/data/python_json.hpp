// Python's json module writes float('inf'), float('-inf') and float('nan') as
// the bare tokens Infinity, -Infinity and NaN (json.dumps' default
// allow_nan=True). Minari's metadata.json holds them in unbounded Box limits,
// but RFC 8259 JSON has no such tokens, so strict parsers reject the file.
#pragma once

#include <string>

namespace pidail {

// `text` with every bare Infinity, -Infinity and NaN token outside strings
// replaced by null, so that any RFC 8259 parser reads it. Text inside string
// literals (e.g. a double-encoded space, or a description mentioning NaN) is
// left untouched; a double-encoded space is itself passed through this
// function after the outer parse.
std::string python_json_to_rfc8259(const std::string& text);

}  // namespace pidail
