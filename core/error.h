// One error type for the whole program: its message is the single line the user sees
// after "watercast: error: ". exit_code follows docs/interfaces: 2 usage, 1 anything else.
#pragma once
#include <stdexcept>
#include <string>

namespace wc {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& msg, int exit_code = 1)
      : std::runtime_error(msg), exit_code_(exit_code) {}
  int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

// A bad flag or argument value: exit status 2.
class UsageError : public Error {
 public:
  explicit UsageError(const std::string& msg) : Error(msg, 2) {}
};

}  // namespace wc
