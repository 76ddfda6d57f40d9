// SVG loading speed: a generated drawing of 100 000 <line> elements with stroke attributes
// (about 10.8 MB, seeded, the same bytes on every machine) parsed by softgfx::parse_svg, median
// MB/s over --reps passes; --write FILE also writes the drawing for `softgfx render2d`.  --load FILE
// instead times one load_svg of FILE (as `softgfx render2d`'s time_ms.load: the file mapped or
// read, then parsed), wall-clock and thread CPU, with the minor page faults it took (getrusage).
//   svg_load [--reps N] [--lines N] [--write FILE] | svg_load --load FILE
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <sys/resource.h>

#include <softgfx/raster2d/svg.h>

namespace {

// Lines with endpoints on pixel centres of a 1024 × 1024 drawing, each with its own colour.
std::string lines_svg(int count) {
  std::mt19937 rng(2024);
  std::uniform_int_distribution<int> coord(0, 1023), color(0, 0xFFFFFF);
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1024\" height=\"1024\" viewBox=\"0 0 1024 1024\">\n";
  char buf[160];
  for (int i = 0; i < count; ++i) {
    const int x1 = coord(rng), y1 = coord(rng), x2 = coord(rng), y2 = coord(rng), c = color(rng);
    std::snprintf(buf, sizeof buf,
                  "<line x1=\"%d.5\" y1=\"%d.5\" x2=\"%d.5\" y2=\"%d.5\" stroke=\"#%06x\" stroke-width=\"1\" "
                  "stroke-linecap=\"butt\"/>\n",
                  x1, y1, x2, y2, c);
    s += buf;
  }
  s += "</svg>\n";
  return s;
}

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

// One load_svg in this (fresh) process: what `softgfx render2d` times as its load phase.
int load_once(const std::string& path) {
  const long f0 = minor_faults();
  const double c0 = thread_cpu_ms();
  const auto t0 = std::chrono::steady_clock::now();
  const softgfx::SvgDocument doc = softgfx::load_svg(path);
  const auto t1 = std::chrono::steady_clock::now();
  const double cpu = thread_cpu_ms() - c0;
  const long faults = minor_faults() - f0;
  std::printf("%s: %zu items: load_svg %.1f ms wall, %.1f ms thread CPU, %ld minor page faults\n", path.c_str(),
              doc.items.size(), std::chrono::duration<double, std::milli>(t1 - t0).count(), cpu, faults);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 7, count = 100'000;
  std::string write;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--reps" && i + 1 < argc) reps = std::max(1, std::atoi(argv[++i]));
    else if (a == "--lines" && i + 1 < argc) count = std::max(1, std::atoi(argv[++i]));
    else if (a == "--write" && i + 1 < argc) write = argv[++i];
    else if (a == "--load" && i + 1 < argc) return load_once(argv[++i]);
    else {
      std::cerr << "usage: svg_load [--reps N] [--lines N] [--write FILE] | svg_load --load FILE\n";
      return 2;
    }
  }
  const std::string text = lines_svg(count);
  if (!write.empty()) {
    std::ofstream f(write, std::ios::binary);
    f << text;
    if (!f) {
      std::cerr << "svg_load: cannot write " << write << "\n";
      return 1;
    }
  }
  std::vector<double> ms;
  std::size_t items = 0;
  for (int r = 0; r < reps; ++r) {
    // CPU time of this thread (the machine may be shared), the document's destruction excluded.
    const double t0 = thread_cpu_ms();
    const softgfx::SvgDocument doc = softgfx::parse_svg(text, "lines.svg");
    ms.push_back(thread_cpu_ms() - t0);
    items = doc.items.size();
  }
  const double first = ms.front();  // the cold pass: the display list's memory is new to the process
  std::sort(ms.begin(), ms.end());
  const double med = ms.size() % 2 ? ms[ms.size() / 2] : 0.5 * (ms[ms.size() / 2 - 1] + ms[ms.size() / 2]);
  const double mb = static_cast<double>(text.size()) / 1e6;
  std::printf("%zu bytes, %zu items: parse_svg median %.1f ms (thread CPU) over %d passes, %.0f MB/s; first pass %.1f ms, %.0f MB/s\n",
              text.size(), items, med, reps, mb / (med / 1e3), first, mb / (first / 1e3));
  return 0;
}
