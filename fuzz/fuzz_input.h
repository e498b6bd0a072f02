#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "rayset/core/camera.h"
#include "rayset/core/error.h"

namespace rayset::fuzz {

// The parsers under test read files, so each input is written to `name` in a folder of this
// process (created on first use, removed at exit) and the path returned. libFuzzer runs one input
// at a time per process, so one file per target is enough.
std::string WriteFuzzInput(const std::uint8_t* data, std::size_t size, const std::string& name);

// 64 × 48 pixel intrinsics, for the readers that take defaults for what a file leaves out.
Intrinsics SmallIntrinsics();

// The body of every target: writes the input to `name` and calls read(path). Reading succeeds or
// throws InputError (the CLI's exit 2 with a message); anything else escapes and is a finding, as
// are crashes, sanitizer reports, hangs and memory over the limit.
template <typename Read>
int ReadFuzzInput(const std::uint8_t* data, std::size_t size, const std::string& name,
                  const Read& read) {
  const std::string path = WriteFuzzInput(data, size, name);
  try {
    read(path);
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace rayset::fuzz
