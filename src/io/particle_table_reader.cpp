// Format detection and the two parsers behind read_particle_table: delimited tables (ours and
// other programs' CSV exports) and LIGGGHTS/LAMMPS custom dumps.
#include "io/particle_table_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string_view>

#include "dem/errors.hpp"

namespace repose {
namespace {

// Reads lines one at a time, counting them from 1 and dropping a Windows '\r'.
class LineReader {
 public:
  explicit LineReader(const std::string& path) : in_(path) {}
  bool is_open() const { return in_.is_open(); }
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  long number() const { return number_; }

 private:
  std::ifstream in_;
  long number_ = 0;
};

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return std::string(s.substr(first, last - first + 1));
}

bool is_blank(const std::string& s) {
  return s.find_first_not_of(" \t") == std::string::npos;
}

bool starts_with(const std::string& s, std::string_view prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// A header name as compared: trimmed, unquoted, lower case.
std::string column_key(std::string_view raw) {
  std::string s = trim(raw);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = trim(s.substr(1, s.size() - 2));
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::vector<std::string> split(std::string_view s, char sep) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == sep) {
      fields.emplace_back(s.substr(start, i - start));
      start = i + 1;
    }
  return fields;
}

std::vector<std::string> split_whitespace(std::string_view s) {
  std::vector<std::string> fields;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    const std::size_t start = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (i > start) fields.emplace_back(s.substr(start, i - start));
  }
  return fields;
}

// Where the columns we use sit in a header, and the rules shared by every format for turning
// a row into a particle.
class TableBuilder {
 public:
  TableBuilder(const std::string& path, std::vector<std::string> names, long header_line,
               bool decimal_comma)
      : path_(path),
        names_(std::move(names)),
        header_line_(header_line),
        decimal_comma_(decimal_comma) {
    x_ = find("x");
    y_ = find("y");
    z_ = find("z");
    radius_ = find("radius");
    diameter_ = find("diameter");
    material_ = find("material");
    if (material_ < 0) material_ = find("type");
    frozen_ = find("frozen");
    check_required();
  }

  void add_row(std::vector<std::string> fields, long line) {
    // A trailing separator (some spreadsheet exports write one) leaves empty extra fields.
    while (fields.size() > names_.size() && is_blank(fields.back())) fields.pop_back();
    if (fields.size() != names_.size())
      fail_at(line, "the row has " + std::to_string(fields.size()) + " fields, the header (line " +
                        std::to_string(header_line_) + ") has " + std::to_string(names_.size()));
    table_.centre.push_back(
        {number(fields, x_, line), number(fields, y_, line), number(fields, z_, line)});
    const bool by_radius = radius_ >= 0;
    const double size = number(fields, by_radius ? radius_ : diameter_, line);
    if (!(size > 0))
      fail_at(line, std::string(by_radius ? "radius" : "diameter") + " must be > 0, got " +
                        trim(fields[by_radius ? radius_ : diameter_]));
    table_.radius.push_back(by_radius ? size : 0.5 * size);
    table_.material.push_back(material_ >= 0 ? material_index(fields[material_]) : 0);
    table_.frozen.push_back(frozen_ >= 0 ? frozen_flag(fields, line) : 0);
  }

  [[noreturn]] void fail_at(long line, const std::string& message) const {
    throw InputError(path_ + ":" + std::to_string(line) + ": " + message);
  }

  ParticleTable finish(std::string format) {
    if (material_ < 0) table_.material_names = {"unnamed"};
    table_.format = std::move(format);
    return std::move(table_);
  }

  bool empty() const { return table_.centre.empty(); }

 private:
  int find(const std::string& key) const {
    const auto it = std::find(names_.begin(), names_.end(), key);
    return it == names_.end() ? -1 : static_cast<int>(it - names_.begin());
  }

  void check_required() const {
    std::string missing;
    const std::pair<int, const char*> coordinates[] = {{x_, "x"}, {y_, "y"}, {z_, "z"}};
    for (const auto& [index, name] : coordinates)
      if (index < 0) missing += std::string(missing.empty() ? "" : ", ") + name;
    if (radius_ < 0 && diameter_ < 0)
      missing += std::string(missing.empty() ? "" : ", ") + "radius (or diameter)";
    if (missing.empty()) return;
    std::string found;
    for (const auto& n : names_) found += (found.empty() ? "" : ", ") + n;
    fail_at(header_line_, "missing column(s) " + missing +
                              "; needed: x, y, z and radius or diameter (found: " + found + ")");
  }

  double number(const std::vector<std::string>& fields, int column, long line) const {
    std::string s = trim(fields[column]);
    // A ';'-separated export usually comes from a locale that writes 0,5 for 0.5.
    if (decimal_comma_) std::replace(s.begin(), s.end(), ',', '.');
    const char* begin = s.data();
    const char* end = s.data() + s.size();
    if (begin != end && *begin == '+') ++begin;  // from_chars refuses a leading '+'
    double v = 0;
    const auto [stop, ec] = std::from_chars(begin, end, v);
    if (s.empty() || ec != std::errc() || stop != end)
      fail_at(line,
              "column '" + names_[column] + "': '" + trim(fields[column]) + "' is not a number");
    if (!std::isfinite(v))
      fail_at(line, "column '" + names_[column] + "': " + trim(fields[column]) + " is not finite");
    return v;
  }

