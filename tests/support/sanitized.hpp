// Test helper: the sanitized run (make test-sanitize, which sets REPOSE_SANITIZED=1) skips
// the tests that repeat whole pile simulations for their statistics: under AddressSanitizer
// they take minutes each and exercise little code that the kept pile tests do not.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>

#define REPOSE_SKIP_WHEN_SANITIZED()                                                 \
  do {                                                                               \
    if (std::getenv("REPOSE_SANITIZED"))                                             \
      GTEST_SKIP() << "whole piles repeated for statistics: skipped when sanitized"; \
  } while (false)
