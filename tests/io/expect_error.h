// Asserting that a call throws isd::Error with a given exit code and a message naming something
// (normally the offending file), so each bad-input test checks both the category and the wording.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "core/error.h"

#define ISD_EXPECT_ERROR(statement, expected_code, expected_substring)                        \
  do {                                                                                        \
    try {                                                                                     \
      statement;                                                                              \
      ADD_FAILURE() << "expected isd::Error from: " #statement;                               \
    } catch (const isd::Error& error_) {                                                      \
      EXPECT_EQ(static_cast<int>(error_.code()), static_cast<int>(expected_code))             \
          << "message: " << error_.what();                                                    \
      EXPECT_NE(std::string(error_.what()).find(expected_substring), std::string::npos)       \
          << "message '" << error_.what() << "' does not mention '" << (expected_substring)   \
          << "'";                                                                             \
    }                                                                                         \
  } while (0)
