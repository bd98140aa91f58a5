#include "data/python_json.hpp"

#include <cctype>
#include <cstring>

namespace pidail {
namespace {

// A token only counts when it stands alone: "NaNa" or "xInfinity" are left
// for the JSON parser to reject.
bool is_word_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

bool token_at(const std::string& text, size_t at, const char* token) {
    const size_t n = std::strlen(token);
    if (text.compare(at, n, token) != 0) return false;
    const bool starts_alone = at == 0 || !is_word_char(text[at - 1]);
    const bool ends_alone = at + n == text.size() || !is_word_char(text[at + n]);
    return starts_alone && ends_alone;
}

}  // namespace

std::string python_json_to_rfc8259(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    bool in_string = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            out += c;
            if (c == '\\' && i + 1 < text.size()) {
                out += text[++i];  // an escaped character, possibly a quote
            } else if (c == '"') {
                in_string = false;
            }
            continue;
        }
        if (c == '"') {
            in_string = true;
            out += c;
        } else if (token_at(text, i, "-Infinity")) {
            out += "null";
            i += std::strlen("-Infinity") - 1;
        } else if (token_at(text, i, "Infinity")) {
            out += "null";
            i += std::strlen("Infinity") - 1;
        } else if (token_at(text, i, "NaN")) {
            out += "null";
            i += std::strlen("NaN") - 1;
        } else {
            out += c;
        }
    }
    return out;
}

}  // namespace pidail
