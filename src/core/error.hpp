#pragma once
// Errors: InputError names the offending case-file key, its value and the rule it breaks,
// so that a bad case stops before the first step with a message a user can act on.
#include <stdexcept>
#include <string>

namespace ibdem {

/// Any failure of ibdem that is not a bug in the input (I/O, numerical breakdown).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A run that this machine cannot hold: the estimated memory exceeds the available memory.
class ResourceError : public Error {
 public:
  using Error::Error;
};

/// An output folder that another living run holds (its lock file is locked).
class BusyError : public Error {
 public:
  using Error::Error;
};

/// A case-file (or command-line) value that is missing, mistyped or impossible.
class InputError : public Error {
 public:
  InputError(std::string key, std::string value, std::string reason)
      : Error(key + " = " + value + ": " + reason),
        key_(std::move(key)),
        value_(std::move(value)),
        reason_(std::move(reason)) {}
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string key_, value_, reason_;
};

}  // namespace ibdem
