// Settled-bed files: writing and strict reading (see bed_file.hpp for the format).
#include "bench/bed_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "dem/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/number_text.hpp"

namespace repose {

namespace {
constexpr const char* kMagic = "# repose settled bed";
constexpr const char* kColumns = "x,y,z,vx,vy,vz,wx,wy,wz";

[[noreturn]] void fail(const std::string& path, int line, const std::string& message) {
  throw InputError(path + ":" + std::to_string(line) + ": " + message);
}

// One finite number from [begin, end), or an error naming the file, line and column.
double parse_number(const std::string& path, int line, const std::string& column, const char* begin,
                    const char* end) {
  double v = 0;
  const auto r = std::from_chars(begin, end, v);
  if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v)) {
    std::string m = "'";  // appended piece by piece: GCC 12 warns wrongly on a + chain here
    m.append(begin, end).append("' in column ").append(column).append(" is not a finite number");
    fail(path, line, m);
  }
  return v;
}

BedFileHeader parse_header(const std::string& path, const std::string& text) {
  if (text.rfind(kMagic, 0) != 0)
    fail(path, 1,
         std::string("not a settled-bed file (the first line must start with '") + kMagic + "')");
  BedFileHeader h;
  bool seen[4] = {};
  std::stringstream fields(text.substr(std::string(kMagic).size()));
  std::string field;
  while (std::getline(fields, field, ',')) {
    if (field.empty()) continue;
    const auto eq = field.find('=');
    if (eq == std::string::npos) fail(path, 1, "header field '" + field + "' has no '='");
    const std::string key = field.substr(0, eq), value = field.substr(eq + 1);
    const double v = parse_number(path, 1, key, value.data(), value.data() + value.size());
    if (key == "count") {
      if (v < 1 || v > 1e7 || v != std::floor(v))
        fail(path, 1, "key 'count' = " + value + " is out of range; allowed integers [1, 1e7]");
      h.count = static_cast<int>(v), seen[0] = true;
    } else if (key == "settle_time_s") {
      h.settle_time = v, seen[1] = true;
    } else if (key == "time_step_s") {
      h.time_step = v, seen[2] = true;
    } else if (key == "box_width_m") {
      h.box_width = v, seen[3] = true;
    } else if (key == "sort_interval") {
      if (v < 0 || v > 1e9 || v != std::floor(v))
        fail(path, 1, "key 'sort_interval' = " + value + " is out of range; allowed integers >= 0");
      h.sort_interval = static_cast<int>(v);
    } else if (key == "shuffled_rows") {
      if (v != 0 && v != 1) fail(path, 1, "key 'shuffled_rows' = " + value + "; allowed 0 or 1");
      h.shuffled_rows = static_cast<int>(v);
    }  // other keys: ignored, so that later versions may add some
  }
  const char* keys[4] = {"count", "settle_time_s", "time_step_s", "box_width_m"};
  for (int k = 0; k < 4; ++k)
    if (!seen[k]) fail(path, 1, std::string("the header lacks key '") + keys[k] + "'");
  return h;
}

}  // namespace

void write_bed_file(const std::string& path, const World& w, const BedFileHeader& h) {
  const Particles& p = w.particles();
  std::string out = kMagic;
  out += ",count=";
  append_number(out, p.size());
  out += ",settle_time_s=";
  append_number(out, h.settle_time);
  out += ",time_step_s=";
  append_number(out, h.time_step);
  out += ",box_width_m=";
  append_number(out, h.box_width);
  if (h.sort_interval >= 0) {
    out += ",sort_interval=";
    append_number(out, h.sort_interval);
  }
  if (h.shuffled_rows >= 0) {
    out += ",shuffled_rows=";
    append_number(out, h.shuffled_rows);
  }
  out += "\n";
  out += kColumns;
  out += "\n";
  for (int i = 0; i < p.size(); ++i) {
    for (const Vec3* v : {&p.position[i], &p.velocity[i], &p.omega[i]})
      for (double c : {v->x, v->y, v->z}) {
        append_number(out, c);
        out += ',';
      }
    out.back() = '\n';
  }
  write_file_atomically(path, out);
}

BedFileHeader read_bed_file(const std::string& path, World& w) {
  std::ifstream f(path);
  if (!f) throw InputError(path + ": cannot open the settled-bed file");
  std::string line;
  std::getline(f, line);
  const BedFileHeader h = parse_header(path, line);
  Particles& p = w.particles();
  if (h.count != p.size())
    fail(path, 1,
         "key 'count' = " + std::to_string(h.count) + ", but the bed has " +
             std::to_string(p.size()) + " particles; allowed: " + std::to_string(p.size()));
  if (!std::getline(f, line) || line != kColumns)
    fail(path, 2, std::string("the column header must be '") + kColumns + "'");
  static const char* names[9] = {"x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz"};
  for (int i = 0; i < h.count; ++i) {
    const int number = i + 3;
    if (!std::getline(f, line))
      fail(path, number,
           "the file ends after " + std::to_string(i) + " of " + std::to_string(h.count) +
               " particle rows");
    double v[9];
    const char* s = line.data();
    const char* end = s + line.size();
    for (int c = 0; c < 9; ++c) {
      const char* comma = c < 8 ? std::find(s, end, ',') : end;
      if (comma == end && c < 8)
        fail(path, number, "has " + std::to_string(c + 1) + " columns; 9 are needed");
      v[c] = parse_number(path, number, names[c], s, comma);
      s = comma + 1;
    }
    p.position[i] = {v[0], v[1], v[2]};
    p.velocity[i] = {v[3], v[4], v[5]};
    p.omega[i] = {v[6], v[7], v[8]};
  }
  if (std::getline(f, line) && !line.empty())
    fail(path, h.count + 3, "more rows than the header's count " + std::to_string(h.count));
  return h;
}

}  // namespace repose
