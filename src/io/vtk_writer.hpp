// ParaView output: particles and walls as VTK XML PolyData (.vtp, ASCII) and the .pvd
// collections that list the frames with their times, so ParaView plays a run as a series.
// In ParaView, open particles.pvd, apply Glyph (Sphere, Scale Array "radius", Scale Factor
// 2: the sphere source has diameter 1, scaling "Off" for none), colour by "speed" etc.
#pragma once

#include <string>
#include <vector>

#include "dem/particles.hpp"
#include "dem/walls/wall.hpp"

namespace repose {

class World;

// One point (the centre) and one vertex cell per particle, with point arrays radius,
// velocity, omega, speed, material, frozen and id (the particle index). Numbers are written
// in shortest round-trip form, so positions read back exactly.
std::string particles_vtp(const Particles& p);

// All walls as triangles (see io/wall_surfaces.hpp), with cell array "wall" holding the
// wall's index in `walls` (for World walls, its World index). Planes are drawn as squares of
// half-size plane_half_size centred on the plane's point nearest the origin.
std::string walls_vtp(const std::vector<const Wall*>& walls, double plane_half_size);
std::string walls_vtp(const World& w, double plane_half_size);

// A half-size for plane patches that covers the scene: rounded up to 1, 2 or 5 x 10^k so
// that it changes rarely from frame to frame while particles move.
double auto_plane_half_size(const World& w);

// A ParaView collection file dir/stem.pvd, rewritten whole (atomically) on every add, so
// it is always complete and can be opened while the run goes on. Starting a series replaces
// any earlier dir/stem.pvd at the first add.
class PvdSeries {
 public:
  struct Entry {
    double time;
    std::string file;  // relative to dir
    int part;
  };

  explicit PvdSeries(std::string dir, std::string stem);

  // Lists `file` (relative to dir) at `time`. part > 0 puts several data sets in one time
  // step (ParaView shows them as blocks of one source); one series per kind is simpler.
  void add(double time, const std::string& file_name_relative_to_dir, int part = 0);

  const std::string& dir() const { return dir_; }
  std::string path() const;  // dir/stem.pvd
  const std::vector<Entry>& entries() const { return entries_; }
  std::string xml() const;  // the collection file's text

 private:
  std::string dir_, stem_;
  std::vector<Entry> entries_;
};

// Writes dir/particles_NNNNN.vtp and dir/walls_NNNNN.vtp (NNNNN = frame_index, 5 digits or
// more) atomically and adds them to the series at w.time(). The series may live in another
// directory: the file names they list are made relative to theirs. plane_half_size <= 0:
// auto_plane_half_size(w).
void write_frame(const World& w, const std::string& dir, int frame_index, PvdSeries& particles,
                 PvdSeries& walls, double plane_half_size = 0.0);

}  // namespace repose
