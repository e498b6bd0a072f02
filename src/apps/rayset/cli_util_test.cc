#include "apps/rayset/cli_util.h"

#include <array>
#include <filesystem>
#include <fstream>
#include <string>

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

// The one parser of WxH: it read sizes with %d, so that 4294967297x1 wrapped round to 1x1.
TEST(CliUtilTest, ParseSizeReadsWxHWithinTheLimits) {
  EXPECT_EQ(ParseSize("640x480", "--size"), (std::array<int, 2>{640, 480}));
  EXPECT_EQ(ParseGrid("3X2", "--grid"), (std::array<int, 2>{3, 2}));
  EXPECT_THROW(ParseGrid("1000x1000", "--grid"), InputError);
  EXPECT_EQ(ParseSize("65536x4096", "--size"), (std::array<int, 2>{65536, 4096}));
  const auto message = [](const std::string& text) {
    try {
      ParseSize(text, "--size");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  for (const std::string text : {"", "x", "640", "640x", "x480", "640x480x3", "640 x 480", "+6x4",
                                 "-6x4", "6x-4", "6.5x4", "0x4"})
    EXPECT_NE(message(text).find(text == "0x4" ? "must be positive" : "must look like 640x480"),
              std::string::npos)
        << "'" << text << "': " << message(text);
  EXPECT_EQ(message("4294967297x1"), "--size '4294967297x1': 4294967297 is too large");
  EXPECT_EQ(message("99999999999999999999x1"),
            "--size '99999999999999999999x1': 99999999999999999999 is too large");
  EXPECT_EQ(message("65537x1"), "--size: size 65537x1 exceeds the limit of 65536 px a side");
  EXPECT_EQ(message("65536x4097"),
            "--size: size 65536x4097 exceeds the limit of 268435456 pixels (256 Mpx)");
}

// Failed commands left their output folder behind, empty: it was made before the input was
// checked.
TEST(CliTest, AFailedCommandLeavesNoOutputFolderItMade) {
  const std::string dir = testing::FreshTempDir("cli_no_empty_folders");
  testing::ExpectOneLineError(
      "scene render default --cameras " + dir + "/none.json -o " + dir + "/new/folder",
      "none.json: no such file");
  testing::ExpectOneLineError("lightfield render " + dir + "/none.slab -o " + dir + "/new/views",
                              "none.slab");
  EXPECT_FALSE(std::filesystem::exists(dir + "/new"));
  // A folder that was there before stays.
  std::filesystem::create_directories(dir + "/old");
  testing::ExpectOneLineError("lightfield render " + dir + "/none.slab -o " + dir + "/old",
                              "none.slab");
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/old"));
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
