// A run's checkpoint (docs/running.md, "Resume"): Simulation writes, verifies and loads it
// in run/checkpoint.cpp; declared here is the part of the verification that needs the file alone.
#pragma once
#include "io/h5_file.hpp"

#include <string>

namespace dem2d {

// The checkpoint group to resume from: "/checkpoint", else "/checkpoint_new", the first whose
// completion mark (its "checksum" attribute, run/checkpoint_checksum.hpp) matches its contents.
// Throws InputError for the file of a completed run, or when neither group is complete, saying
// why each was refused.
std::string complete_checkpoint(const h5::File& f);

}  // namespace dem2d
