// The report of a study folder (see study_report.hpp).
#include "study/study_report.hpp"

#include <filesystem>

#include "io/atomic_file.hpp"
#include "study/calibration_report.hpp"

namespace repose {
namespace fs = std::filesystem;

void write_study_report(const StudyReportInput& in) {
  std::string md = "# The study: friction sweeps, lifting speed and calibration\n\n";
  md += "Reproduced by\n\n```\n" + in.command + "\n```\n\n";
  md +=
      "## Calibration\n\nEach group's varied pair calibrated against its lab angle (the mean of "
      "ten repeats) from its sweep; the simulated angle is the verification's mean over fresh "
      "replicates with its 95 % interval. Details: [calibration/report.md]"
      "(calibration/report.md).\n\n| group | lab (°) | μs | μr | simulated (°) | "
      "difference (°) | within tolerance | rules | simulations |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  if (in.calibration.contains("groups"))
    for (const auto& g : in.calibration["groups"]) md += calibration_table_row(g);
  md += "\n## Friction sweeps\n\n";
  for (const std::string& g : in.groups) {
    const std::string sweep = "sweeps/" + g;
    md += "### " + g + "\n\n";
    if (fs::exists(fs::path(in.dir) / sweep / "sweep-curves.png"))
      md += "![" + g + ": angle against mu_r](" + sweep + "/sweep-curves.png)\n";
    if (fs::exists(fs::path(in.dir) / sweep / "sweep-map.png"))
      md += "![" + g + ": map](" + sweep + "/sweep-map.png)\n";
    md += "\nTables: [" + sweep + "/sweep-mean.csv](" + sweep +
          "/sweep-mean.csv); surface "
          "and band: [calibration/" +
          g + "/report.md](calibration/" + g + "/report.md).\n\n";
  }
  if (in.speed_study)
    md +=
        "## Lifting speed\n\n![angle against lift speed](speed-study/speed.png)\n\n"
        "Tables: [speed-study/speed-mean.csv](speed-study/speed-mean.csv), "
        "[speed-study/study.json](speed-study/study.json).\n";
  write_file_atomically((fs::path(in.dir) / "report.md").string(), md);
}

}  // namespace repose
