#pragma once
// The three kinds of error in ecosim (see docs/architecture.md):
//  - InputError: bad configuration or data, found before anything runs; exit code 2.
//  - recoverable simulation trouble is counted in diagnostics records, not thrown;
//  - Error: anything fatal at run time (a failed database write, a lost simulation); exit code 1.
#include <stdexcept>
#include <string>

namespace ecosim {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A problem with an input file or option. The message already names the file, the line or key, and
// what was expected, in the form "file:line:col: key: expected X, found Y".
class InputError : public Error {
 public:
  using Error::Error;
};

}  // namespace ecosim
