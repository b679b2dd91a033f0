// Output files appear whole or not at all: written to a temporary file beside the target,
// flushed, then renamed over it. On any failure the temporary file is removed.
#pragma once
#include <cstdio>
#include <functional>
#include <string>

namespace tarmac {

// `write` fills the open file and returns false with `error` set on failure. Throws
// InputError naming `path` when the file cannot be written.
void writeFileAtomically(const std::string& path, const std::function<bool(FILE*, std::string& error)>& write);

} // namespace tarmac
