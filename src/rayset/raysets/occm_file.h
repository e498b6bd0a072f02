#pragma once

#include <string>

#include "rayset/raysets/occm.h"

namespace rayset::raysets {

// The `.occm` file (docs/formats.md, "OCCM file"), a binary container (core/io/binary_container.h)
// of version kOccmFileVersion. Write throws InputError when the file cannot be written; Read
// throws InputError naming the file when it is missing, foreign, of another version, truncated,
// or corrupt.
inline constexpr std::uint32_t kOccmFileVersion = 3;
void WriteOccm(const std::string& path, const Occm& occm);
Occm ReadOccm(const std::string& path);
// Whether the file at `path` starts with the .occm magic (false when it cannot be read).
bool HasOccmMagic(const std::string& path);

}  // namespace rayset::raysets
