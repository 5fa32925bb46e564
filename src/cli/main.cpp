// afpack command-line entry point.
#include <cstring>
#include <iostream>

namespace {
const char* usage =
    "afpack - dense packings of convex polygons (Xia et al. 2023 advancing front)\n"
    "\n"
    "usage:\n"
    "  afpack --help\n";
}

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::cout << usage;
    return 0;
  }
  std::cerr << "afpack: unknown command '" << argv[1] << "' (see afpack --help)\n";
  return 2;
}
