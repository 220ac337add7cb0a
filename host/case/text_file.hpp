// Small text files beside the HDF5 ones (the XDMF files of the snapshots and of the grains, the
// tables of a study or a calibration): written whole or not at all; XML attribute values
// escaped; numbers and strings as TOML, JSON and CSV take them; progress lines.
#pragma once
#include <cstdio>
#include <string>
#include <vector>

namespace gbdvib {

// Writes `text` to path.tmp and renames it into place (host/case/atomic_file.hpp): a reader never
// sees half a file. `durable`: on disk before it replaces the old file (fsync).
// Throws std::runtime_error naming `path` when the file cannot be created, written or moved.
void write_text_file(const std::string& path, const std::string& text, bool durable = false);

// `s` with & < > " replaced by their XML entities (for attribute values and element text).
std::string xml_escape(const std::string& s);

// The shortest text that reads back to the same double (nan, inf, -inf as TOML writes them).
std::string shortest(double x);
// A TOML float: the shortest text, with ".0" where it would read as an integer.
std::string toml_float(double x);
// A JSON number: x in printf's `format`; null where x is not finite (JSON has no nan or inf, and
// a reader of summary.json would fail on the whole file).
std::string json_number(double x, const char* format = "%.9g");
// A TOML basic string, also a JSON string: \" \\ \n \t \r escaped, other control characters
// (and DEL) as \uXXXX. The case files' resolved text uses it too, so it is part of case_digest.
std::string toml_string(const std::string& s);
// A CSV cell: quoted (RFC 4180) when it holds a comma, a quote or a newline.
std::string csv_field(const std::string& s);
std::string join(const std::vector<std::string>& v, const std::string& sep);
// A word for a POSIX shell: as it is when it holds only characters no shell reads specially,
// else in single quotes (a quote inside as '\''); a command printed for the user to paste.
std::string shell_word(const std::string& s);

// printf to `f` (nothing when it is nullptr), flushed at once: the progress lines of a command.
void say(std::FILE* f, const char* fmt, ...) __attribute__((format(printf, 2, 3)));

}  // namespace gbdvib
