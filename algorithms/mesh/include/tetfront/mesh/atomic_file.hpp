// Writing a file so that it either appears complete or not at all: the content goes to a
// temporary file in the same folder, which is renamed over the target only once it is written
// and flushed without error.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

namespace tetfront {

/// Calls write(stream) on a temporary file next to `file`, then renames it to `file`. On any
/// failure (the callback throws, the stream fails, the rename fails) the temporary is removed,
/// `file` is left as it was, and the exception propagates (std::runtime_error for I/O failures,
/// naming the file).
void write_file_atomically(const std::filesystem::path& file,
                           const std::function<void(std::ostream&)>& write);

}  // namespace tetfront
