// Test helper: runs a call and expects an InputError whose message holds every fragment
// (the key's name, the allowed range, the file...).
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "dem/errors.hpp"

namespace repose::testing {

template <class F>
void expect_input_error(F&& f, std::initializer_list<std::string> fragments) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const auto& frag : fragments) EXPECT_NE(msg.find(frag), std::string::npos) << msg;
  }
}

}  // namespace repose::testing
