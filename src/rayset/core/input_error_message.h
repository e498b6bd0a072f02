#pragma once

#include <functional>
#include <string>

#include "rayset/core/error.h"

namespace rayset {

// For tests only: the message of the InputError that `f` throws, or "(no InputError)" when it
// throws none, so that a test can compare the whole message with the one it expects.
inline std::string InputErrorMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

}  // namespace rayset
