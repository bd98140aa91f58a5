// EXPECT_PIDAIL_ERROR(kind, fragment, statement): the statement must throw
// pidail::Error of `kind` whose message contains `fragment`. Shared by the
// unit tests of src/data.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"

#define EXPECT_PIDAIL_ERROR(KIND, FRAGMENT, STATEMENT)                                            \
    do {                                                                                          \
        try {                                                                                     \
            STATEMENT;                                                                            \
            ADD_FAILURE() << "no error thrown; expected one containing \"" << (FRAGMENT) << "\""; \
        } catch (const ::pidail::Error& e_) {                                                     \
            EXPECT_EQ(e_.kind(), (KIND)) << e_.what();                                            \
            EXPECT_THAT(e_.what(), ::testing::HasSubstr(FRAGMENT));                               \
        }                                                                                         \
    } while (false)
