// The native half of the Python module `softgfx` (python/softgfx/__init__.py is the other): the
// tool's commands run in process (cli::run, the same parser, checks, messages and --json answers
// as `softgfx ...`), `render` with its image handed back in memory (cmd/render_capture.h) and
// shown to numpy without a copy, the 2D commands' pixel and span lists likewise (the library's
// own vector, moved into a capsule that owns it), and the library's image writers.  No algorithm
// lives here.  Invariants: the interpreter lock is released while a command runs; every array
// keeps the memory it shows alive (an Image's arrays hold the render's shared owner, a pixel
// array its vector's capsule), so it outlives the Image or the call it came from.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <variant>
#include <vector>

#include "cmd/cli.h"
#include "cmd/render_capture.h"

#include <softgfx/image/exr_io.h>
#include <softgfx/image/image_io.h>
#include <softgfx/pipeline/render_scene.h>
#include <softgfx/raster2d/pixel.h>
#include <softgfx/raster2d/polygon_fill.h>
#include <softgfx/util/error.h>

namespace py = pybind11;

// The library is compiled as the tool is (position-independent executable code, python/CMakeLists.txt),
// and such code reads glibc's flag __libc_single_threaded directly, as only an executable can.
// The module gives it its own copy, 0 = "the process may have several threads": libstdc++ then
// always counts references atomically, which is right in any process (the interpreter's threads).
extern "C" {
char __libc_single_threaded = 0;  // NOLINT: the name is glibc's (<sys/single_threaded.h>)
}

