// Case-key helpers of the calibration (host/calibrate/calibrate_file.cpp defines them): the reader checks
// calibrated keys with them, and the calibrated case file is written with them.
#pragma once
#include <toml++/toml.h>

#include <string>
#include <vector>

namespace gbdvib::calibrate_detail {

// The sections a calibrated key may be in: what the calibrated file (which replaces the
// material file) holds.
extern const std::vector<std::string> kMaterialSections;
bool contains(const std::vector<std::string>& v, const std::string& s);
std::string key_section(const std::string& key);  // "grain_boundary" of "grain_boundary.E_GPa"
// The node of a case key in a resolved case: section.key, or minerals.<name>.key.
const toml::node* resolved_node(const toml::table& doc, const std::string& key);
// A value of a resolved case as TOML text.
std::string value_text(const toml::node& n);

}  // namespace gbdvib::calibrate_detail
