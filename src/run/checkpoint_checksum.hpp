// The checksum a checkpoint group carries in its "checksum" attribute: FNV-1a over every
// attribute but the checksum and every dataset with its attributes (the "columns" that name
// its values), by name and value. Data written into space
// that an older checkpoint still names on disk (HDF5 reuses freed space) changes it, so such
// a checkpoint is refused on resume (run/checkpoint.cpp, complete_checkpoint).
#pragma once
#include "io/h5_file.hpp"

#include <string>

namespace dem2d {

std::string checkpoint_checksum(const h5::File& f, const std::string& group);

}  // namespace dem2d
