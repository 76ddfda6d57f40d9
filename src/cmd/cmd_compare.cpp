// softgfx compare A B [-o OUT.png] [--tolerance T] [--json]: two images side by side with their
// differing pixels marked, and how many differ by how much (image/image_compare.h).  A and B are
// image files, or quoted softgfx commands that write an image to "{}" (run in-process through
// cli::run, never by spawning a process), so two methods can be compared in one line.
#include "cmd/cli.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <ostream>
#include <sstream>

#include <unistd.h>

#include "cmd/image_files.h"
#include "cmd/output_files.h"
#include "cmd/shell_words.h"

#include <softgfx/image/image_compare.h>
#include <softgfx/image/image_io.h>
#include <softgfx/util/error.h>
#include <softgfx/util/format.h>

namespace softgfx::cli {
namespace {

struct CompareOptions {
  std::string a, b;
  std::string output;
  double tolerance = 0;
  bool json = false;
};

// A private scratch folder for the images the commands write, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "softgfx-compare-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) fail_io("compare: cannot create a temporary folder in " + pattern);
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

bool is_command(const std::string& arg) { return arg.find("{}") != std::string::npos; }

// `arg` as an image: a file, or the image a softgfx command writes to "{}".
Image input_image(const std::string& arg, const char* which, const ScratchDir* scratch) {
  if (!is_command(arg)) return load_image_file(arg);
  std::vector<std::string> words = shell_words(arg);
  if (!words.empty() && words[0] == "softgfx") words.erase(words.begin());
  if (words.empty()) fail(std::string(which) + ": an empty command");
  if (words[0] == "compare") fail(std::string(which) + ": a command to compare cannot be compare itself");
  const std::string file = (scratch->path() / (std::string(which) + ".png")).string();
  for (std::string& w : words)
    for (std::size_t at; (at = w.find("{}")) != std::string::npos;) w.replace(at, 2, file);
  std::ostringstream out, err;
  const int status = run(words, out, err);
  if (status != 0) {
    std::string why = err.str();
    if (!why.empty() && why.back() == '\n') why.pop_back();
    const std::string prefix = "softgfx: error: ";
    if (why.rfind(prefix, 0) == 0) why.erase(0, prefix.size());
    throw Error(std::string(which) + ": the command \"" + arg + "\" failed: " + why,
                status == 1 ? ErrorKind::Io : ErrorKind::BadInput);
  }
  if (!std::filesystem::exists(file))
    fail(std::string(which) + ": the command \"" + arg + "\" wrote no image to {} (give {} as its output file)");
  return load_image_file(file);
}

void run_compare(Io& io, const CompareOptions& o) {
  if (!(o.tolerance >= 0) || !std::isfinite(o.tolerance)) fail("--tolerance: must be a finite number at least 0");
  check_output_files({{"-o", o.output}});
  std::unique_ptr<ScratchDir> scratch;
  if (is_command(o.a) || is_command(o.b)) scratch = std::make_unique<ScratchDir>();
  const Image a = input_image(o.a, "A", scratch.get());
  const Image b = input_image(o.b, "B", scratch.get());
  const ImageComparison c = compare_images(a, b, {o.tolerance});
  if (!o.output.empty()) {
    const Image picture = comparison_picture(a, b, c);
    write_output_files({{o.output, [&] { save_image_file(picture, o.output); }}});
  }
  const std::size_t pixels = static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height);
  if (o.json) {
    nlohmann::json j;
    j["width"] = c.width;
    j["height"] = c.height;
    j["pixels"] = pixels;
    j["differing_pixels"] = c.differing_pixels;
    j["max_difference"] = c.max_difference;
    j["mean_difference"] = c.mean_difference;
    j["first_difference"] = c.differing_pixels ? nlohmann::json::array({c.first_x, c.first_y}) : nlohmann::json(nullptr);
    j["output"] = o.output.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.output);
    print_json(io, j);
    return;
  }
  io.out << c.width << "x" << c.height << ": " << c.differing_pixels << " of " << pixels << " pixels differ";
  if (c.differing_pixels > 0)
    io.out << " (first at " << c.first_x << "," << c.first_y << "), max channel difference "
           << format_number(c.max_difference) << " (" << format_number(std::round(c.max_difference * 255 * 100) / 100)
           << "/255), mean " << format_number(c.mean_difference);
  io.out << "\n";
  if (!o.output.empty())
    io.out << "wrote " << o.output << " (" << 3 * c.width + 8 << "x" << c.height
           << ": A | B | the differing pixels in red)\n";
}

}  // namespace

Action register_compare(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* sub = app.add_subcommand("compare", "Compare two images: the differing pixels, counted and shown");
  sub->add_option("A", o->a, "An image (PNG/PPM/PFM), or a quoted softgfx command writing its image to {}")->required();
  sub->add_option("B", o->b, "The image to compare with A (same size)")->required();
  sub->add_option("-o,--output", o->output, "Write A, B and the differences side by side to this image");
  sub->add_option("--tolerance", o->tolerance,
                  "A channel difference up to this counts as equal (image values: 1 = full scale) [0]");
  add_json_flag(*sub, o->json);
  sub->footer(
      "Example: softgfx compare \"draw line 0 0 9 4 --png {}\" \"draw line 0 0 9 4 --algo dda --png {}\" -o diff.png");
  return [o](Io& io) { run_compare(io, *o); };
}

}  // namespace softgfx::cli
