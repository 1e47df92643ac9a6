// Writing the simulator's output as a user's own recordings would look:
// one CSV per capture (header line, one row per 100 Hz frame: the 16 joint
// angles in radians, then the 16 pressures in psi), the ground truth as an
// HTK MLF and the training and test lists as script files.
#pragma once
#include <string>
#include <vector>

#include "grasp/simulator.h"

namespace ghtk::grasp {

// "thumb_rot,thumb_mcp,...,thumb_distal_radial\n"
std::string csv_header();
std::string capture_csv(const Capture& c);

// The reference MLF: `"*/NAME.lab"` entries, `start end label` lines in
// 100 ns units (frame i starts at i * 100000).
std::string labels_mlf(const std::vector<Capture>& captures);

// Writes dir/csv/NAME.csv, dir/ref.mlf, dir/train.scp and dir/test.scp
// (script entries are dir/csv/NAME.csv, dir as given). Each file is written
// atomically; the directories are created.
void write_corpus(const std::string& dir, const std::vector<Capture>& captures);

}  // namespace ghtk::grasp
