// The message a call throws, or "no error": for tests of error messages.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}
