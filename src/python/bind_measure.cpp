// repose.measure() (a pile from a particle file or NumPy arrays) and repose.photo() (lab
// photos): the measure and photo jobs, returning what their commands write as dicts.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "dem/errors.hpp"
#include "jobs/measure_job.hpp"
#include "jobs/photo_job.hpp"
#include "python/bindings.hpp"
#include "python/json_python.hpp"

namespace repose::python {
namespace {

std::optional<std::string> optional_path(const py::object& o) {
  if (o.is_none()) return std::nullopt;
  return py::str(o).cast<std::string>();
}

// (N, 3) positions, (N,) radii and optional (N,) frozen flags as a particle table.
ParticleTable table_of(const py::object& positions, const py::object& radii,
                       const py::object& frozen) {
  if (radii.is_none())
    throw InputError("measure: give the radii (N,) with the positions (N, 3), or a particle file");
  const auto x = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(positions);
  const auto r = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(radii);
  if (!x || x.ndim() != 2 || x.shape(1) != 3)
    throw InputError("measure: positions must be an (N, 3) array of numbers, in m");
  const py::ssize_t n = x.shape(0);
  if (!r || r.ndim() != 1 || r.shape(0) != n)
    throw InputError("measure: radii must be an (N,) array of numbers, in m, one per position (" +
                     std::to_string(n) + ")");
  ParticleTable t;
  t.format = "arrays";
  t.material_names = {"unnamed"};
  const auto xs = x.unchecked<2>();
  const auto rs = r.unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const Vec3 c{xs(i, 0), xs(i, 1), xs(i, 2)};
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z))
      throw InputError("measure: position " + std::to_string(i) + " is not finite");
    if (!(rs(i) > 0) || !std::isfinite(rs(i)))
      throw InputError("measure: radius " + std::to_string(i) + " must be finite and > 0 m");
    t.centre.push_back(c);
    t.radius.push_back(rs(i));
    t.material.push_back(0);
  }
  t.frozen.assign(n, 0);
  if (!frozen.is_none()) {
    const auto f = py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(frozen);
    if (!f || f.ndim() != 1 || f.shape(0) != n)
      throw InputError("measure: frozen must be an (N,) array of booleans");
    const auto fs = f.unchecked<1>();
    for (py::ssize_t i = 0; i < n; ++i) t.frozen[i] = fs(i) ? 1 : 0;
  }
  return t;
}

}  // namespace

void bind_measure(py::module_& m) {
  m.def(
      "measure",
      [](const py::object& particles, const py::object& radii, const py::object& frozen,
         const py::object& axis, const std::optional<double>& base_z, const std::string& flank,
         double toe, double window, std::pair<double, double> band, double slab, double bin,
         bool four_directions, int azimuths, int bin_phases, bool exclude_frozen,
         const py::object& out) {
        MeasureJobSpec spec;
        if (py::isinstance<py::str>(particles) || py::hasattr(particles, "__fspath__")) {
          spec.file = py::str(particles);
          spec.out = optional_path(out);
        } else {
          spec.table = table_of(particles, radii, frozen);
          spec.out = optional_path(out);
        }
        if (!axis.is_none()) spec.axis = axis.cast<std::pair<double, double>>();
        spec.base_z = base_z;
        spec.flank = flank;
        spec.toe = toe;
        spec.window = window;
        spec.band = band;
        spec.slab = slab;
        spec.bin = bin;
        spec.four_directions = four_directions;
        spec.azimuths = azimuths;
        spec.bin_phases = bin_phases;
        spec.exclude_frozen = exclude_frozen;
        const MeasureJobResult r = [&] {
          py::gil_scoped_release release;
          return measure_job(spec);
        }();
        py::dict d;
        d["measure"] = to_python(r.json);
        d["axis_origin"] = r.axis_origin;
        d["base_origin"] = r.base_origin;
        d["particles"] = r.particles;
        d["measured"] = r.measured;
        d["folder"] = r.folder.empty() ? py::object(py::none()) : py::object(py::str(r.folder));
        return d;
      },
      py::arg("particles"), py::arg("radii") = py::none(), py::kw_only(),
      py::arg("frozen") = py::none(), py::arg("axis") = py::none(), py::arg("base_z") = py::none(),
      py::arg("flank") = "ruler", py::arg("toe") = ProfileOptions{}.toe_height,
      py::arg("window") = ProfileOptions{}.window_residual,
      py::arg("band") = std::pair<double, double>{0.2, 0.8},
      py::arg("slab") = ProfileOptions{}.slab_half_width,
      py::arg("bin") = ProfileOptions{}.bin_width, py::arg("four_directions") = false,
      py::arg("azimuths") = ProfileOptions{}.azimuths,
      py::arg("bin_phases") = ProfileOptions{}.bin_phases, py::arg("exclude_frozen") = true,
      py::arg("out") = py::none());

  m.def(
      "photo",
      [](const py::object& images, const std::optional<double>& mm_per_px,
         const std::optional<double>& ref_width_mm,
         const std::optional<std::pair<double, double>>& ref_x,
         const std::optional<double>& threshold, const std::string& pile,
         const std::optional<double>& base_row, bool fit_offset, std::pair<double, double> band,
         const std::optional<double>& particle_mm, const py::object& out) {
        PhotoJobSpec spec;
        if (py::isinstance<py::str>(images) || py::hasattr(images, "__fspath__"))
          spec.images = {py::str(images)};
        else
          for (const auto& f : images) spec.images.push_back(py::str(f));
        spec.photo.mm_per_px = mm_per_px;
        spec.photo.ref_width_mm = ref_width_mm;
        spec.photo.ref_x = ref_x;
        spec.photo.threshold = threshold;
        spec.photo.pile = pile;
        spec.photo.base_row = base_row;
        spec.photo.fit_offset = fit_offset;
        spec.photo.band = band;
        spec.photo.particle_mm = particle_mm;
        spec.out = optional_path(out);
        const PhotoJobResult r = [&] {
          py::gil_scoped_release release;
          return photo_job(spec);
        }();
        py::dict d;
        d["photo"] = to_python(r.photo);
        d["folder"] = r.folder.empty() ? py::object(py::none()) : py::object(py::str(r.folder));
        return d;
      },
      py::arg("images"), py::kw_only(), py::arg("mm_per_px") = py::none(),
      py::arg("ref_width_mm") = py::none(), py::arg("ref_x") = py::none(),
      py::arg("threshold") = py::none(), py::arg("pile") = "auto", py::arg("base_row") = py::none(),
      py::arg("fit_offset") = false, py::arg("band") = std::pair<double, double>{0.2, 0.8},
      py::arg("particle_mm") = py::none(), py::arg("out") = py::none());
}

}  // namespace repose::python
