#include "tetfront/mesh/atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <string>

namespace tetfront {

void write_file_atomically(const std::filesystem::path& file,
                           const std::function<void(std::ostream&)>& write) {
  namespace fs = std::filesystem;
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  // Unique per process and call: the pid and a counter.
  static thread_local unsigned counter = 0;
  // Appended to one string: `"." + string&&` trips GCC 12's false -Wrestrict (bug 105651).
  std::string name = ".";
  name += file.filename().string();
  name += ".tmp.";
  name += std::to_string(::getpid());
  name += '.';
  name += std::to_string(counter++);
  const fs::path tmp = dir / name;
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw std::runtime_error(file.string() + ": cannot create the file");
      write(out);
      out.flush();
      if (!out) throw std::runtime_error(file.string() + ": write failed");
    }
    std::error_code ec;
    fs::rename(tmp, file, ec);
    if (ec) throw std::runtime_error(file.string() + ": cannot move into place: " + ec.message());
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
}

}  // namespace tetfront
