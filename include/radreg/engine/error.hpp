// The one exception hierarchy of radreg: bad input throws; numerical outcomes are status values.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace radreg {

/// Base of every exception radreg throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Input that cannot be used: a scenario field, an option, a report. The message names the
/// field and the offending value; `field()` gives the field path alone for programmatic use.
class InputError : public Error {
 public:
  struct Verbatim {};
  /// what() is "<field>: <message>".
  InputError(std::string field, const std::string& message)
      : Error(field.empty() ? message : field + ": " + message), field_(std::move(field)) {}
  /// what() is `message` as given (it already names the field, e.g. with a file and line).
  InputError(std::string field, const std::string& message, Verbatim)
      : Error(message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/// An output that could not be written (a full disk, a lost permission): the tool exits 3 and
/// leaves no partial file.
class OutputError : public Error {
 public:
  using Error::Error;
};

}  // namespace radreg
