// Input errors: thrown where input enters (scene, WKT, shape parameters), never from
// inner loops. The CLI maps them to exit code 2 with the message on one line.
#pragma once
#include <stdexcept>
#include <string>

namespace afpack {

struct Input_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace afpack
