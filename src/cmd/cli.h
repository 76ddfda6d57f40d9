// The command-line tool's frame: one entry point that parses arguments with CLI11, dispatches
// to a subcommand (one file each, each a thin layer over the library) and turns every error
// into the contract's single "softgfx: error: ..." line and exit status.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace softgfx::cli {

// Where a subcommand writes.  Output is collected and flushed only on success, so a failing
// command prints nothing on stdout.
struct Io {
  std::ostream& out;
  std::ostream& err;
};

// A subcommand registers its options on `app` and returns the action to run after parsing.
using Action = std::function<void(Io&)>;
using Registrar = std::function<Action(CLI::App& parent)>;

// Runs the CLI in-process (the tests call this; main() does too).  Returns the exit status.
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// Helpers shared by subcommands.
void print_json(Io& io, const nlohmann::json& j);
// Adds the --json flag every subcommand takes.
void add_json_flag(CLI::App& sub, bool& flag);

// Subcommand registrars (one per file in src/cmd/).
Action register_transform(CLI::App& app);
Action register_color(CLI::App& app);
Action register_mesh(CLI::App& app);
Action register_scenes(CLI::App& app);
Action register_render(CLI::App& app);
Action register_curve(CLI::App& app);
Action register_surface(CLI::App& app);
Action register_wireframe(CLI::App& app);
Action register_draw(CLI::App& app);
Action register_fill(CLI::App& app);
Action register_clip(CLI::App& app);
Action register_render2d(CLI::App& app);
Action register_formfactor(CLI::App& app);
Action register_compare(CLI::App& app);
Action register_spectrum(CLI::App& app);

}  // namespace softgfx::cli
