// Small text files beside the HDF5 ones (the XDMF files of the snapshots and of the grains):
// written whole or not at all, and XML attribute values escaped.
#pragma once
#include <string>

namespace gbdvib {

// Writes `text` to path.tmp and renames it into place: a reader never sees half a file.
// Throws std::runtime_error naming `path` when the file cannot be created, written or moved.
void write_text_file(const std::string& path, const std::string& text);

// `s` with & < > " replaced by their XML entities (for attribute values and element text).
std::string xml_escape(const std::string& s);

}  // namespace gbdvib
