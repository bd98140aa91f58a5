// Reading JSON that anyone may have written (experiment configs, Minari
// metadata) without letting it decide how deep the stack or how long an
// error message grows.
//
// nlohmann's parser keeps its own stack, but copying, printing, comparing
// and destroying a json value recurse once per level of nesting, so a
// document 100,000 lists deep overflows the caller's stack later, often in
// the error path. parse_bounded_json refuses such a document while parsing.
// It also turns every failure of the parse (syntax, a number past double's
// range such as 1e999) into an Error of the caller's kind that names where
// in the document it happened, instead of an escaping json exception.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

#include "core/error.hpp"

namespace pidail {

struct JsonLimits {
    int max_depth = 32;                            // containers inside containers, the outermost counting 1
    ErrorKind kind = ErrorKind::invalid_argument;  // the kind of every error raised
    std::string root = "config";                   // how paths in messages start ("config.seeds[2]")
};

// Parses `text`; `source` names it in messages (a path, or "config").
nlohmann::json parse_bounded_json(const std::string& text, const std::string& source, const JsonLimits& limits);

// A short, printable account of `value` for an error message: scalars as
// JSON (long strings cut), small containers in full, larger ones cut with
// "…" and their size. Never longer than about `budget` characters, whatever
// the value's size or depth.
std::string describe_json(const nlohmann::json& value, size_t budget = 80);

}  // namespace pidail
