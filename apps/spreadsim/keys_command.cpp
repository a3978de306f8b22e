#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "keys/key_reference.hpp"

namespace spreadsim::cli {

void add_keys_command(CLI::App& app) {
  const auto section = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("keys",
                                     "Print every key of the scenario, study and spring-set files: "
                                     "type, unit, default and meaning (Markdown)");
  cmd->add_option("section", *section,
                  "One kind of file (scenario, explicit, study, spring-sets) or one table (e.g. "
                  "tool, material)");
  cmd->callback([section] { std::cout << keys::markdown(keys::key_reference(), *section); });
}

}  // namespace spreadsim::cli
