// GCC 12 reports std::function inside <regex> as maybe uninitialized when the sanitizer build
// inlines it (a false positive in the library header); the pragma must precede every include.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include "cmd/cli.h"
#include "cmd/silent_exit.h"
#include "cmd/flag_names.h"
#include "cmd/render_capture.h"

#include <algorithm>
#include <iostream>
#include <regex>
#include <sstream>

#include <softgfx/util/error.h>
#include <softgfx/util/suggest.h>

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

// A usage error: the one line the contract asks for, exit status 2.
struct UsageError {
  std::string message;
};

// "-5", "-0.25", "-1e3": negative numbers are arguments, not options (the contract).
bool is_number(const std::string& s) {
  static const std::regex number(R"([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)");
  return std::regex_match(s, number);
}
// "4,0" or "1.5,-2,3": one point of a point list.
bool is_point(const std::string& s) {
  static const std::regex point(R"([-+]?[\d.eE+-]+(,[-+]?[\d.eE+-]+){1,2})");
  return std::regex_match(s, point);
}
bool is_option(const std::string& s) { return s.size() > 1 && s[0] == '-' && !is_number(s) && !is_point(s); }

std::vector<CLI::App*> subcommands_of(const CLI::App& app) {
  return const_cast<CLI::App&>(app).get_subcommands([](CLI::App*) { return true; });
}
std::vector<std::string> subcommand_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* s : subcommands_of(app)) names.push_back(s->get_name());
  return names;
}
CLI::App* find_subcommand(const CLI::App& app, const std::string& name) {
  for (CLI::App* s : subcommands_of(app))
    if (s->get_name() == name) return s;
  return nullptr;
}

// "softgfx draw line" for the app of `draw line`.
std::string command_path(const CLI::App* a) {
  std::string path;
  for (; a; a = a->get_parent()) path = a->get_name() + (path.empty() ? "" : " " + path);
  return path;
}
// "draw line" (the path without the program name), for messages that start with it.
std::string command_words(const CLI::App* a) {
  const std::string p = command_path(a);
  const auto space = p.find(' ');
  return space == std::string::npos ? p : p.substr(space + 1);
}

// The flags of `a` as the user types them ("--trace", "-o"), help left out.
std::vector<std::string> option_names(const CLI::App* a) {
  std::vector<std::string> names;
  for (const CLI::Option* o : a->get_options([](const CLI::Option*) { return true; })) {
    if (o->get_positional() || o == a->get_help_ptr() || o == a->get_help_all_ptr()) continue;
    for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
    for (const std::string& s : o->get_snames()) names.push_back("-" + s);
  }
  return names;
}
std::string usage(const CLI::App* a) {
  std::string u = command_path(a);
  for (const CLI::Option* o : a->get_options([](const CLI::Option* o) { return o->get_positional(); }))
    u += " " + (o->get_required() ? o->get_name() : "[" + o->get_name() + "]");
  return u + " [options]";
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& names) {
  const auto near = nearest_name(word, names);
  return near ? " (did you mean " + *near + "?)" : "";
}

// The deepest subcommand the parser entered (the app itself when none).
const CLI::App* deepest_parsed(const CLI::App& app) {
  for (const CLI::App* s : subcommands_of(app))
    if (s->parsed()) return deepest_parsed(*s);
  return &app;
}

// Before parsing: every command word names a command of its level ("draw lien" would
// otherwise be CLI11's "A subcommand is required").
void check_command_words(const CLI::App& app, const std::vector<std::string>& args) {
  const CLI::App* level = &app;
  for (const std::string& a : args) {
    if (subcommands_of(*level).empty() || a.empty()) return;
    if (is_option(a)) {
      // Before its command an option can only be the level's own (--help, --version).
      const std::string flag = a.substr(0, a.find('='));
      std::vector<std::string> own = option_names(level);
      for (const char* h : {"--help", "-h", "--help-all"}) own.push_back(h);
      if (std::find(own.begin(), own.end(), flag) != own.end()) return;
      const std::string where = level == &app ? "" : command_words(level) + ": ";
      throw UsageError{where + "unknown option " + one_line(flag) + did_you_mean(flag, own) + " (a command comes first: " +
                       list_names(subcommand_names(*level)) + ")"};
    }
    if (CLI::App* sub = find_subcommand(*level, a)) {
      level = sub;
      continue;
    }
    const std::vector<std::string> names = subcommand_names(*level);
    if (level == &app)
      throw UsageError{"unknown command '" + one_line(a) + "'" + did_you_mean(a, names) + "; the commands are " +
                       list_names(names) + " (softgfx --help)"};
    throw UsageError{command_words(level) + ": unknown command '" + one_line(a) + "'" + did_you_mean(a, names) +
                     "; choose " + list_names(names)};
  }
  if (level != &app && !subcommands_of(*level).empty() && level->get_require_subcommand_min() > 0)
    throw UsageError{command_words(level) + ": a command is required: " + list_names(subcommand_names(*level))};
}

