// Hostile JSON: nesting past the limit is refused while parsing (before any
// recursive copy, print or destructor could run out of stack), failures name
// where they happened, and descriptions of values in messages stay short.
#include "core/bounded_json.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <pthread.h>

#include <string>

#include "../data/expect_pidail_error.hpp"

namespace pidail {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;

std::string nested_lists(size_t depth) {
    return std::string(depth, '[') + std::string(depth, ']');
}

TEST(BoundedJson, ParsesWhatIsWithinTheLimits) {
    const json j = parse_bounded_json(R"({"a": [1, {"b": [2.5, "x"]}]})", "t.json", JsonLimits{});
    EXPECT_EQ(j["a"][1]["b"][1], "x");
    EXPECT_NO_THROW(parse_bounded_json(nested_lists(32), "t.json", JsonLimits{}));
}

TEST(BoundedJson, RefusesNestingPastTheLimit) {
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "nests lists and objects more than 32 levels deep",
                        parse_bounded_json(nested_lists(33), "t.json", JsonLimits{}));
    // 100,000 deep used to overflow the stack of the error path.
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "more than 32 levels",
                        parse_bounded_json("{\"seeds\": " + nested_lists(100000) + "}", "t.json", JsonLimits{}));
}

TEST(BoundedJson, TheErrorKindIsTheCallers) {
    EXPECT_PIDAIL_ERROR(ErrorKind::format, "'m.json': the file is not valid JSON",
                        parse_bounded_json("{", "m.json", JsonLimits{8, ErrorKind::format, "the file"}));
}

TEST(BoundedJson, ANumberOutOfRangeNamesItsPath) {
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "config.seeds holds a number out of range",
                        parse_bounded_json(R"({"seeds": 1e999})", "t.json", JsonLimits{}));
    EXPECT_PIDAIL_ERROR(
        ErrorKind::invalid_argument, "config.learner.hidden[2] holds a number out of range",
        parse_bounded_json(R"({"learner": {"x": [1], "hidden": [64, 64, -1e400]}})", "t.json", JsonLimits{}));
}

TEST(BoundedJson, SyntaxErrorsSayWhere) {
    EXPECT_PIDAIL_ERROR(ErrorKind::invalid_argument, "config is not valid JSON (at config.pruners[1].x)",
                        parse_bounded_json(R"({"pruners": [{}, {"x": }]})", "t.json", JsonLimits{}));
}

TEST(BoundedJson, DeepPathsAreShortenedInMessages) {
    std::string text;
    for (int i = 0; i < 30; ++i) text += "{\"k\": ";
    text += "1e999";
    for (int i = 0; i < 30; ++i) text += "}";
    try {
        parse_bounded_json(text, "t.json", JsonLimits{});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_THAT(e.what(), HasSubstr("config.k.k.k….k.k.k holds"));
        EXPECT_LT(std::string(e.what()).size(), 300u);
    }
}

TEST(BoundedJson, DescriptionsStayShort) {
    EXPECT_EQ(describe_json(json(3)), "3");
    EXPECT_EQ(describe_json(json::parse(R"([1, "a"])")), R"([1,"a"])");
    EXPECT_EQ(describe_json(json::parse(R"({"a": 1})")), R"({"a":1})");
    json big = json::array();
    for (int i = 0; i < 100000; ++i) big.push_back(i);
    const std::string d = describe_json(big);
    EXPECT_LT(d.size(), 120u);
    EXPECT_THAT(d, HasSubstr("(100000 values)"));
    EXPECT_LT(describe_json(json(std::string(100000, 'x'))).size(), 120u);
    json deep = json::array();
    for (int i = 0; i < 1000; ++i) deep = json::array({deep});
    EXPECT_LT(describe_json(deep).size(), 120u);
    EXPECT_THAT(describe_json(json(std::string("\xff"))), Not(HasSubstr("\xff")));
}

// 2,000 levels on a thread with a 256 KB stack crashed before the limit.
TEST(BoundedJson, DeepInputIsRefusedOnASmallStack) {
    struct Job {
        bool refused = false;
    } job;
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    pthread_attr_setstacksize(&attr, 256 * 1024);
    pthread_t thread;
    const auto run = [](void* p) -> void* {
        try {
            parse_bounded_json("{\"seeds\": " + nested_lists(2000) + "}", "t.json", JsonLimits{});
        } catch (const Error&) {
            static_cast<Job*>(p)->refused = true;
        }
        return nullptr;
    };
    ASSERT_EQ(pthread_create(&thread, &attr, run, &job), 0);
    pthread_join(thread, nullptr);
    pthread_attr_destroy(&attr);
    EXPECT_TRUE(job.refused);
}

}  // namespace
}  // namespace pidail
