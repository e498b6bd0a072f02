#include "rayset/core/io/atomic_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset {
namespace {
namespace fs = std::filesystem;

std::string FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("rayset_atomic_file_test_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string Contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int CountEntries(const std::string& dir) {
  return int(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(AtomicFileTest, OldContentsStayUntilCommitReplacesThemWhole) {
  const std::string dir = FreshDir("commit");
  const std::string path = dir + "/out.json";
  std::ofstream(path) << "old";
  AtomicFile file(path);
  file.OpenStream() << "new contents";
  // The temporary lies beside the output, hidden, with the output's extension.
  const fs::path temp(file.temp_path());
  EXPECT_EQ(temp.parent_path(), fs::path(dir));
  EXPECT_EQ(temp.filename().string().front(), '.');
  EXPECT_EQ(temp.extension(), ".json");
  EXPECT_EQ(Contents(path), "old");
  file.Commit();
  EXPECT_EQ(Contents(path), "new contents");
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_EQ(CountEntries(dir), 1);
}

TEST(AtomicFileTest, WithoutCommitTheTemporaryGoesAndTheOutputIsUntouched) {
  const std::string dir = FreshDir("abandon");
  const std::string path = dir + "/out.pfm";
  std::ofstream(path) << "old";
  try {
    AtomicFile file(path);
    file.OpenStream() << "half";
    EXPECT_TRUE(fs::exists(file.temp_path()));
    throw std::runtime_error("a writer fails half-way");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(Contents(path), "old");
  EXPECT_EQ(CountEntries(dir), 1);
}

TEST(AtomicFileTest, RemoveFilesInProgressRemovesOnlyUncommittedTemporaries) {
  const std::string dir = FreshDir("signal");
  AtomicFile done(dir + "/done.txt");
  done.OpenStream() << "done";
  done.Commit();
  AtomicFile pending(dir + "/pending.txt");
  pending.OpenStream() << "half";
  RemoveFilesInProgress();
  EXPECT_FALSE(fs::exists(pending.temp_path()));
  EXPECT_EQ(Contents(dir + "/done.txt"), "done");
}

TEST(AtomicFileTest, FailuresNameTheOutput) {
  const std::string dir = FreshDir("fail");
  AtomicFile missing_folder(dir + "/no/such/folder/out.png");
  try {
    missing_folder.OpenStream();
    ADD_FAILURE() << "opened a file in a missing folder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("out.png: cannot write"), std::string::npos) << e.what();
  }
  fs::create_directories(dir + "/a_folder");
  AtomicFile over_folder(dir + "/a_folder");
  over_folder.OpenStream() << "x";
  EXPECT_THROW(over_folder.Commit(), InputError);
  EXPECT_TRUE(fs::is_directory(dir + "/a_folder"));
}

}  // namespace
}  // namespace rayset
