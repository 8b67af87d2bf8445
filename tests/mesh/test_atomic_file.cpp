#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "tetfront/mesh/atomic_file.hpp"

namespace tetfront {
namespace {

namespace fs = std::filesystem;

// A fresh folder per test, removed at the end.
class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tetfront-atomic-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  std::size_t entries() const {
    return static_cast<std::size_t>(
        std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  fs::path dir_;
};

TEST_F(AtomicFile, WritesTheContentAndLeavesNoTemporary) {
  const fs::path f = dir_ / "out.mesh";
  write_file_atomically(f, [](std::ostream& o) { o << "MeshVersionFormatted 2\n"; });
  EXPECT_EQ(read(f), "MeshVersionFormatted 2\n");
  EXPECT_EQ(entries(), 1u);
  // Again over it: replaced whole.
  write_file_atomically(f, [](std::ostream& o) { o << "x"; });
  EXPECT_EQ(read(f), "x");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, AWriterThatThrowsLeavesTheOldFileAndNoTemporary) {
  const fs::path f = dir_ / "out.mesh";
  EXPECT_THROW(write_file_atomically(f,
                                     [](std::ostream& o) {
                                       o << "half";
                                       throw std::runtime_error("stop");
                                     }),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(f));
  EXPECT_EQ(entries(), 0u);
  {
    std::ofstream(f) << "old";
  }
  EXPECT_THROW(write_file_atomically(f, [](std::ostream&) { throw std::logic_error("stop"); }),
               std::logic_error);
  EXPECT_EQ(read(f), "old");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, AFolderThatIsNotThereIsAnErrorNamingTheFile) {
  const fs::path f = dir_ / "missing" / "out.mesh";
  try {
    write_file_atomically(f, [](std::ostream& o) { o << "x"; });
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(), 0u);
}

}  // namespace
}  // namespace tetfront
