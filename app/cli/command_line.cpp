#include "app/cli/command_line.h"
#include "app/cli/engine_flags.h"

#include <cctype>
#include <cstdio>
#include <sstream>

#include <CLI/CLI.hpp>
#include "model/error.h"

namespace psplat::cli {
namespace {

// psplat's help: the usage line(s) first, the description under them, then the options by
// group ("-h, --help" closing the last group), then the footer.
class Formatter : public CLI::Formatter {
 public:
  explicit Formatter(std::string usage) : usage_(std::move(usage)) {
    column_width(kNameWidth);
    label("Positionals", "Arguments");
  }
  std::string make_help(const CLI::App* app, std::string, CLI::AppFormatMode) const override {
    std::stringstream out;
    out << usage_ << "\n\n" << make_description(app) << make_positionals(app);
    // The groups in the order the command started them, "-h, --help" closing the last one.
    auto isHelp = [](const CLI::Option* o) { return o->check_lname("help"); };
    std::vector<std::vector<const CLI::Option*>> lists;
    std::vector<std::string> headings;
    const CLI::Option* help = nullptr;
    for (const std::string& group : app->get_groups()) {
      auto opts = app->get_options([&](const CLI::Option* o) { return o->get_group() == group && o->nonpositional(); });
      for (auto it = opts.begin(); it != opts.end();)
        if (isHelp(*it)) help = *it, it = opts.erase(it);
        else ++it;
      if (opts.empty()) continue;
      lists.push_back(std::move(opts));
      headings.push_back(group);
    }
    if (help && lists.empty()) lists.emplace_back(), headings.push_back("Options");
    if (help) lists.back().push_back(help);
    for (std::size_t i = 0; i < lists.size(); ++i) out << make_group(headings[i], false, lists[i]);
    const std::string footer = make_footer(app);
    if (!footer.empty()) out << "\n" << footer;
    return out.str();
  }
  // Each option once, as the help shows it: "-o,--output FILE" reads "-o, --output FILE".
  std::string make_option_name(const CLI::Option* opt, bool positional) const override {
    std::string name = CLI::Formatter::make_option_name(opt, positional);
    for (std::size_t at = 0; (at = name.find(',', at)) != std::string::npos; at += 2) name.insert(at + 1, " ");
    return name;
  }
  // Descriptions wrapped at word boundaries to keep the help within kWidth columns.
  std::string make_option_desc(const CLI::Option* opt) const override {
    return wrap(CLI::Formatter::make_option_desc(opt), kWidth - kNameWidth);
  }

 private:
  static constexpr std::size_t kNameWidth = 28, kWidth = 100;
  static std::string wrap(const std::string& text, std::size_t width) {
    std::string out, word;
    std::size_t column = 0;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
      if (!out.empty()) out += '\n', column = 0;
      std::istringstream words(line);
      while (words >> word) {
        if (column > 0 && column + 1 + word.size() > width) out += '\n', column = 0;
        else if (column > 0) out += ' ', ++column;
        out += word;
        column += word.size();
      }
    }
    return out;
  }
  std::string usage_;
};

// The first name of a CLI11 name list ("-o,--output" -> "-o"): what messages call the option.
std::string firstName(const std::string& names) { return names.substr(0, names.find(',')); }

std::string& programName() {
  static std::string name = "psplat";
  return name;
}

// An option as typed, without an attached value ("--size=4" -> "--size").
std::string optionAsTyped(const std::string& arg) { return arg.substr(0, arg.find('=')); }

}  // namespace

void setProgramName(const std::string& name) { programName() = name; }

Command::Command(std::string name, const std::string& usage, const std::string& description)
    : name_(std::move(name)), app_(std::make_unique<CLI::App>(description, programName() + " " + name_)) {
  app_->formatter(std::make_shared<Formatter>(usage));
  // Unknown arguments are collected and refused below, in psplat's words, rather than by CLI11.
  app_->allow_extras();
  app_->set_help_flag();
  // Defined first, so its callback has run when a later option's callback refuses a value: --help wins.
  app_->add_flag_function("-h,--help", [this](std::int64_t count) { help_ = count > 0; }, "this text")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app_->option_defaults()->group("Options");
}