namespace {

// A command's exit status, stdout and stderr, as the tool gives them.
using CommandOutput = std::tuple<int, std::string, std::string>;

// The command run with the lock released: plain, or with one of the captures (render_capture.h).
template <class Run>
CommandOutput run_unlocked(Run run) {
  std::ostringstream out, err;
  int status = 0;
  {
    py::gil_scoped_release unlocked;
    status = run(out, err);
  }
  return {status, out.str(), err.str()};
}

CommandOutput run_command(const std::vector<std::string>& args, softgfx::cli::RenderCapture* capture) {
  return run_unlocked([&](std::ostream& out, std::ostream& err) {
    return capture ? softgfx::cli::run_capturing(args, out, err, *capture) : softgfx::cli::run(args, out, err);
  });
}

// A pixel or span list the library returned, owned by the capsule that is the base of the array
// over it (freed when the last array over it goes).
struct LibraryRows {
  std::variant<softgfx::PixelList, std::vector<softgfx::Span>> rows;
  const void* data() const {
    return std::visit([](const auto& v) -> const void* { return v.data(); }, rows);
  }
};
constexpr const char* kRowsCapsule = "softgfx.LibraryRows";

// numpy's int64 (N, columns) over the rows' own memory: a Pixel is (x, y) and a Span
// (y, x_first, x_last), each a row of 64-bit integers with nothing between them.
template <class Row, py::ssize_t Columns>
py::array rows_array(std::vector<Row>&& rows) {
  static_assert(std::is_standard_layout_v<Row> && sizeof(Row) == Columns * sizeof(std::int64_t));
  const py::ssize_t n = static_cast<py::ssize_t>(rows.size());
  auto owned = std::make_unique<LibraryRows>(LibraryRows{std::move(rows)});
  const auto* data = static_cast<const std::int64_t*>(owned->data());
  py::capsule owner(owned.get(), kRowsCapsule, [](PyObject* capsule) {
    delete static_cast<LibraryRows*>(PyCapsule_GetPointer(capsule, kRowsCapsule));
  });
  owned.release();  // (the capsule owns it now)
  return py::array(py::dtype::of<std::int64_t>(), {n, Columns},
                   {py::ssize_t{sizeof(Row)}, py::ssize_t{sizeof(std::int64_t)}}, data, owner);
}
static_assert(offsetof(softgfx::Pixel, x) == 0 && offsetof(softgfx::Pixel, y) == sizeof(std::int64_t));
static_assert(offsetof(softgfx::Span, y) == 0 && offsetof(softgfx::Span, x_first) == sizeof(std::int64_t) &&
              offsetof(softgfx::Span, x_last) == 2 * sizeof(std::int64_t));

// One render, shared by the Image and every array of its pixels.
struct Rendered {
  softgfx::RenderResult result;
  bool has_depth = false;  // Image.depth (--depth-out's values)
  bool exr_depth = false;  // the Z channel of Image.save("x.exr"), as the CLI's -o x.exr
};
using RenderedPtr = std::shared_ptr<const Rendered>;

// A capsule that holds the render alive for as long as an array points into it.
py::capsule owner_of(const RenderedPtr& r) {
  return py::capsule(new RenderedPtr(r), [](void* p) { delete static_cast<RenderedPtr*>(p); });
}

// (H, W, 3) float32 view of the linear RGBA pixels (alpha skipped by the strides).
py::array rgb_view(const RenderedPtr& r) {
  const softgfx::Image& img = r->result.color;
  const auto* data = reinterpret_cast<const float*>(img.pixels().data());
  const py::ssize_t w = img.width(), h = img.height(), px = sizeof(softgfx::Rgba);
  py::array a(py::dtype::of<float>(), {h, w, py::ssize_t{3}}, {px * w, px, py::ssize_t{sizeof(float)}}, data,
              owner_of(r));
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

py::object depth_view(const RenderedPtr& r) {
  if (!r->has_depth || r->result.depth.empty()) return py::none();
  const py::ssize_t w = r->result.color.width(), h = r->result.color.height();
  py::array a(py::dtype::of<float>(), {h, w}, {py::ssize_t{sizeof(float)} * w, py::ssize_t{sizeof(float)}},
              r->result.depth.data(), owner_of(r));
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

struct PyImage {
  RenderedPtr rendered;
  py::dict info;  // the command's --json answer
};

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "Native part of softgfx: the tool's commands in process (use the package softgfx).";
  static py::exception<softgfx::Error> error(m, "Error", PyExc_ValueError);
  error.doc() = "Bad input: the message is softgfx's, without the 'softgfx: error: ' prefix.";
  // The library's errors: I/O failures (exit status 1) are OSError, the rest softgfx.Error.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const softgfx::Error& e) {
      if (e.kind() == softgfx::ErrorKind::Io)
        PyErr_SetString(PyExc_OSError, e.what());
      else
        error(e.what());
    }
  });

  m.def(
      "run", [](const std::vector<std::string>& args) { return run_command(args, nullptr); }, py::arg("args"),
      "Runs `softgfx ARGS...` in process: (exit status, stdout, stderr).");

  m.def(
      "run_rows",
      [](const std::vector<std::string>& args) {
        softgfx::cli::PixelCapture capture;
        auto [status, out, err] = run_unlocked([&](std::ostream& o, std::ostream& e) {
          return softgfx::cli::run_capturing(args, o, e, capture);
        });
        py::object rows = py::none();
        if (status == 0 && capture.pixels) rows = rows_array<softgfx::Pixel, 2>(std::move(*capture.pixels));
        if (status == 0 && capture.spans) rows = rows_array<softgfx::Span, 3>(std::move(*capture.spans));
        return std::make_tuple(status, out, err, rows);
      },
      py::arg("args"),
      "Runs a 2D command (draw ..., fill polygon) in process, keeping its result: (exit status, stdout, stderr, "
      "int64 array of its pixels (N, 2) or spans (M, 3) over the library's own list, or None).");

  m.def(
      "_rows_address",
      [](const py::capsule& owner) {
        if (std::string_view(owner.name() ? owner.name() : "") != kRowsCapsule)
          throw py::type_error("not the owner of a softgfx pixel array");
        return reinterpret_cast<std::uintptr_t>(owner.get_pointer<LibraryRows>()->data());
      },
      py::arg("owner"), "The address of the list an array of run_rows shows (its base): for the tests.");

  m.def(
      "command_options",
      [](const std::vector<std::string>& words) {
        std::vector<std::tuple<std::string, bool, std::string>> options;
        for (const softgfx::cli::CommandOption& o : softgfx::cli::command_options(words))
          options.emplace_back(o.name, o.flag, o.help);
        return options;
      },
      py::arg("words"), "The long options of a command: (name, is a flag, help) each.");

  py::class_<PyImage>(m, "Image", py::buffer_protocol(), R"doc(A rendered image: linear float RGB, row 0 at the top.

rgb     float32 (H, W, 3), read-only, sharing the image's memory (numpy.asarray(image) too);
        arrays of it stay valid after the Image is gone.
depth   float32 (H, W): the view-space z_v of the nearest surface (inf: nothing), or None
        (radiosity, wireframe).
width, height; time_ms {"load", "build", "render"}; info: the CLI's --json answer.
save(path, srgb=False): PNG, PPM, PFM or EXR (with Z) by the extension, with the CLI's writer.
_repr_png_(): PNG bytes, so that Jupyter shows the image.)doc")
      .def_buffer([](PyImage& self) {
        const softgfx::Image& img = self.rendered->result.color;
        const py::ssize_t w = img.width(), h = img.height(), px = sizeof(softgfx::Rgba);
        return py::buffer_info(const_cast<softgfx::Rgba*>(img.pixels().data()), sizeof(float),
                               py::format_descriptor<float>::format(), 3, {h, w, py::ssize_t{3}},
                               {px * w, px, py::ssize_t{sizeof(float)}}, /*readonly=*/true);
      })
      .def_property_readonly(
          "width", [](const PyImage& self) { return self.rendered->result.color.width(); }, "Width in pixels.")
      .def_property_readonly(
          "height", [](const PyImage& self) { return self.rendered->result.color.height(); }, "Height in pixels.")
      .def_property_readonly(
          "rgb", [](const PyImage& self) { return rgb_view(self.rendered); },
          "float32 (H, W, 3), linear RGB, row 0 at the top: the image's own memory (read-only, no copy); "
          "the array keeps the render alive.")
      .def_property_readonly(
          "depth", [](const PyImage& self) { return depth_view(self.rendered); },
          "float32 (H, W): the view-space z_v of the nearest surface (inf where nothing is hit), as "
          "--depth-out writes it; None for radiosity and wireframe.")
      .def_readwrite("info", &PyImage::info, "The CLI's --json answer for this render (without the file names).")
      .def(
          "_save",
          [](const PyImage& self, const std::string& path, bool srgb) {
            softgfx::WriteOptions wo;
            wo.srgb = srgb;
            const Rendered& r = *self.rendered;
            py::gil_scoped_release unlocked;
            // As the CLI's -o: an EXR file takes the depths as its Z channel where there are any.
            if (softgfx::is_exr_path(path))
              softgfx::write_exr(r.result.color, path, r.exr_depth ? &r.result.depth : nullptr);
            else
              softgfx::write_image(r.result.color, path, wo);
          },
          py::arg("path"), py::arg("srgb") = false);

  m.def(
      "render",
      [](const std::vector<std::string>& args, std::optional<std::string> scene_text, const std::string& base_dir,
         const std::string& scene_name) {
        auto rendered = std::make_shared<Rendered>();
        softgfx::cli::RenderCapture capture;
        capture.scene_text = std::move(scene_text);
        capture.scene_base_dir = base_dir;
        capture.scene_name = scene_name;
        auto [status, out, err] = run_command(args, &capture);
        py::object image = py::none();
        if (status == 0) {
          rendered->result = std::move(capture.result);
          rendered->has_depth = capture.has_depth;
          rendered->exr_depth = capture.exr_depth;
          image = py::cast(PyImage{std::move(rendered), py::dict()});
        }
        return std::make_tuple(status, out, err, image);
      },
      py::arg("args"), py::arg("scene_text"), py::arg("base_dir"), py::arg("scene_name"),
      "Runs `softgfx render ARGS...` in process, keeping the image: (status, stdout, stderr, Image or None).");
}
