#include "env/options.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/error.hpp"

namespace pidail {

namespace {

std::string joined(const std::vector<std::string>& keys) {
    std::string out;
    for (const std::string& k : keys) out += (out.empty() ? "" : ", ") + k;
    return out.empty() ? "(none)" : out;
}

}  // namespace

EnvOptions::EnvOptions(const char* text, const std::string& id, const std::vector<std::string>& known) : id_(id) {
    const std::string s = text == nullptr ? std::string() : std::string(text);
    size_t at = 0;
    while (at < s.size()) {
        if (s[at] == ' ' || s[at] == ',' || s[at] == '\t') {
            ++at;
            continue;
        }
        size_t end = at;
        while (end < s.size() && s[end] != ' ' && s[end] != ',' && s[end] != '\t') ++end;
        const std::string pair = s.substr(at, end - at);
        at = end;
        const size_t eq = pair.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == pair.size()) {
            fail(ErrorKind::invalid_argument, "options: '", pair, "' is not key=value (", id_, " knows ", joined(known),
                 ")");
        }
        const std::string key = pair.substr(0, eq);
        if (std::find(known.begin(), known.end(), key) == known.end()) {
            fail(ErrorKind::not_found, "options: ", id_, " has no option '", key, "'; its options are ", joined(known));
        }
        if (values_.count(key) != 0) fail(ErrorKind::invalid_argument, "options: '", key, "' is given twice");
        values_[key] = pair.substr(eq + 1);
    }
}

const std::string* EnvOptions::find(const std::string& key) const {
    const auto it = values_.find(key);
    return it == values_.end() ? nullptr : &it->second;
}

bool EnvOptions::flag(const std::string& key, bool fallback) const {
    const std::string* v = find(key);
    if (v == nullptr) return fallback;
    if (*v == "1" || *v == "true" || *v == "True") return true;
    if (*v == "0" || *v == "false" || *v == "False") return false;
    fail(ErrorKind::invalid_argument, "options: ", key, "=", *v, " is not a boolean (use 0 or 1)");
}

int64_t EnvOptions::integer(const std::string& key, int64_t fallback, int64_t min, int64_t max) const {
    const std::string* v = find(key);
    if (v == nullptr) return fallback;
    errno = 0;
    char* end = nullptr;
    const long long parsed = std::strtoll(v->c_str(), &end, 10);
    if (end == v->c_str() || *end != '\0') {
        fail(ErrorKind::invalid_argument, "options: ", key, "=", *v, " is not an integer");
    }
    if (errno == ERANGE) {
        fail(ErrorKind::invalid_argument, "options: ", key, "=", *v, " is out of range [", min, ", ", max, "]");
    }
    if (parsed < min || parsed > max) {
        fail(ErrorKind::invalid_argument, "options: ", key, "=", *v, " is out of range [", min, ", ", max, "]");
    }
    return parsed;
}

double EnvOptions::real(const std::string& key, double fallback, double min, double max) const {
    const std::string* v = find(key);
    if (v == nullptr) return fallback;
    errno = 0;
    char* end = nullptr;
    const double parsed = std::strtod(v->c_str(), &end);
    // ERANGE with a finite result is an underflow (a denormal, or 0): the
    // value is finite and is taken as parsed.
    const bool overflow = errno == ERANGE && !(std::abs(parsed) < 1.0);
    if (overflow || end == v->c_str() || *end != '\0' || !std::isfinite(parsed)) {
        fail(ErrorKind::invalid_argument, "options: ", key, "=", *v, " is not a finite number");
    }
    if (parsed < min || parsed > max) {
        fail(ErrorKind::invalid_argument, "options: ", key, "=", *v, " is out of range [", min, ", ", max, "]");
    }
    return parsed;
}

}  // namespace pidail
