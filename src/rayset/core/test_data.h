#pragma once

#include <cstdlib>

#include <gtest/gtest.h>

// For tests only. Data from outside the repository (opencv-doc's bunny and Aloe) may be missing:
// the test is then skipped, unless the environment sets RAYSET_REQUIRE_TEST_DATA (CI does), where
// a missing file fails the test instead of hiding it. A statement: it returns from the test.
#define RAYSET_SKIP_WITHOUT_DATA(available, what)                                      \
  do {                                                                                 \
    if (available) break;                                                              \
    if (std::getenv("RAYSET_REQUIRE_TEST_DATA") != nullptr)                            \
      GTEST_FAIL() << (what) << " is not installed (RAYSET_REQUIRE_TEST_DATA is set)"; \
    GTEST_SKIP() << (what) << " is not installed";                                     \
  } while (false)
