// Input errors: thrown where input enters (scene, WKT, shape parameters), never from
// inner loops. The CLI maps them to exit code 2 with the message on one line.
#pragma once
#include <cstdio>
#include <stdexcept>
#include <string>

namespace afpack {

struct Input_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A number in a message: six significant digits, as %g writes it.
inline std::string message_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace afpack
