// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of hovcov/io/output_file.hpp: whole files or nothing.
#include "hovcov/io/output_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace hovcov::io {
namespace {

namespace fs = std::filesystem;

class OutputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hovcov_output_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  std::size_t entries() { return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {})); }
  fs::path dir_;
};

TEST_F(OutputFile, WritesAndReplaces) {
  const fs::path file = dir_ / "a.json";
  write_output(file.string(), "first\n");
  EXPECT_EQ(read(file), "first\n");
  write_output(file.string(), "second");
  EXPECT_EQ(read(file), "second");
  EXPECT_EQ(entries(), 1u);  // no temporary left
}

TEST_F(OutputFile, EmptyContent) {
  const fs::path file = dir_ / "empty";
  write_output(file.string(), "");
  EXPECT_TRUE(fs::exists(file));
  EXPECT_EQ(fs::file_size(file), 0u);
}

TEST_F(OutputFile, MissingDirectoryIsAnIoErrorAndLeavesNothing) {
  const fs::path file = dir_ / "missing" / "a.json";
  EXPECT_THROW(write_output(file.string(), "x"), IoError);
  EXPECT_EQ(entries(), 0u);
  try {
    write_output(file.string(), "x");
  } catch (const IoError& e) {
    EXPECT_EQ(e.path(), file.string());
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
  }
}

TEST_F(OutputFile, DestinationIsADirectory) {
  const fs::path sub = dir_ / "sub";
  fs::create_directories(sub);
  EXPECT_THROW(write_output(sub.string(), "x"), IoError);
  EXPECT_EQ(entries(), 1u);  // only sub itself: the temporary is gone
  EXPECT_TRUE(fs::is_directory(sub));
}

TEST_F(OutputFile, RelativeNameInTheWorkingDirectory) {
  const fs::path old = fs::current_path();
  fs::current_path(dir_);
  write_output("plain.txt", "abc");
  fs::current_path(old);
  EXPECT_EQ(read(dir_ / "plain.txt"), "abc");
}

TEST_F(OutputFile, SymlinkToAFileKeepsTheLink) {
  const fs::path target = dir_ / "target.json";
  const fs::path link = dir_ / "link.json";
  write_output(target.string(), "old");
  fs::create_symlink(target, link);
  write_output(link.string(), "new");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read(target), "new");
  EXPECT_EQ(entries(), 2u);
}

TEST_F(OutputFile, DeviceIsWrittenInPlace) {
  // Through a link in the test directory, so that a regression replaces only the link.
  const fs::path link = dir_ / "null";
  fs::create_symlink("/dev/null", link);
  write_output(link.string(), "discarded");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_TRUE(fs::is_character_file(link));
  EXPECT_EQ(entries(), 1u);
}

}  // namespace
}  // namespace hovcov::io