// CLI11's "The following arguments were not expected" in the user's terms: a misspelt option, a
// point list that the shell split into words, or one argument too many.
std::string extras_message(const CLI::App& app, const std::vector<std::string>& args) {
  const CLI::App* t = deepest_parsed(app);
  const std::vector<std::string> extras = app.remaining(true);  // wherever the parser left them
  const std::string where = command_words(t);
  if (extras.empty()) return where + ": unexpected arguments (usage: " + usage(t) + ")";
  for (const std::string& x : extras)
    if (is_option(x)) {
      const std::string flag = x.substr(0, x.find('='));
      const std::vector<std::string> names = option_names(t);
      return where + ": unknown option " + one_line(flag) + did_you_mean(flag, names) + "; its options are " +
             list_names(names);
    }
  const std::string& first = extras.front();
  if (is_point(first)) {
    // The run of point-like words around the first extra, as one quoted argument.
    std::size_t at = 0;
    while (at < args.size() && args[at] != first) ++at;
    std::size_t begin = at, end = at;
    while (begin > 0 && is_point(args[begin - 1])) --begin;
    while (end < args.size() && is_point(args[end])) ++end;
    std::string list;
    for (std::size_t i = begin; i < end; ++i) list += (list.empty() ? "" : " ") + args[i];
    return where + ": a list of points is one argument; quote it: \"" + list + "\"";
  }
  return where + ": unexpected argument '" + one_line(first) + "' (usage: " + usage(t) + ")";
}

// The option or positional CLI11 names in a message, found on the app it was parsing.
const CLI::Option* find_option(const CLI::App* t, const std::string& name) {
  for (; t; t = t->get_parent())
    for (const CLI::Option* o : t->get_options([](const CLI::Option*) { return true; })) {
      if (o->get_name() == name || o->get_name(true) == name) return o;
      for (const std::string& l : o->get_lnames())
        if ("--" + l == name) return o;
    }
  return nullptr;
}
std::string value_kind(const CLI::Option* o) {
  if (!o) return "values";
  const std::string t = o->get_type_name();
  if (t.find("INT") != std::string::npos || t.find("UINT") != std::string::npos) return "integers";
  if (t.find("FLOAT") != std::string::npos) return "numbers";
  return "values";
}

