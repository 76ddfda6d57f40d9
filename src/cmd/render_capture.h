// The tool's commands run in process for a binding (the Python module): `softgfx render` with the
// same arguments, parser, checks, messages and --json answer as the command, its image handed
// back in memory instead of written to files, and a scene given as JSON text instead of SCENE;
// the 2D commands with the library's pixel list itself handed over (moved, never copied), so a
// binding shows that memory as its array; and each command's options, for a binding that passes
// keyword arguments through as flags.
#pragma once

#include <iosfwd>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <softgfx/pipeline/render_scene.h>
#include <softgfx/raster2d/pixel.h>
#include <softgfx/raster2d/polygon_fill.h>

namespace softgfx::cli {

struct RenderCapture {
  // In: a scene as JSON text (instead of SCENE or --scene), its relative paths resolved against
  // scene_base_dir ("" = the current directory); named scene_name in messages.
  std::optional<std::string> scene_text;
  std::string scene_base_dir;
  std::string scene_name = "scene";
  // Out: the render (its color, and its depth when the method has depths); no file is written.
  RenderResult result;
  bool has_depth = false;   // depths as --depth-out gives them (raster, raytrace)
  bool exr_depth = false;   // depths as -o FILE.exr's Z channel takes them (also radiosity)
};

// Out: the result of `draw line|circle|ellipse` (pixels) or of `fill polygon` (spans), the very
// vector the library returned, moved here after the command's checks, limits and pictures.  A
// command that hands its result over prints only a --json answer (the binding asks for one when
// it wants more than the list: the trace), never its text listing.
struct PixelCapture {
  std::optional<PixelList> pixels;
  std::optional<std::vector<Span>> spans;
};

// The command's buffered stdout when it runs for a capture: the capture rides on the stream, so
// the Io that every command sees stays as it is; `render` looks for its capture
// (render_capture_of), the 2D commands for theirs (pixel_capture_of).
class CapturingStream : public std::ostringstream {
 public:
  explicit CapturingStream(RenderCapture& capture) : render_(&capture) {}
  explicit CapturingStream(PixelCapture& capture) : pixels_(&capture) {}
  RenderCapture* render_capture() const { return render_; }
  PixelCapture* pixel_capture() const { return pixels_; }

 private:
  RenderCapture* render_ = nullptr;
  PixelCapture* pixels_ = nullptr;
};
inline RenderCapture* render_capture_of(std::ostream& out) {
  auto* s = dynamic_cast<CapturingStream*>(&out);
  return s ? s->render_capture() : nullptr;
}
inline PixelCapture* pixel_capture_of(std::ostream& out) {
  auto* s = dynamic_cast<CapturingStream*>(&out);
  return s ? s->pixel_capture() : nullptr;
}

// cli::run (cli.h) with `render`'s image handed to `capture` instead of written.
int run_capturing(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, RenderCapture& capture);
// cli::run with the pixels or spans of a 2D command handed to `capture` (see PixelCapture).
int run_capturing(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, PixelCapture& capture);

// The options of the command `words` ({"render"}, {"draw", "line"}) as the CLI takes them: the
// long name ("--max-depth"), whether it is a flag (takes no value) and its help line.
struct CommandOption {
  std::string name;
  bool flag = false;
  std::string help;
};
std::vector<CommandOption> command_options(const std::vector<std::string>& words);

}  // namespace softgfx::cli