  int frozen_flag(const std::vector<std::string>& fields, long line) const {
    const std::string key = column_key(fields[frozen_]);
    if (key == "true") return 1;
    if (key == "false") return 0;
    return number(fields, frozen_, line) != 0 ? 1 : 0;
  }

  int material_index(const std::string& field) {
    std::string name = trim(field);
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
      name = name.substr(1, name.size() - 2);
    const auto [it, added] =
        index_of_material_.try_emplace(name, static_cast<int>(table_.material_names.size()));
    if (added) table_.material_names.push_back(name);
    return it->second;
  }

  const std::string& path_;
  std::vector<std::string> names_;
  long header_line_;
  bool decimal_comma_;
  int x_, y_, z_, radius_, diameter_, material_, frozen_;
  ParticleTable table_;
  std::map<std::string, int> index_of_material_;
};

const std::vector<std::string> kOurColumns{"id", "x", "y", "z", "radius", "material", "frozen"};

ParticleTable read_delimited(const std::string& path, LineReader& in, const std::string& header) {
  // The separator is whichever of ';' and ',' the header uses more.
  const char sep =
      std::count(header.begin(), header.end(), ';') > std::count(header.begin(), header.end(), ',')
          ? ';'
          : ',';
  std::vector<std::string> names;
  for (const auto& field : split(header, sep)) names.push_back(column_key(field));
  const long header_line = in.number();
  TableBuilder rows(path, names, header_line, sep == ';');
  std::string line;
  while (in.next(line))
    if (!is_blank(line)) rows.add_row(split(line, sep), in.number());
  if (rows.empty())
    throw InputError(path + ": no particle rows after the header on line " +
                     std::to_string(header_line));
  return rows.finish(names == kOurColumns ? "repose" : "csv");
}

// One ITEM: ATOMS block, kept as text until we know it is the last one.
struct DumpSnapshot {
  std::string timestep = "?";
  std::vector<std::string> columns;
  long header_line = 0;
  std::vector<std::pair<long, std::string>> rows;  // line number, text
};

ParticleTable read_dump(const std::string& path, LineReader& in, std::string line) {
  auto fail_at = [&](long number, const std::string& message) {
    throw InputError(path + ":" + std::to_string(number) + ": " + message);
  };
  DumpSnapshot last, current;
  long atoms = -1;
  bool found = true;
  while (found) {
    const std::string item = trim(line);
    if (!starts_with(item, "ITEM:")) {
      found = in.next(line);  // the body of an item we do not use (BOX BOUNDS, UNITS, ...)
      continue;
    }
    const std::string what = trim(std::string_view(item).substr(5));
    if (what == "TIMESTEP") {
      if (!in.next(line)) fail_at(in.number(), "ITEM: TIMESTEP without a value");
      current.timestep = trim(line);
    } else if (what == "NUMBER OF ATOMS") {
      if (!in.next(line)) fail_at(in.number(), "ITEM: NUMBER OF ATOMS without a value");
      const std::string n = trim(line);
      const auto [stop, ec] = std::from_chars(n.data(), n.data() + n.size(), atoms);
      if (ec != std::errc() || stop != n.data() + n.size() || atoms < 0)
        fail_at(in.number(), "number of atoms '" + n + "' is not a count");
    } else if (starts_with(what, "ATOMS")) {
      if (atoms < 0) fail_at(in.number(), "ITEM: ATOMS comes before ITEM: NUMBER OF ATOMS");
      current.columns.clear();
      for (const auto& c : split_whitespace(std::string_view(what).substr(5)))
        current.columns.push_back(column_key(c));
      current.header_line = in.number();
      current.rows.clear();
      while (static_cast<long>(current.rows.size()) < atoms) {
        const bool more = in.next(line);
        if (!more || starts_with(trim(line), "ITEM:"))
          fail_at(in.number(), "the snapshot of timestep " + current.timestep + " ends after " +
                                   std::to_string(current.rows.size()) + " of " +
                                   std::to_string(atoms) + " atoms" +
                                   (more ? "" : " (file cut short?)"));
        if (!is_blank(line)) current.rows.emplace_back(in.number(), line);
      }
      last = std::move(current);
      current = DumpSnapshot{};
      atoms = -1;
    }
    found = in.next(line);
  }
  if (last.header_line == 0) throw InputError(path + ": LIGGGHTS/LAMMPS dump without ITEM: ATOMS");
  // Only the last snapshot is the settled pile; earlier ones are never parsed.
  TableBuilder rows(path, last.columns, last.header_line, false);
  for (const auto& [number, text] : last.rows) rows.add_row(split_whitespace(text), number);
  if (rows.empty())
    throw InputError(path + ": the last snapshot (timestep " + last.timestep + ") has no atoms");
  return rows.finish("liggghts-dump");
}

}  // namespace

ParticleTable read_particle_table(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": is a directory, not a particle file");
  LineReader in(path);
  if (!in.is_open()) throw InputError(path + ": cannot open the file for reading");
  std::string line;
  // The first line with content decides the format; '#' lines before a CSV header are notes.
  while (in.next(line)) {
    if (is_blank(line)) continue;
    if (starts_with(trim(line), "ITEM:")) return read_dump(path, in, line);
    if (starts_with(trim(line), "#")) continue;
    return read_delimited(path, in, line);
  }
  throw InputError(path + ": the file is empty");
}

}  // namespace repose
