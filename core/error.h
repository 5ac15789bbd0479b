#pragma once
// Typed errors for unreadable input. Every reader reports where it stopped and why, so the
// command line can print `FILE:LINE: reason` and exit with status 2.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace circumspect {

class InputError : public std::runtime_error {
 public:
  // line is 1-based; 0 means "the file as a whole" (it cannot be opened, it is empty, ...).
  InputError(std::string file, std::size_t line, std::string reason);

  const std::string& file() const noexcept { return file_; }
  std::size_t line() const noexcept { return line_; }
  const std::string& reason() const noexcept { return reason_; }

 private:
  std::string file_;
  std::size_t line_;
  std::string reason_;
};

}  // namespace circumspect
