// `repose presets`: lists the built-in scenarios; `--show NAME` prints one.
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "dem/errors.hpp"
#include "pile/presets.hpp"

namespace repose::cli {

void register_presets(CLI::App& app) {
  auto show = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("presets", "List the built-in scenarios (the study's groups)");
  c->add_option("--show", *show, "print the TOML of one preset");
  c->callback([show]() {
    if (!show->empty()) {
      const std::string* text = find_preset(*show);
      if (!text) throw InputError("no preset named '" + *show + "'; see `repose presets`");
      std::fputs(text->c_str(), stdout);
      return;
    }
    for (const auto& p : presets())
      std::printf("%-8s  %s\n", p.name.c_str(), p.description.c_str());
  });
}

}  // namespace repose::cli
