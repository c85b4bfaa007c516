// pourlab: the command-line entry point. Parses, runs one subcommand, maps errors to exit
// codes (0 ok, 1 failed, 2 bad usage or input) and never lets an exception escape.
#include <cstdio>
#include <exception>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "app/commands.hpp"
#include "core/errors.hpp"
#include "pourlab/version.hpp"
#include "script/script_error.hpp"

namespace {

// --json: a failure is one object on stdout too, so a tool reading stdout never gets
// nothing. file and line are null when the error names no file (a bad option's value).
void print_error_json(const pourlab::app::Selected& selected, const std::string& file, int line,
                      const std::string& message) {
  if (selected.json == nullptr || !*selected.json) return;
  nlohmann::json e = {{"file", nullptr}, {"line", nullptr}, {"message", message}};
  if (!file.empty()) e["file"] = file;
  if (line > 0) e["line"] = line;
  std::cout << nlohmann::json{{"error", e}}.dump(2) << "\n" << std::flush;
}

// The first option (or argument) of the parsed subcommands given an empty value, as
// "play: --record ''", else empty. No option of pourlab means anything by an empty string,
// and read as not given, `--record "$DIR"` with DIR unset would silently record nothing.
std::string empty_value(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands()) {
    for (const CLI::Option* o : sub->get_options()) {
      if (o->count() == 0 || o->get_items_expected_min() == 0) continue;  // not given, or a flag
      for (const auto& r : o->results())
        if (r.empty()) return sub->get_name() + ": " + o->get_name() + " ''";
    }
    if (std::string inner = empty_value(*sub); !inner.empty()) return inner;
  }
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace pourlab;
  CLI::App app{"pourlab: a cooking and lab training game on a particle-and-volume liquid model.\n"
               "Units are cm and cc; angles at the command line are degrees.",
               "pourlab"};
  app.set_version_flag("--version", kVersion);
  app.require_subcommand(1);
  app::Selected selected;
#define POURLAB_COMMAND(name) app::register_##name(app, selected);
#include "pourlab/command_list.inc"
#undef POURLAB_COMMAND

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "pourlab: %s (see pourlab --help)\n", e.what());
    return 2;
  }
  if (!selected.run) return 2;
  if (const std::string empty = empty_value(app); !empty.empty()) {
    const std::string message = empty + ": an empty value; give one, or leave the option out";
    std::fprintf(stderr, "pourlab: %s\n", message.c_str());
    print_error_json(selected, "", 0, message);
    return 2;
  }
  try {
    return selected.run();
  } catch (const script::ScriptError& e) {
    // A bad task: "file:line: message" alone, the form authors' editors and tools expect.
    std::fprintf(stderr, "%s\n", e.what());
    print_error_json(selected, e.file(), e.line(),
                     script::format_script_error("", 0, e.message(), e.context()));
    return 2;
  } catch (const WriteError& e) {
    // A file that could not be written (a full disk, /dev/full): a failure, exit 1.
    std::fprintf(stderr, "pourlab: %s\n", e.what());
    print_error_json(selected, "", 0, e.what());
    return 1;
  } catch (const InputError& e) {
    std::fprintf(stderr, "pourlab: %s\n", e.what());
    print_error_json(selected, "", 0, e.what());
    return 2;
  } catch (const std::exception& e) {
    // Anything else is our bug, not the user's; say so rather than crash.
    std::fprintf(stderr, "pourlab: internal error: %s\n", e.what());
    print_error_json(selected, "", 0, std::string("internal error: ") + e.what());
    return 1;
  }
}
