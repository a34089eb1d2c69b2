// How every psplat command reads its command line: CLI11 underneath (only command_line.cpp
// includes it), with psplat's help layout and psplat's one-sentence usage errors. An option is
// defined once, by a function that adds it to a CLI::App (scene_flags.h, engine_flags.h and each
// command's own), and every definition goes through the helpers below, so that a missing value,
// a repeated option and an unknown one read the same in every command.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <psplat/scene.h>
#include "model/error.h"

namespace CLI {
class App;
}

namespace psplat::cli {

// A mistake in the command line itself: printed with a pointer to --help, exit code 2.
class UsageError : public Error {
 public:
  using Error::Error;
};

// The program that messages and the help name, "psplat" unless set (psplat_mpi sets its own).
void setProgramName(const std::string& name);

// One command's parser. `name` is what follows "psplat" ("render", "hw advise"); `usage` is the
// help's first line(s); `description` the paragraph under them.
class Command {
 public:
  Command(std::string name, const std::string& usage, const std::string& description);
  ~Command();
  Command(const Command&) = delete;
  Command& operator=(const Command&) = delete;

  CLI::App& app() { return *app_; }
  const std::string& name() const { return name_; }

  // Parse argv (argv[0] is the command's own word, as main passes it), then run `check` for
  // what the options alone cannot say (a missing scene, say; it throws UsageError). Returns
  // the exit code when the command is done: 0 after --help (the help on stdout), 2 after a
  // usage error ("psplat NAME: SENTENCE (see psplat NAME --help)" on stderr); nullopt to go on.
  //   missing value:   "--frames needs a value"
  //   repeated option: "--aa was given more than once"
  //   unknown option:  "unknown option --frobnicate"
  //   second positional: "more than one scene given ("a" and "b")"; none expected: "unknown argument a"
  std::optional<int> parse(int argc, char** argv, const std::function<void()>& check = {});

  // Print a usage error found later; returns 2.
  int usageError(const std::string& sentence) const;
  // Print the Error that stopped the command ("psplat NAME: SENTENCE" on stderr); returns 1.
  int failed(const Error& error) const;

 private:
  std::string name_;
  std::unique_ptr<CLI::App> app_;
  bool help_ = false;
};

// The options added after this call are listed in the help under `heading`.
void startGroup(CLI::App& app, const std::string& heading);

// An option that takes one value. `names` as CLI11 spells them ("-o,--output", "--aa"), the
// first of them names the option in messages; `valueName` stands for the value in the help
// ("WxH"). `set` receives the value and throws Error for a bad one, which becomes a usage error.
void addValueOption(CLI::App& app, const std::string& names, const std::string& valueName,
                    const std::string& description, std::function<void(const std::string&)> set);

// An option that takes one or more values up to the next option ("--sweep aa=none,swan
// kernel=cubic"); given twice, the values of both are taken, in order.
void addListOption(CLI::App& app, const std::string& names, const std::string& valueName,
                   const std::string& description, std::function<void(const std::vector<std::string>&)> set);

// An option that takes no value: sets `on`.
void addSwitch(CLI::App& app, const std::string& name, const std::string& description, bool& on);

// The command's one positional argument, `name` in the help ("SCENE").
void addPositional(CLI::App& app, const std::string& name, const std::string& description, std::string& value);

}  // namespace psplat::cli
