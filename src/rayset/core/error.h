#pragma once

#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace rayset {

// Failures the library reports. The CLI maps InputError to exit code 2 (bad input: a missing or
// corrupt file, malformed JSON, a value out of range) and any other Error to exit code 1.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

class InputError : public Error {
 public:
  explicit InputError(const std::string& what) : Error(what) {}
};

// Throws InputError with a formatted message when `condition` does not hold. For checks on
// user-supplied values, which must stay in Release builds; the message names value and bound.
template <typename... Args>
void CheckInput(bool condition, fmt::format_string<Args...> format, Args&&... args) {
  if (!condition) throw InputError(fmt::format(format, std::forward<Args>(args)...));
}

}  // namespace rayset
