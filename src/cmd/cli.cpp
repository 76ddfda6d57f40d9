#include "cmd/cli.h"
#include "cmd/flag_names.h"

#include <iostream>
#include <sstream>

#include <softgfx/util/error.h>

namespace softgfx::cli {

void print_json(Io& io, const nlohmann::json& j) { io.out << j.dump() << "\n"; }

void add_json_flag(CLI::App& sub, bool& flag) {
  sub.add_flag("--json", flag, "Print exactly one JSON object on stdout");
}

namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

}  // namespace

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"softgfx: the classical computer-graphics pipeline in software", "softgfx"};
  app.set_version_flag("--version", std::string("softgfx ") + SOFTGFX_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  std::vector<std::pair<CLI::App*, Action>> actions;
  auto add = [&](Action (*reg)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    Action a = reg(app);
    auto subs = app.get_subcommands({});
    for (std::size_t i = before; i < subs.size(); ++i) actions.emplace_back(subs[i], a);
  };
  add(register_transform);
  add(register_color);
  add(register_mesh);
  add(register_scenes);
  add(register_render);
  add(register_curve);
  add(register_surface);
  add(register_wireframe);
  add(register_draw);
  add(register_fill);
  add(register_clip);
  add(register_render2d);
  add(register_formfactor);

  auto is_command = [&](const std::string& name) {
    for (auto& [sub, action] : actions)
      if (sub->get_name() == name) return true;
    return false;
  };
  std::ostringstream buffered;
  Io io{buffered, err};
  if (!args.empty() && !args[0].empty() && args[0][0] != '-' && !is_command(args[0])) {
    err << "softgfx: error: unknown command '" << one_line(args[0]) << "' (softgfx --help lists the commands)\n";
    return 2;
  }
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 consumes from the back
    app.parse(reversed);
    // The library's errors about its fields are told in the command's flags (flag_names.h).
    for (auto& [sub, action] : actions)
      if (sub->parsed()) naming_flags(flag_names_of(sub->get_name()), [&] { action(io); });
  } catch (const CLI::CallForHelp&) {
    // Help for the subcommand that was asked, or the whole tool.
    const CLI::App* target = &app;
    for (auto& [sub, action] : actions)
      if (sub->parsed()) target = sub;
    out << (target == &app ? app.help() : target->help("softgfx"));
    return 0;
  } catch (const CLI::CallForVersion&) {
    out << app.version() << "\n";
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::RequiredError& e) {
    if (app.get_subcommands().empty()) {
      err << "softgfx: error: a command is required (softgfx --help lists the commands)\n";
      return 2;
    }
    err << "softgfx: error: " << one_line(e.what()) << "\n";
    return 2;
  } catch (const CLI::ParseError& e) {
    err << "softgfx: error: " << one_line(e.what()) << "\n";
    return 2;
  } catch (const Error& e) {
    err << "softgfx: error: " << one_line(e.what()) << "\n";
    return e.exit_status();
  } catch (const std::bad_alloc&) {
    err << "softgfx: error: out of memory (the request is too large)\n";
    return 2;
  } catch (const std::exception& e) {
    err << "softgfx: error: " << one_line(e.what()) << "\n";
    return 2;
  }
  out << buffered.str();
  return 0;
}

}  // namespace softgfx::cli
