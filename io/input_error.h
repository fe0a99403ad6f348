// The error every io/ reader throws for bad input (JSON, .npy, .npz).
#pragma once

#include <stdexcept>

namespace fsg::io {

// Bad input; the message is complete ("SOURCE: PATH: problem").
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fsg::io
