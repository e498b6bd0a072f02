#include "apps/rayset/cli_util.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "apps/rayset/cli_test_util.h"
#include "rayset/core/error.h"

namespace rayset::cli {
namespace {

TEST(CliUtilTest, RefusesToOverwriteAnInputUnderAnotherName) {
  const std::string dir = testing::FreshTempDir("cli_util");
  const std::string input = JoinPath(dir, "left.png");
  std::ofstream(input) << "x";
  EXPECT_THROW(CheckNotAnInput(dir + "/./left.png", {input}), InputError);
  EXPECT_NO_THROW(CheckNotAnInput(JoinPath(dir, "out.pfm"), {input}));
}

TEST(CliUtilTest, OutputFolderMustNotBeAFile) {
  const std::string dir = testing::FreshTempDir("cli_util_dir");
  const std::string file = JoinPath(dir, "file");
  std::ofstream(file) << "x";
  EXPECT_THROW(PrepareOutputDir(file), InputError);
  PrepareOutputDir(JoinPath(dir, "a/b"));
  EXPECT_TRUE(std::filesystem::is_directory(JoinPath(dir, "a/b")));
}

TEST(CliTest, UnknownSubcommandIsOneLineAndExitCodeTwo) {
  testing::ExpectOneLineError("no-such-command", "subcommand");
}

TEST(CliTest, HelpListsSubcommandsAndSucceeds) {
  const testing::CommandResult result = testing::RunRayset("--help");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.output.find("Usage"), std::string::npos);
}

}  // namespace
}  // namespace rayset::cli
