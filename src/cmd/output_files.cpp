#include "cmd/output_files.h"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include <sys/stat.h>

#include <softgfx/image/exr_io.h>
#include <softgfx/image/image_io.h>
#include <softgfx/util/atomic_file.h>
#include <softgfx/util/error.h>
#include <softgfx/util/input_file.h>

namespace softgfx::cli {
namespace {

namespace fs = std::filesystem;

// The file a path will name once written: its directory resolved (symbolic links, `.` and `..`)
// and the last component kept, or the target itself resolved where it exists (a link to a file).
fs::path resolved(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::absolute(path, ec);
  if (ec) return fs::path(path).lexically_normal();
  fs::path r = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : r;
}

// The same existing file under two names (hard links, bind mounts): same device and inode.
bool same_existing_file(const std::string& a, const std::string& b) {
  struct stat sa {}, sb {};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

}  // namespace

void check_output_files(const std::vector<OutputFile>& outputs) {
  for (const OutputFile& o : outputs)
    if (!o.path.empty() && !is_exr_path(o.path)) image_format_for(o.path);  // every output is an image: its format by extension
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    if (outputs[i].path.empty()) continue;
    for (std::size_t j = 0; j < i; ++j) {
      if (outputs[j].path.empty()) continue;
      if (resolved(outputs[i].path) == resolved(outputs[j].path) || same_existing_file(outputs[i].path, outputs[j].path))
        fail(outputs[i].option + ": '" + outputs[i].path + "' is the same file as " + outputs[j].option + " '" +
             outputs[j].path + "' (one would overwrite the other)");
    }
  }
  for (const OutputFile& o : outputs) {
    if (o.path.empty()) continue;
    std::error_code ec;
    if (fs::is_directory(o.path, ec)) fail_io(o.option + ": cannot write " + quoted_path(o.path) + ": it is a directory");
    try {
      AtomicFile probe(o.path);  // removed again when it goes out of scope
    } catch (const Error& e) {
      // The message names the path as written; a relative one also as the file it resolves to.
      std::string what = e.what();
      const std::string written = "'" + o.path + "'";
      if (const auto at = what.find(written); at != std::string::npos) what.replace(at, written.size(), quoted_path(o.path));
      throw Error(o.option + ": " + what, e.kind());
    }
  }
}

void write_output_files(const std::vector<OutputWriter>& writers) {
  std::size_t done = 0;
  try {
    for (; done < writers.size(); ++done) writers[done].write();
  } catch (...) {
    // (The earlier files are this command's own new results: removing them is all-or-nothing.)
    for (std::size_t k = 0; k < done; ++k) std::remove(writers[k].path.c_str());
    throw;
  }
}

}  // namespace softgfx::cli
