#include "oasis/base/atomic_file.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace oasis {
namespace {

std::string Read(const std::string& path) {
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  return text.str();
}

std::filesystem::path ScratchFolder(const std::string& name) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("oasis_atomic_file_test_" + name + "_" +
                                                std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

TEST(AtomicFileTest, WritesTheWholeContentsAndReplacesAnOldFile) {
  const std::filesystem::path folder = ScratchFolder("replace");
  const std::string path = (folder / "result.json").string();
  ASSERT_TRUE(WriteFileAtomically(path, "first\n").ok());
  EXPECT_EQ(Read(path), "first\n");
  const std::string big(1 << 20, 'x');
  ASSERT_TRUE(WriteFileAtomically(path, big).ok());
  EXPECT_EQ(Read(path), big);
  // Nothing but the result is left in the folder.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    EXPECT_EQ(entry.path().filename(), "result.json");
    ++files;
  }
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(folder);
}

TEST(AtomicFileTest, AFailedWriteNamesThePathAndLeavesTheOldFile) {
  const std::filesystem::path folder = ScratchFolder("fail");
  // A folder cannot be renamed over by a file: the write fails after the temporary is written.
  const std::filesystem::path taken = folder / "taken";
  std::filesystem::create_directories(taken / "inside");
  const Status over_folder = WriteFileAtomically(taken.string(), "contents");
  ASSERT_FALSE(over_folder.ok());
  EXPECT_EQ(over_folder.code(), StatusCode::kUnavailable);
  EXPECT_NE(over_folder.message().find(taken.string()), std::string::npos) << over_folder.message();
  EXPECT_TRUE(std::filesystem::is_directory(taken / "inside"));
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1) << "the temporary file was left behind";
  // A folder that does not exist: nothing is created.
  const std::string missing = (folder / "no" / "such" / "result.json").string();
  const Status nowhere = WriteFileAtomically(missing, "contents");
  ASSERT_FALSE(nowhere.ok());
  EXPECT_NE(nowhere.message().find(missing), std::string::npos) << nowhere.message();
  EXPECT_FALSE(std::filesystem::exists(folder / "no"));
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace oasis
