#pragma once

#include <CLI/CLI.hpp>

namespace rayset::cli {

// Each subcommand lives in its own file and adds itself (options and callback) to the app.
// The callbacks throw rayset::InputError for bad input; main() turns that into one line on
// stderr and exit code 2. Each is registered in MakeApp() (app.cc).

void AddDemo(CLI::App& app);        // demo.cc
void AddStereo(CLI::App& app);      // stereo.cc
void AddStereoEval(CLI::App& app);  // stereo_eval.cc
void AddMvs(CLI::App& app);         // mvs.cc
void AddScene(CLI::App& app);       // scene.cc
void AddSceneRig(CLI::App& scene);  // scene_rig.cc: `rayset scene rig`, added by AddScene
void AddMorph(CLI::App& app);       // morph.cc
void AddMorphEval(CLI::App& app);   // morph_eval.cc

void AddLightfield(CLI::App& app);  // lightfield.cc
void AddMosaic(CLI::App& app);      // mosaic.cc
void AddSpiral(CLI::App& app);      // spiral.cc
void AddOccm(CLI::App& app);        // occm.cc
void AddInfo(CLI::App& app);        // info.cc
void AddRender(CLI::App& app);      // render.cc
void AddField(CLI::App& app);       // field.cc
void AddVideo(CLI::App& app);       // video.cc

}  // namespace rayset::cli
