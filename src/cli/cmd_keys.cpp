// `repose keys`: every scenario key with its default, allowed values and meaning (the tables
// of docs/scenarios.md), or one key's entry.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "dem/errors.hpp"
#include "pile/scenario_keys.hpp"

namespace repose::cli {

void register_keys(CLI::App& app) {
  auto key = std::make_shared<std::string>();
  auto markdown = std::make_shared<bool>(false);
  CLI::App* c = app.add_subcommand(
      "keys", "List the scenario keys: default, allowed values, meaning (docs/scenarios.md)");
  c->add_option("KEY", *key, "one dotted key, e.g. protocol.lift_speed or pairs.pellet-steel.mu_s");
  c->add_flag("--markdown", *markdown, "the tables of docs/scenarios.md (default without KEY)");
  c->callback([key, markdown]() {
    if (key->empty()) {
      std::fputs(scenario_keys_markdown().c_str(), stdout);
      return;
    }
    const ScenarioKey* k = find_scenario_key(*key);
    if (!k) throw InputError("'" + *key + "' is not a scenario key; see `repose keys`");
    std::printf("%s\n  allowed: %s%s%s\n  meaning: %s\n  numeric: %s\n", key->c_str(),
                k->allowed().c_str(), k->rule.empty() ? "" : "; ", std::string(k->rule).c_str(),
                std::string(k->meaning).c_str(), k->numeric() ? "yes" : "no");
  });
}

}  // namespace repose::cli
