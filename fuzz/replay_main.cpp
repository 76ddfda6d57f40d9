// Replays fuzz inputs without libFuzzer, so that every build (g++ release and debug included)
// runs the committed corpus and every crash input found so far as a regular test:
//   softgfx_fuzz_replay TARGET DIR_OR_FILE...
// feeds each file (each regular file of each folder, in name order) to TARGET's
// LLVMFuzzerTestOneInput.  A finding aborts (uncaught exception, sanitizer report, crash) after
// the file's name has been printed, so the test log names the input.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

// Each target's source is compiled here with LLVMFuzzerTestOneInput renamed to fuzz_entry_NAME
// (see fuzz/CMakeLists.txt).
#define SOFTGFX_FUZZ_TARGETS(X) X(transform) X(obj) X(obj_share) X(mtl) X(ply) X(ply_share) X(scene) X(svg) X(png) X(ppm) X(pfm) X(spectrum) X(stl) X(off) X(gltf)
#define SOFTGFX_DECLARE(name) extern "C" int fuzz_entry_##name(const std::uint8_t* data, std::size_t size);
SOFTGFX_FUZZ_TARGETS(SOFTGFX_DECLARE)

namespace {

using Entry = int (*)(const std::uint8_t*, std::size_t);
struct Target {
  const char* name;
  Entry entry;
};
#define SOFTGFX_ENTRY(name) Target{#name, fuzz_entry_##name},
const Target kTargets[] = {SOFTGFX_FUZZ_TARGETS(SOFTGFX_ENTRY)};

std::vector<std::filesystem::path> inputs_of(const std::filesystem::path& p) {
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(p)) {
    for (const auto& e : std::filesystem::directory_iterator(p))
      if (e.is_regular_file() && e.path().filename().string()[0] != '.') files.push_back(e.path());
    std::sort(files.begin(), files.end());
  } else if (std::filesystem::is_regular_file(p)) {
    files.push_back(p);
  }
  return files;
}

std::string read_all(const std::filesystem::path& file) {
  std::string bytes;
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (!f) {
    std::perror(file.c_str());
    std::exit(2);
  }
  char buf[1 << 16];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) bytes.append(buf, n);
  std::fclose(f);
  return bytes;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s TARGET DIR_OR_FILE...\n", argv[0]);
    return 2;
  }
  const Target* target = nullptr;
  for (const Target& t : kTargets)
    if (std::strcmp(t.name, argv[1]) == 0) target = &t;
  if (!target) {
    std::fprintf(stderr, "%s: unknown target '%s'\n", argv[0], argv[1]);
    return 2;
  }
  int count = 0;
  for (int i = 2; i < argc; ++i) {
    for (const auto& file : inputs_of(argv[i])) {
      const std::string bytes = read_all(file);
      std::printf("%s: %s (%zu bytes)\n", target->name, file.c_str(), bytes.size());
      std::fflush(stdout);
      target->entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      ++count;
    }
  }
  std::printf("%s: %d inputs replayed\n", target->name, count);
  // A target without any input is a mistake in the test set-up (a moved or empty corpus).
  return count > 0 ? 0 : 1;
}
