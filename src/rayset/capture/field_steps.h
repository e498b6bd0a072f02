#pragma once

#include <string>
#include <vector>

namespace rayset::capture {

// One time step of a rig's field over time: its instant on the rig clock, the picture each
// camera gave (in the rig's camera order), and the step's transforms.json (resolved).
struct FieldStep {
  int step = 0;
  double time_s = 0;
  std::vector<int> pictures;
  std::string transforms;
};

// OUT/field/steps.json (docs/capture.md): every time step of the rig clock that every camera
// covers, whether or not its folder has been written yet, so that runs over different ranges of
// steps (a job array) write the same file.
struct FieldSteps {
  double fps = 0;
  double begin_s = 0;
  std::vector<FieldStep> steps;

  // The last step's time.
  double end_s() const { return steps.empty() ? begin_s : steps.back().time_s; }
};

// Writes `steps` atomically; `transforms` paths are written relative to the file's folder.
void WriteFieldSteps(const std::string& path, const FieldSteps& steps);
// Throws InputError naming the file when it is missing or malformed, or when its steps are not
// 0, 1, 2, … at begin_s + k / fps.
FieldSteps ReadFieldSteps(const std::string& path);

}  // namespace rayset::capture
