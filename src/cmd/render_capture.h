// The tool's commands run in process for a binding (the Python module): `softgfx render` with the
// same arguments, parser, checks, messages and --json answer as the command, its image handed
// back in memory instead of written to files, and a scene given as JSON text instead of SCENE;
// and each command's options, for a binding that passes keyword arguments through as flags.
#pragma once

#include <iosfwd>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <softgfx/pipeline/render_scene.h>

namespace softgfx::cli {

struct RenderCapture {
  // In: a scene as JSON text (instead of SCENE or --scene), its relative paths resolved against
  // scene_base_dir ("" = the current directory); named scene_name in messages.
  std::optional<std::string> scene_text;
  std::string scene_base_dir;
  std::string scene_name = "scene";
  // Out: the render (its color, and its depth when the method has depths); no file is written.
  RenderResult result;
  bool has_depth = false;
};

// The command's buffered stdout when it runs for a capture: the capture rides on the stream, so
// the Io that every command sees stays as it is; `render` looks for it (render_capture_of).
class CapturingStream : public std::ostringstream {
 public:
  explicit CapturingStream(RenderCapture& capture) : capture_(&capture) {}
  RenderCapture& capture() const { return *capture_; }

 private:
  RenderCapture* capture_;
};
inline RenderCapture* render_capture_of(std::ostream& out) {
  auto* s = dynamic_cast<CapturingStream*>(&out);
  return s ? &s->capture() : nullptr;
}

// cli::run (cli.h) with `render`'s image handed to `capture` instead of written.
int run_capturing(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, RenderCapture& capture);

// The options of the command `words` ({"render"}, {"draw", "line"}) as the CLI takes them: the
// long name ("--max-depth"), whether it is a flag (takes no value) and its help line.
struct CommandOption {
  std::string name;
  bool flag = false;
  std::string help;
};
std::vector<CommandOption> command_options(const std::vector<std::string>& words);

}  // namespace softgfx::cli