Command::~Command() = default;

int Command::usageError(const std::string& sentence) const {
  const char* program = programName().c_str();
  std::fprintf(stderr, "%s %s: %s (see %s %s --help)\n", program, name_.c_str(), sentence.c_str(), program,
               name_.c_str());
  return 2;
}

int Command::failed(const Error& error) const {
  // The library names its API fields; the program words them as the flags that set them.
  std::fprintf(stderr, "%s %s: %s\n", programName().c_str(), name_.c_str(), flagWording(error.what()).c_str());
  return 1;
}

std::optional<int> Command::parse(int argc, char** argv, const std::function<void()>& check) {
  try {
    try {
      app_->parse(argc, argv);
    } catch (const CLI::ArgumentMismatch&) {
      // CLI11 raises this while parsing only when the arguments ran out before an option's
      // value (repeats are counted by the options' callbacks): the last argument is that option.
      throw UsageError(optionAsTyped(argv[argc - 1]) + " needs a value");
    } catch (const CLI::ParseError& e) {
      throw UsageError(e.what());
    }
    if (help_) {
      std::fputs(app_->help().c_str(), stdout);
      return 0;
    }
    for (const std::string& extra : app_->remaining()) {
      if (extra.size() > 1 && extra[0] == '-') throw UsageError("unknown option " + optionAsTyped(extra));
      const auto positionals = app_->get_options([](const CLI::Option* o) { return o->get_positional(); });
      if (positionals.empty() || positionals.front()->count() == 0) throw UsageError("unknown argument " + extra);
      std::string noun = positionals.front()->get_name(true);
      for (char& c : noun) c = char(std::tolower(static_cast<unsigned char>(c)));
      throw UsageError("more than one " + noun + " given (\"" + positionals.front()->results().front() + "\" and \"" +
                       extra + "\")");
    }
    if (check) check();
  } catch (const UsageError& e) {
    // --help wins over every mistake that does not stop CLI11 from seeing it.
    if (help_) {
      std::fputs(app_->help().c_str(), stdout);
      return 0;
    }
    return usageError(e.what());
  }
  return std::nullopt;
}

namespace {
// Run an option's `set`: the Error it throws for a bad value becomes a usage error.
template <class F>
void asUsageError(F&& set) {
  try {
    set();
  } catch (const UsageError&) {
    throw;
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
}
}  // namespace

void startGroup(CLI::App& app, const std::string& heading) { app.option_defaults()->group(heading); }

void addValueOption(CLI::App& app, const std::string& names, const std::string& valueName,
                    const std::string& description, std::function<void(const std::string&)> set) {
  const std::string name = firstName(names);
  app.add_option(
         names,
         [name, set = std::move(set)](const CLI::results_t& values) {
           if (values.size() > 1) throw UsageError(name + " was given more than once");
           asUsageError([&] { set(values.front()); });
           return true;
         },
         description)
      ->type_name(valueName)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void addListOption(CLI::App& app, const std::string& names, const std::string& valueName,
                   const std::string& description, std::function<void(const std::vector<std::string>&)> set) {
  app.add_option(
         names,
         [set = std::move(set)](const CLI::results_t& values) {
           asUsageError([&] { set(values); });
           return true;
         },
         description)
      ->type_name(valueName)
      ->expected(1, -1)
      ->allow_extra_args(true)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void addSwitch(CLI::App& app, const std::string& name, const std::string& description, bool& on) {
  auto self = std::make_shared<CLI::Option*>(nullptr);
  *self = app.add_flag_function(
                 name,
                 [self, name, &on](std::int64_t count) {
                   if ((*self)->count() > 1) throw UsageError(name + " was given more than once");
                   on = count > 0;  // --show-k=false turns it off again
                 },
                 description)
              ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void addPositional(CLI::App& app, const std::string& name, const std::string& description, std::string& value) {
  app.add_option(name, value, description)->type_name("");
}

}  // namespace psplat::cli
