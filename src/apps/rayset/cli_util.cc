#include "apps/rayset/cli_util.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string_view>
#include <system_error>

#include <fmt/format.h>

#include "rayset/core/error.h"
#include "rayset/core/limits.h"

namespace rayset::cli {
namespace fs = std::filesystem;

namespace {
// Every folder PrepareOutputDir made, parents before children.
std::vector<fs::path>& FoldersMade() {
  static std::vector<fs::path> made;
  return made;
}

bool SamePath(const std::string& a, const std::string& b) {
  std::error_code error;
  if (fs::exists(a, error) && fs::exists(b, error)) return fs::equivalent(a, b, error);
  return fs::weakly_canonical(a, error) == fs::weakly_canonical(b, error);
}

// "WxH" of two positive decimal integers, each read into 64 bits: a side too large for an int
// is reported, never wrapped as %d wraps it.
std::array<std::int64_t, 2> ParseTwoIntegers(const std::string& text, const std::string& option) {
  const std::size_t x = text.find_first_of("xX");
  const std::array<std::string_view, 2> sides = {
      std::string_view(text).substr(0, x),
      x == std::string::npos ? std::string_view() : std::string_view(text).substr(x + 1)};
  std::array<std::int64_t, 2> values = {0, 0};
  for (int i = 0; i < 2; ++i) {
    const std::string_view side = sides[i];
    const bool digits = !side.empty() && std::all_of(side.begin(), side.end(),
                                                     [](char c) { return c >= '0' && c <= '9'; });
    CheckInput(digits, "{} '{}' must look like 640x480 (two positive integers)", option, text);
    const auto [end, error] = std::from_chars(side.data(), side.data() + side.size(), values[i]);
    CheckInput(error == std::errc() && values[i] <= std::numeric_limits<int>::max(),
               "{} '{}': {} is too large", option, text, side);
  }
  return values;
}
}  // namespace

std::array<int, 2> ParseSize(const std::string& text, const std::string& option) {
  const auto [width, height] = ParseTwoIntegers(text, option);
  CheckImageSize(width, height, option);
  return {int(width), int(height)};
}

std::array<int, 2> ParseGrid(const std::string& text, const std::string& option) {
  const auto [columns, rows] = ParseTwoIntegers(text, option);
  CheckInput(columns > 0 && rows > 0, "{} '{}': a grid needs at least one camera", option, text);
  CheckInput(columns * rows <= kMaxCameras, "{} '{}' exceeds the limit of {} cameras", option, text,
             kMaxCameras);
  return {int(columns), int(rows)};
}

std::array<int, 2> ParseRange(const std::string& text, int count, const std::string& option) {
  const std::size_t colon = text.find(':');
  const auto bound = [&](std::string_view part, int otherwise) {
    if (part.empty()) return otherwise;
    int value = -1;
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    CheckInput(error == std::errc() && end == part.data() + part.size() && value >= 0,
               "{} '{}' must look like A:B (steps A to B - 1; either may be left out)", option,
               text);
    return value;
  };
  const std::string_view all(text);
  const int begin = bound(all.substr(0, colon), 0);
  const int end = colon == std::string::npos ? begin + 1 : bound(all.substr(colon + 1), count);
  CheckInput(begin < end, "{} '{}' is empty", option, text);
  CheckInput(end <= count, "{} '{}' runs past the {} there are (0:{})", option, text, count, count);
  return {begin, end};
}

namespace {

// A validator that accepts what `parse` accepts and refuses the rest with its message.
CLI::Validator ValidatorOf(std::array<int, 2> (*parse)(const std::string&, const std::string&),
                           const std::string& option, const std::string& form) {
  return CLI::Validator(
      [parse, option](std::string& text) {
        try {
          parse(text, option);
          return std::string();
        } catch (const InputError& e) {
          return std::string(e.what());
        }
      },
      form);
}

}  // namespace

CLI::Validator SizeValidator(const std::string& option) {
  return ValidatorOf(ParseSize, option, "WxH");
}

CLI::Validator GridValidator(const std::string& option) {
  return ValidatorOf(ParseGrid, option, "COLSxROWS");
}

CLI::Option* AddMeshUpOption(CLI::App* command, std::string* mesh_up) {
  return command->add_option("--mesh-up", *mesh_up, "Up axis of a mesh file")
      ->check(CLI::IsMember({"x", "y", "z"}))
      ->capture_default_str();
}

void AddThreadsOption(CLI::App* command, int* threads) {
  command->add_option("--threads", *threads, "Worker threads (0: one per core)")
      ->check(CLI::Range(0, kMaxThreads))
      ->capture_default_str();
}

CLI::Option* AddFramesOption(CLI::App* command, int* frames, const std::string& help, int minimum) {
  return command->add_option("--frames", *frames, help)
      ->check(CLI::Range(minimum, kMaxFrames))
      ->capture_default_str();
}

CLI::Option* AddFpsOption(CLI::App* command, double* fps, const std::string& help) {
  // CLI::Range lets NaN through (no comparison with it fails): a validator of its own.
  const CLI::Validator frame_rate(
      [](const std::string& text) {
        double value = 0;
        const bool number = CLI::detail::lexical_cast(text, value);
        return number && value > 0 && value <= kMaxFps
                   ? std::string()
                   : fmt::format("{} must be a frame rate in (0, {}]", text, kMaxFps);
      },
      fmt::format("FLOAT in (0, {}]", kMaxFps));
  return command->add_option("--fps", *fps, help)->check(frame_rate)->capture_default_str();
}

void CheckNotAnInput(const std::string& output, const std::vector<std::string>& inputs) {
  for (const std::string& input : inputs)
    CheckInput(!SamePath(output, input), "{}: output path is an input; refusing to overwrite it",
               output);
}

void PrepareOutputDir(const std::string& dir, const std::vector<std::string>& inputs) {
  CheckInput(!dir.empty(), "output folder is empty");
  for (const std::string& input : inputs)
    CheckInput(!SamePath(dir, input), "{}: output folder is an input; refusing to replace it", dir);
  std::error_code error;
  if (fs::exists(dir, error)) {
    CheckInput(fs::is_directory(dir, error), "{}: exists and is not a folder", dir);
    return;
  }
  // The folders about to be made: `dir` and its missing parents.
  std::vector<fs::path> missing;
  for (fs::path p = fs::absolute(dir, error).lexically_normal();
       !p.empty() && !fs::exists(p, error); p = p.parent_path()) {
    missing.insert(missing.begin(), p);
    if (p == p.parent_path()) break;
  }
  fs::create_directories(dir, error);
  CheckInput(!error, "{}: cannot create folder ({})", dir, error.message());
  FoldersMade().insert(FoldersMade().end(), missing.begin(), missing.end());
}

OutputDirsOfCommand::OutputDirsOfCommand() : first_(FoldersMade().size()) {}

OutputDirsOfCommand::~OutputDirsOfCommand() {
  if (FoldersMade().size() > first_) FoldersMade().resize(first_);
}

void OutputDirsOfCommand::Abandon() {
  std::vector<fs::path>& made = FoldersMade();
  // Children before parents; fs::remove leaves a folder that is not empty.
  for (std::size_t i = made.size(); i > first_; --i) {
    std::error_code ignored;
    fs::remove(made[i - 1], ignored);
  }
  made.resize(first_);
}

std::vector<std::string> CameraSetFiles(const std::string& path, const CameraSet& set) {
  std::vector<std::string> files = {path};
  for (const CameraFrame& frame : set.frames)
    for (const std::string* file : {&frame.image_path, &frame.mask_path, &frame.disparity_path})
      if (!file->empty()) files.push_back(*file);
  return files;
}

std::string JoinPath(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / name).string();
}

}  // namespace rayset::cli
