// The output files of a command, checked before any work: a command that will fail to write its
// result must fail before it spends minutes rendering, and must leave nothing behind.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace softgfx::cli {

// One output a command will write: the option that names it (for the message) and its path.
struct OutputFile {
  std::string option;
  std::string path;
};

// Checks every non-empty path of `outputs` (all images) before the work starts:
//   - an extension that names no image format is bad input (image_io.h's image_format_for);
//   - two outputs naming the same file (also through other spellings: ./x, a/../x, a symbolic link,
//     a hard link) are bad input (exit 2), since one would silently overwrite the other;
//   - a path whose directory is missing or unwritable, or that is a directory, is an I/O error
//     (exit 1) naming the option and the path.  The check creates and removes a temporary file
//     beside the target exactly as the final write does (util/atomic_file.h), so a later write can
//     fail only for reasons that arise meanwhile (a full disk).
void check_output_files(const std::vector<OutputFile>& outputs);

// Writes a command's outputs in order; when one fails, the outputs written before it in this call
// are removed again, so that a failed command leaves no output behind.  Each writer writes one file
// all-or-nothing (util/atomic_file.h).
struct OutputWriter {
  std::string path;
  std::function<void()> write;
};
void write_output_files(const std::vector<OutputWriter>& writers);

}  // namespace softgfx::cli
