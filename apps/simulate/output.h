// What `./workbook simulate` writes into its output folder OUT:
//   OUT/frames/frame_NNNN.png  one picture a frame (gnuplot, the figures' style: frames.gp)
//   OUT/obj/frame_NNNN.obj     the positions of every frame (triangles, or a chain's segments)
//   OUT/energy.csv             t, T, V_springs, V_gravity, total at every frame
//   OUT/energy.png, .svg       the energies over time (energy.gp)
//   OUT/data/                  the data gnuplot drew
//   OUT/summary.txt            the one-line summary (also printed)
// (the MP4 video is made from the PNG frames by the workbook CLI, when ffmpeg is there)
#pragma once

#include "engine.h"
#include "scene_file.h"

#include <string>

namespace wb::simulate {

/// Writes the OBJ sequence and energy.csv.
void write_files(const std::string& out, const SceneFile& scene, const Run& run);
/// Draws the frames and the energy plot with the gnuplot scripts in script_dir; throws when
/// gnuplot wrote nothing (it is missing or failed).
void draw(const std::string& out, const std::string& script_dir, const SceneFile& scene, const Run& run);
/// "hanging_cloth: 225 vertices, ...": what ran, how long, the energy at the start and the end.
std::string summary(const SceneFile& scene, const Run& run, double seconds);

}  // namespace wb::simulate
