// Figures of one run, drawn by gnuplot (Debian's gnuplot-nox) from the files in its run folder.
#pragma once

#include <filesystem>
#include <vector>

namespace triflock::io {

// Reads the trajectory (trajectory.csv, else trajectory.h5: trajectory_file.hpp), timeseries.csv
// and (when present) scenario.resolved.yaml from `run_dir` and
// writes, each as PNG and SVG, into `run_dir`:
//   trajectories  x, y, z against t for the leader (UAV 0) and two followers (2 and 4 when they are
//                 followers, else the first two), as in the paper's Fig. 4;
//   topview       every UAV's path in XY, by role, with the obstacles as filled rectangles;
//   separation    minimum separation and formation error (rms, max) against t.
// Each file is written under a temporary name and renamed into place. Returns the files written.
// The gnuplot program is `gnuplot` on PATH, or $TRIFLOCK_GNUPLOT when set.
// Throws std::runtime_error with a message naming the problem: gnuplot missing ("gnuplot not found:
// install Debian's gnuplot-nox ..."), a missing or malformed input file (with its line), or gnuplot's
// own error output.
std::vector<std::filesystem::path> PlotRun(const std::filesystem::path& run_dir);

}  // namespace triflock::io
