// Test helper: the one-line message of the error a call throws.
#pragma once
#include <functional>
#include <string>

#include "core/error.h"

namespace wc::test_support {

// The message of the E (wc::Error or a subclass) that f throws, "" when it throws none; *code
// gets its exit code. Other exceptions pass through (the test fails on them).
template <class E = Error>
std::string error_of(const std::function<void()>& f, int* code = nullptr) {
  try {
    f();
  } catch (const E& e) {
    if (code) *code = e.exit_code();
    return e.what();
  }
  return "";
}

}  // namespace wc::test_support
