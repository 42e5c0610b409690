#pragma once
// One exception type for every user-facing failure (bad file, bad flag, absurd size).
// The CLI turns it into a one-line message and a non-zero exit status.
#include <stdexcept>
#include <string>

namespace tcvol {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace tcvol
