// Reading the TOML files of a study or a calibration (host/case/config_file.hpp).
#include "host/case/config_file.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "host/case/case_file.hpp"
#include "host/case/text_file.hpp"

namespace gbdvib {

namespace fs = std::filesystem;

std::string read_config_text(const std::string& path, const std::string& kind) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw CaseError({path + ": cannot read the " + kind + " file"});
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

toml::table parse_config(const std::string& text, const std::string& source_name) {
  try {
    return toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw CaseError({source_name + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                     ": not valid TOML: " + std::string(e.description())});
  }
}

std::string written(const toml::node& n, const std::string& text) {
  const toml::source_region& r = n.source();
  // Byte offset of (line, column), both from 1, columns counted in UTF-8 code points.
  auto offset = [&](const toml::source_position& p) -> std::size_t {
    std::size_t i = 0;
    for (toml::source_index line = 1; line < p.line && i < text.size(); ++i)
      if (text[i] == '\n') ++line;
    for (toml::source_index col = 1; col < p.column && i < text.size(); ++col)
      do ++i;
      while (i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80);
    return i;
  };
  if (r.begin.line > 0 && r.end.line > 0) {
    const std::size_t a = offset(r.begin), b = offset(r.end);
    if (a < b && b <= text.size()) return text.substr(a, b - a);
  }
  std::ostringstream os;
  os << toml::node_view<const toml::node>(&n);
  return os.str();
}

bool label_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
         c == '.' || c == '=' || c == '+';
}

bool label_chars(const std::string& s) {
  return !s.empty() && s != "." && s != ".." && std::all_of(s.begin(), s.end(), label_char);
}

bool name_chars(const std::string& s) { return label_chars(s) && s.find_first_of("=+") == std::string::npos; }

std::string set_key(const std::string& s) {
  std::string k;
  for (char c : s.substr(0, s.find('=')))
    if (c != ' ' && c != '\t') k += c;
  return k;
}

ConfigReader::ConfigReader(std::string file, std::string dir, const std::string& text, std::string kind)
    : file_(std::move(file)), dir_(std::move(dir)), text_(text), kind_(std::move(kind)) {}

void ConfigReader::fail(const std::string& key, const toml::node* n, const std::string& allowed) {
  errors.push_back(file_ + ": " + key + (n ? " = " + written(*n, text_) : "") + ": " + allowed);
}

void ConfigReader::unknown_keys(const toml::table& t, const std::string& label, const std::vector<std::string>& allowed,
                                const std::string& where) {
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      fail(label + "." + key, &v, "unknown key; allowed in " + where + ": " + join(allowed, ", "));
  }
}

std::string ConfigReader::folder_name(const toml::table& t, const std::string& section, const std::string& folder) {
  std::string name = fs::path(file_).stem().string();
  if (const toml::node* n = t.get("name")) {
    if (!n->is_string() || !name_chars(n->value_or(std::string())))
      fail(section + ".name", n, "must be a string matching [A-Za-z0-9_.-]+ (and not . or ..): it names " + folder + "/<name>");
    else
      name = *n->value<std::string>();
  }
  return name;
}

std::string ConfigReader::case_path(const std::string& key, const toml::node* n) {
  if (!n || !n->is_string() || n->value_or(std::string()).empty()) {
    fail(key, n, "must be the path of a case file (relative to the " + kind_ + " file's folder)");
    return "";
  }
  const fs::path p = (fs::path(dir_) / *n->value<std::string>()).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec))
    fail(key, n, "must be an existing case file (a relative path is taken from the " + kind_ +
                     " file's folder); not found: " + p.string());
  return p.string();
}

std::vector<long long> ConfigReader::seeds(const std::string& key, const toml::node& n) {
  std::vector<long long> out;
  const toml::array* a = n.as_array();
  if (!a) fail(key, &n, "must be a list of integers in [0, 4294967295], each a grains.seed");
  for (std::size_t i = 0; a && i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    const auto v = e.value_exact<long long>();
    const std::string k = key + "[" + std::to_string(i + 1) + "]";
    if (!v || *v < 0 || *v > 4294967295LL) fail(k, &e, "must be an integer in [0, 4294967295] (a grains.seed)");
    else if (std::find(out.begin(), out.end(), *v) != out.end()) fail(k, &e, "must be unique; it is listed twice");
    else out.push_back(*v);
  }
  return out;
}

std::vector<std::string> ConfigReader::sets(const std::string& key, const toml::node& n) {
  std::vector<std::string> out;
  const toml::array* a = n.as_array();
  if (!a) fail(key, &n, "must be a list of strings \"section.key=value\", as gbdvib run --set takes them");
  for (std::size_t i = 0; a && i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    const std::string s = e.value_or(std::string());
    if (!e.is_string() || s.find('=') == std::string::npos)
      fail(key + "[" + std::to_string(i + 1) + "]", &e, "must be a string \"section.key=value\", e.g. \"stop.steps=2000\"");
    else out.push_back(s);
  }
  return out;
}

}  // namespace gbdvib
