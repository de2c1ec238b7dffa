// The checkpoint file's format: a magic line, then length-prefixed parts (state_stream.hpp).
#include "io/checkpoint_file.hpp"

#include <cstdint>
#include <fstream>
#include <iterator>
#include <sstream>

#include "dem/errors.hpp"
#include "dem/state_stream.hpp"
#include "io/atomic_file.hpp"

namespace repose {
namespace {

constexpr char kMagic[] = "repose checkpoint 1\n";

void write_frames(StateWriter& out, const std::vector<PvdSeries::Entry>& frames) {
  out.value<std::uint64_t>(frames.size());
  for (const auto& f : frames) {
    out.value(f.time);
    out.text(f.file);
    out.value(f.part);
  }
}

std::vector<PvdSeries::Entry> read_frames(StateReader& in) {
  const auto n = in.value<std::uint64_t>();
  std::vector<PvdSeries::Entry> frames;
  for (std::uint64_t k = 0; k < n; ++k) {
    PvdSeries::Entry f;
    in.value(f.time);
    f.file = in.text();
    in.value(f.part);
    frames.push_back(std::move(f));
  }
  return frames;
}

// FNV-1a, 64 bits: enough to tell two builds apart, and no library needed.
std::string hash_of_file(const char* path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::uint64_t h = 1469598103934665603ull;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    for (std::streamsize k = 0; k < in.gcount(); ++k) {
      h ^= static_cast<unsigned char>(buf[k]);
      h *= 1099511628211ull;
    }
  }
  std::ostringstream s;
  s << std::hex << h;
  return s.str();
}

}  // namespace

const std::string& build_id() {
  // Linux names the running executable /proc/self/exe; elsewhere the compile time of this
  // file stands in (a rebuild of the library changes it).
  static const std::string id = [] {
    const std::string h = hash_of_file("/proc/self/exe");
    return h.empty() ? std::string("compiled " __DATE__ " " __TIME__) : "exe-fnv1a-" + h;
  }();
  return id;
}

void write_checkpoint_file(const std::string& path, const CheckpointFile& c) {
  StateWriter out;
  out.text(c.build);
  out.text(c.scenario_text);
  out.text(c.scenario_source);
  out.texts(c.overrides);
  out.text(c.scenario_json);
  out.value(c.interval_seconds);
  write_frames(out, c.particle_frames);
  write_frames(out, c.wall_frames);
  out.text(c.state);
  write_file_atomically(path, kMagic + out.take());
}

CheckpointFile read_checkpoint_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read the checkpoint '" + path + "'");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string magic = kMagic;
  if (bytes.compare(0, magic.size(), magic) != 0)
    throw InputError("'" + path + "' is not a repose checkpoint of this format");
  StateReader r(bytes.data() + magic.size(), bytes.size() - magic.size());
  CheckpointFile c;
  try {
    c.build = r.text();
    c.scenario_text = r.text();
    c.scenario_source = r.text();
    r.texts(c.overrides);
    c.scenario_json = r.text();
    r.value(c.interval_seconds);
    c.particle_frames = read_frames(r);
    c.wall_frames = read_frames(r);
    c.state = r.text();
  } catch (const StateError& e) {
    throw InputError("the checkpoint '" + path + "' is damaged (" + e.what() + ")");
  }
  if (!r.at_end()) throw InputError("the checkpoint '" + path + "' is damaged (trailing bytes)");
  return c;
}

}  // namespace repose
