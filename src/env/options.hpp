// Environment options as users write them: "key=value key=value" (spaces or
// commas between pairs). Each environment declares the keys it knows;
// anything else is Error(not_found) listing the valid keys, and a value
// that does not parse or is out of range is Error(invalid_argument).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace pidail {

class EnvOptions {
public:
    // `text` may be null or empty. `id` names the environment in messages;
    // `known` lists its keys.
    EnvOptions(const char* text, const std::string& id, const std::vector<std::string>& known);

    bool flag(const std::string& key, bool fallback) const;
    int64_t integer(const std::string& key, int64_t fallback, int64_t min, int64_t max) const;
    double real(const std::string& key, double fallback, double min, double max) const;

private:
    const std::string* find(const std::string& key) const;
    std::string id_;
    std::map<std::string, std::string> values_;
};

}  // namespace pidail