// Every other CLI11 message rewritten in softgfx's words ("At least 4 required but received 3"
// becomes "takes 4 values, got 3").
std::string parse_error_message(const CLI::App& app, const CLI::ParseError& e) {
  const CLI::App* t = deepest_parsed(app);
  const std::string where = t == &app ? "" : command_words(t) + ": ";
  const std::string what = one_line(e.what());
  std::smatch m;
  auto count_of = [&](const std::string& name, const std::string& n, const std::string& got, std::string how) {
    const CLI::Option* o = find_option(t, name);
    const std::string kind = value_kind(o);
    if (o && o->get_items_expected_min() == o->get_items_expected_max()) how = "";  // exactly n
    return where + name + ": takes " + how + n + " " + (n == "1" ? kind.substr(0, kind.size() - 1) : kind) + ", got " +
           got + " (usage: " + usage(t) + ")";
  };
  static const std::regex at_least(R"((.*): At least (\d+) required but received (\d+))");
  static const std::regex at_most(R"((.*): At Most (\d+) required but received (\d+))");
  static const std::regex exactly(R"(Expected exactly (\d+) arguments? to (.*), got (\d+))");
  static const std::regex expected_at_least(R"(Expected at least (\d+) arguments? to (.*), got (\d+))");
  static const std::regex typed_missing(R"((.*): (\d+) required (.*) missing)");
  static const std::regex required(R"((.*) is required)");
  static const std::regex convert(R"(Could not convert: (.*) = (.*))");
  static const std::regex not_allowed(R"(The value (.*) is not an allowed value for (.*))");
  static const std::regex too_many_flag(R"((.*): too many inputs for a flag)");
  static const std::regex bool_flag(R"((.*): Should be true/false or a number)");
  static const std::regex requires_(R"((.*) requires (.*))");
  static const std::regex excludes(R"((.*) excludes (.*))");
  if (what.find("subcommand") != std::string::npos) {
    const std::vector<std::string> names = subcommand_names(*t);
    return where + "a command is required: " + list_names(names) + (t == &app ? " (softgfx --help)" : "");
  }
  if (std::regex_match(what, m, at_least)) return count_of(m[1], m[2], m[3], "at least ");
  if (std::regex_match(what, m, at_most)) return count_of(m[1], m[2], m[3], "at most ");
  if (std::regex_match(what, m, exactly)) return count_of(m[2], m[1], m[3], "");
  if (std::regex_match(what, m, expected_at_least)) return count_of(m[2], m[1], m[3], "at least ");
  if (std::regex_match(what, m, typed_missing)) {
    const std::string kind = value_kind(find_option(t, m[1]));
    return where + m[1].str() + ": needs " + (m[2] == "1" ? "a value" : m[2].str() + " more " + kind) + " (usage: " +
           usage(t) + ")";
  }
  if (std::regex_match(what, m, convert)) {
    const std::string kind = value_kind(find_option(t, m[1]));
    const std::string a = kind == "integers" ? "an integer" : kind == "numbers" ? "a number" : "a valid value";
    return where + m[1].str() + ": '" + m[2].str() + "' is not " + a;
  }
  if (std::regex_match(what, m, not_allowed)) return where + m[2].str() + ": '" + m[1].str() + "' is not allowed";
  if (std::regex_match(what, m, too_many_flag)) return where + m[1].str() + " is a flag and takes no value";
  if (std::regex_match(what, m, bool_flag)) return where + m[1].str() + ": takes true, false or a number";
  if (std::regex_match(what, m, required)) return where + m[1].str() + " is required (usage: " + usage(t) + ")";
  if (std::regex_match(what, m, requires_)) return where + m[1].str() + " needs " + m[2].str();
  if (std::regex_match(what, m, excludes)) return where + m[1].str() + " cannot be used with " + m[2].str();
  return where + what;
}

}  // namespace

namespace {

// The tool's commands, registered on `app`, each with its action.
using Actions = std::vector<std::pair<CLI::App*, Action>>;
Actions register_commands(CLI::App& app) {
  Actions actions;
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
  add(register_compare);
  add(register_spectrum);

  return actions;
}

}  // namespace

std::vector<CommandOption> command_options(const std::vector<std::string>& words) {
  CLI::App app;
  register_commands(app);
  const CLI::App* level = &app;
  for (const std::string& w : words) {
    level = find_subcommand(*level, w);
    if (!level) return {};
  }
  std::vector<CommandOption> options;
  for (const CLI::Option* o : level->get_options([](const CLI::Option*) { return true; })) {
    if (o->get_positional() || o == level->get_help_ptr() || o == level->get_help_all_ptr()) continue;
    for (const std::string& l : o->get_lnames())
      options.push_back({"--" + l, o->get_expected_max() == 0, o->get_description()});
  }
  return options;
}

namespace {

// The tool, with stdout buffered in `buffered` until the command succeeds.
int run_buffered(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
                 std::ostringstream& buffered) {
  CLI::App app{"softgfx: the classical computer-graphics pipeline in software", "softgfx"};
  app.set_version_flag("--version", std::string("softgfx ") + SOFTGFX_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  const Actions actions = register_commands(app);

  Io io{buffered, err};
  try {
    check_command_words(app, args);
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 consumes from the back
    app.parse(reversed);
    // The library's errors about its fields are told in the command's flags (flag_names.h).
    // (a named pair, not a structured binding: clang before 16 cannot capture bindings)
    for (auto& entry : actions)
      if (entry.first->parsed())
        naming_flags(flag_names_of(entry.first->get_name()), [&] { entry.second(io); });
  } catch (const SilentExit& e) {
    return e.status;
  } catch (const UsageError& e) {
    err << "softgfx: error: " << e.message << "\n";
    return 2;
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
  } catch (const CLI::ExtrasError&) {
    err << "softgfx: error: " << extras_message(app, args) << "\n";
    return 2;
  } catch (const CLI::ParseError& e) {
    err << "softgfx: error: " << parse_error_message(app, e) << "\n";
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

}  // namespace

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::ostringstream buffered;
  return run_buffered(args, out, err, buffered);
}

int run_capturing(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, RenderCapture& capture) {
  CapturingStream buffered(capture);
  return run_buffered(args, out, err, buffered);
}

int run_capturing(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, PixelCapture& capture) {
  CapturingStream buffered(capture);
  return run_buffered(args, out, err, buffered);
}

}  // namespace softgfx::cli
