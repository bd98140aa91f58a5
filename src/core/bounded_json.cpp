#include "core/bounded_json.hpp"

#include <vector>

namespace pidail {

namespace {

using nlohmann::json;

// Where the parser is: one frame per open container, holding the key just
// read (objects) or the index of the element being read (arrays).
class JsonCursor {
public:
    explicit JsonCursor(std::string root) : root_(std::move(root)) {}

    void open(bool is_array) { frames_.push_back(Frame{is_array, {}, 0}); }
    void close() {
        if (!frames_.empty()) frames_.pop_back();
        finished_element();
    }
    void key(const std::string& k) {
        if (!frames_.empty()) frames_.back().key = k;
    }
    void finished_element() {
        if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
    }
    int depth() const { return static_cast<int>(frames_.size()); }

    // The path to the element being read; past a few levels only its first
    // and last steps, so a deep document cannot make the message long.
    std::string path() const {
        std::string p = root_;
        const size_t n = frames_.size();
        for (size_t i = 0; i < n; ++i) {
            if (n > 8 && i == 3) {
                p += "…";
                i = n - 3;
            }
            const Frame& f = frames_[i];
            if (f.is_array) {
                p += "[" + std::to_string(f.index) + "]";
            } else if (!f.key.empty()) {
                p += "." + describe_key(f.key);
            }
        }
        return p;
    }
    const std::string& root() const { return root_; }

private:
    struct Frame {
        bool is_array;
        std::string key;
        size_t index;
    };
    // Keys are the document's: keep a hostile one from flooding the message.
    static std::string describe_key(const std::string& k) { return k.size() <= 40 ? k : k.substr(0, 40) + "…"; }

    std::string root_;
    std::vector<Frame> frames_;
};

std::string dump_scalar(const json& v) {
    return v.dump(-1, ' ', false, json::error_handler_t::replace);
}

void describe_into(const json& v, std::string& out, size_t budget, int depth) {
    if (v.is_object() || v.is_array()) {
        const bool object = v.is_object();
        out += object ? '{' : '[';
        size_t shown = 0;
        for (auto it = v.begin(); it != v.end(); ++it) {
            if (out.size() >= budget || depth >= 3) {
                out += (shown > 0 ? ",…" : "…");
                out += " (" + std::to_string(v.size()) + (object ? " keys)" : " values)");
                break;
            }
            if (shown > 0) out += ',';
            if (object) {
                std::string k = dump_scalar(json(it.key()));
                if (k.size() > 42) k = k.substr(0, 40) + "…\"";
                out += k + ':';
            }
            describe_into(it.value(), out, budget, depth + 1);
            ++shown;
        }
        out += object ? '}' : ']';
        return;
    }
    std::string s = dump_scalar(v);
    const size_t room = budget > out.size() ? budget - out.size() : 0;
    if (s.size() > room + 8) s = s.substr(0, std::max<size_t>(room, 16)) + "…";
    out += s;
}

}  // namespace

json parse_bounded_json(const std::string& text, const std::string& source, const JsonLimits& limits) {
    JsonCursor cursor(limits.root);
    const json::parser_callback_t track = [&](int, json::parse_event_t event, json& parsed) {
        switch (event) {
            case json::parse_event_t::object_start:
            case json::parse_event_t::array_start:
                if (cursor.depth() >= limits.max_depth) {
                    fail(limits.kind, "'", source, "': ", cursor.path(), " nests lists and objects more than ",
                         limits.max_depth, " levels deep");
                }
                cursor.open(event == json::parse_event_t::array_start);
                break;
            case json::parse_event_t::object_end:
            case json::parse_event_t::array_end: cursor.close(); break;
            case json::parse_event_t::key: cursor.key(parsed.get<std::string>()); break;
            case json::parse_event_t::value: cursor.finished_element(); break;
        }
        return true;
    };
    try {
        return json::parse(text, track);
    } catch (const json::out_of_range& e) {
        // The one the lexer raises is a number past double's range.
        fail(limits.kind, "'", source, "': ", cursor.path(), " holds a number out of range (", e.what(), ")");
    } catch (const json::exception& e) {
        const std::string where = cursor.depth() > 0 ? " (at " + cursor.path() + ")" : "";
        fail(limits.kind, "'", source, "': ", cursor.root(), " is not valid JSON", where, ": ", e.what());
    }
}

std::string describe_json(const json& value, size_t budget) {
    std::string out;
    describe_into(value, out, budget, 0);
    return out;
}

}  // namespace pidail
