// Reading a case file with its includes (see case_reader.hpp). `include = "granite.toml"` at
// the top level of a file names a file (relative to the including file's folder) that is read
// first; the including file's sections are then merged over it key by key, the including file
// winning; an array section ([[minerals]]) of the including file replaces the whole array.
// Includes nest at most kMaxIncludeDepth deep. Each file's problems of shape name that file,
// and so does every later error about a value that came from it (the Sites).
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "host/case/case_reader.hpp"

namespace gbdvib::case_detail {

namespace fs = std::filesystem;

bool read_text(const std::string& path, std::string& text, std::string& why) {
  text.clear();
  std::FILE* f = std::fopen(path.c_str(), "rb");
  int err = f ? 0 : errno;
  if (f) {
    char buf[1 << 14];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
    if (std::ferror(f)) err = errno ? errno : EIO;  // e.g. EISDIR: a folder opens, does not read
    std::fclose(f);
  }
  if (err) why = std::generic_category().message(err);
  return err == 0;
}

namespace {

// Problems of shape of one file: unknown sections and keys, sections that are not tables
// (arrays of tables for an array section). The values are checked once merged, in resolve().
void check_structure(const toml::table& doc, const std::string& name, std::string_view text,
                     std::vector<std::string>& errors) {
  const auto keys = [&](const Section& s, const toml::table& t, const std::string& label) {
    for (auto&& [key, value] : t)
      if (!has_key(s, key.str()))
        errors.push_back(name + ": " + unknown_key(s, label, std::string(key.str())));
  };
  for (auto&& [k, node] : doc) {
    const std::string sec(k.str());
    if (sec == "include") continue;  // checked where it is followed
    const Section* s = find_section(sec);
    if (!s) {
      errors.push_back(name + ": " + unknown_section(sec));
    } else if (!s->array) {
      if (const toml::table* t = node.as_table()) keys(*s, *t, sec);
      else errors.push_back(name + ": " + sec + " = " + written_text(text, node) +
                            ": must be a table ([" + sec + "])");
    } else if (const toml::array* a = node.as_array()) {
      for (std::size_t i = 0; i < a->size(); ++i) {
        const std::string label = sec + "[" + std::to_string(i + 1) + "]";
        if (const toml::table* t = (*a)[i].as_table()) keys(*s, *t, label);
        else errors.push_back(name + ": " + label + " = " + written_text(text, (*a)[i]) +
                              ": must be a table (a [[" + sec + "]] entry)");
      }
    } else {
      errors.push_back(name + ": " + sec + " = " + written_text(text, node) +
                       ": must be an array of tables ([[" + sec + "]] entries)");
    }
  }
}

// The Site of every value of one file, and the file as the origin of each of its sections.
void collect_sites(const toml::table& doc, const std::string& name, const std::string& dir,
                   std::string_view text, Document& d) {
  const auto table = [&](const std::string& sec, int index, const toml::table& t) {
    for (auto&& [key, value] : t)
      d.sites[Key(sec, index, std::string(key.str())).label()] =
          Site{name, written_text(text, value), dir};
  };
  for (auto&& [k, node] : doc) {
    const std::string sec(k.str());
    if (sec == "include") continue;
    d.origins[sec] = name;
    if (const toml::table* t = node.as_table()) {
      table(sec, -1, *t);
    } else if (const toml::array* a = node.as_array()) {
      for (std::size_t i = 0; i < a->size(); ++i)
        if (const toml::table* e = (*a)[i].as_table()) table(sec, static_cast<int>(i), *e);
    }
  }
}

void put(toml::table& t, const std::string& key, const toml::node& n) {
  n.visit([&](const auto& v) { t.insert_or_assign(key, v); });
}

// `over` merged over `base`: a section that is a table in both merges key by key; anything
// else (an array section, a value that is no table) replaces base's, with its Sites.
void merge_over(Document& base, const Document& over) {
  for (auto&& [k, node] : over.doc) {
    const std::string sec(k.str());
    toml::table* b = base.doc.get_as<toml::table>(sec);
    const toml::table* o = node.as_table();
    const Section* s = find_section(sec);
    if (b && o && !(s && s->array)) {
      for (auto&& [key, value] : *o) put(*b, std::string(key.str()), value);
      continue;
    }
    for (auto it = base.sites.begin(); it != base.sites.end();) {
      const std::string& label = it->first;
      const bool of_sec = label.size() > sec.size() && label.compare(0, sec.size(), sec) == 0 &&
                          (label[sec.size()] == '.' || label[sec.size()] == '[');
      it = of_sec ? base.sites.erase(it) : std::next(it);
    }
    put(base.doc, sec, node);
  }
  for (const auto& [label, site] : over.sites) base.sites[label] = site;
  for (const auto& [sec, where] : over.origins) base.origins[sec] = where;
}

// A file's identity for finding cycles: its absolute path with links resolved where they exist.
std::string identity(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  if (ec) a = p;
  fs::path c = fs::weakly_canonical(a, ec);
  return (ec ? a.lexically_normal() : c).string();
}

struct Frame {
  std::string id, name;  // identity, and the name errors use
};

bool load(const std::string& text, const std::string& name, const std::string& dir,
          std::vector<Frame>& stack, Document& out, std::vector<std::string>& errors) {
  toml::table doc;
  try {
    doc = toml::parse(std::string_view(text), std::string_view(name));
  } catch (const toml::parse_error& e) {
    std::string what(e.description());
    std::replace(what.begin(), what.end(), '\n', ' ');
    errors.push_back(name + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) + ": TOML syntax error: " + what);
    return false;
  }
  check_structure(doc, name, text, errors);

  bool readable = true;
  Document base;
  if (const toml::node* inc = doc.get("include")) {
    const std::string line = name + ": include = " + written_text(text, *inc) + ": ";
    const auto* s = inc->as_string();
    if (!s) {
      errors.push_back(line + "must be a string: the path of a case file to read first (relative "
                              "to this file's folder)");
      readable = false;
    } else {
      const std::string path = (fs::path(dir) / s->get()).lexically_normal().string();
      const std::string id = identity(path);
      std::string chain;
      for (const auto& f : stack) chain += f.name + " -> ";
      chain += path;
      std::string inc_text, why;
      if (std::any_of(stack.begin(), stack.end(), [&](const Frame& f) { return f.id == id; })) {
        errors.push_back(line + "an include cycle: " + chain);
        readable = false;
      } else if (stack.size() > static_cast<std::size_t>(kMaxIncludeDepth)) {
        errors.push_back(line + "includes nest at most " + std::to_string(kMaxIncludeDepth) +
                         " deep: " + chain);
        readable = false;
      } else if (!read_text(path, inc_text, why)) {
        errors.push_back(line + "must name a readable case file (relative to this file's "
                                "folder); cannot read " + path + ": " + why);
        readable = false;
      } else {
        stack.push_back({id, path});
        readable = load(inc_text, path, fs::path(path).parent_path().string(), stack, base, errors);
        stack.pop_back();
      }
    }
    doc.erase("include");
  }

  Document mine;
  collect_sites(doc, name, dir, text, mine);
  mine.doc = std::move(doc);
  merge_over(base, mine);
  out = std::move(base);
  return readable;
}

}  // namespace

bool load_document(const std::string& text, const std::string& name, const std::string& dir,
                   Document& out, std::vector<std::string>& errors) {
  std::vector<Frame> stack{{identity(fs::path(dir) / fs::path(name).filename()), name}};
  return load(text, name, dir, stack, out, errors);
}

}  // namespace gbdvib::case_detail
