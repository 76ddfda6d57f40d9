// The playground's entry point: the CLI itself (cli::run, as src/cmd/main.cpp calls it), exported
// to the page's worker, which calls it once per run() with the page's argument list.  Standard
// output and error go to Emscripten's streams, which the worker collects byte by byte.
#include <emscripten/emscripten.h>

#include <iostream>
#include <string>
#include <vector>

#include "cmd/cli.h"

extern "C" EMSCRIPTEN_KEEPALIVE int softgfx_run(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  int status = 0;
  {
    status = softgfx::cli::run(args, std::cout, std::cerr);
  }
  std::cout.flush();
  if (!std::cout) {
    std::cout.clear();
    std::cerr << "softgfx: error: cannot write to standard output\n";
    status = 1;
  }
  std::cerr.flush();
  return status;
}
