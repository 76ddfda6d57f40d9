// softgfx's one error type.  Every failure the library reports is an Error whose message is
// ready for the CLI to print after "softgfx: error: " (one about an options field names the field,
// which the CLI renames to its flag); its kind picks the exit status the contract assigns (2 for
// bad input, 1 for I/O failures).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace softgfx {

enum class ErrorKind {
  BadInput,  // malformed argument, file or value: exit status 2
  Io,        // a file that cannot be read or written: exit status 1
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message, ErrorKind kind = ErrorKind::BadInput)
      : std::runtime_error(message), kind_(kind) {}
  // An error about one field of an options struct or one named value (e.g. "max_depth"): the
  // message is "<field>: <detail>", and a front end that calls the field by another name (the
  // CLI's "--max-depth") rewrites it as renamed(flag).
  Error(std::string field, std::string detail, ErrorKind kind)
      : std::runtime_error(field + ": " + detail), kind_(kind), field_(std::move(field)), detail_(std::move(detail)) {}
  // An error about one value of a field ("visibility painter: depth_test needs the z-buffer"):
  // "<field> <value>: <detail>"; renamed(flag) keeps the value.
  Error(std::string field, std::string value, std::string detail, ErrorKind kind)
      : std::runtime_error(field + " " + value + ": " + detail),
        kind_(kind),
        field_(std::move(field)),
        value_(std::move(value)),
        detail_(std::move(detail)) {}

  ErrorKind kind() const noexcept { return kind_; }
  int exit_status() const noexcept { return kind_ == ErrorKind::Io ? 1 : 2; }
  // The field the error is about ("" when it is about no single field) and the message after it.
  const std::string& field() const noexcept { return field_; }
  // The field's value the error is about ("" when it names none).
  const std::string& value() const noexcept { return value_; }
  const std::string& detail() const noexcept { return detail_; }
  // The same error about the field under the name `name`: "<name>: <detail>" (or
  // "<name> <value>: <detail>").
  Error renamed(const std::string& name) const { return renamed(name, detail_); }
  // The same, with the detail worded anew (a front end's names for other fields it mentions).
  Error renamed(const std::string& name, const std::string& detail) const {
    if (field_.empty()) return *this;
    return value_.empty() ? Error(name, detail, kind_) : Error(name, value_, detail, kind_);
  }

 private:
  ErrorKind kind_;
  std::string field_, value_, detail_;
};

// Shorthand for the common case of rejecting bad input.
[[noreturn]] inline void fail(const std::string& message) { throw Error(message); }
[[noreturn]] inline void fail_io(const std::string& message) { throw Error(message, ErrorKind::Io); }
// Bad input in one field: "<field>: <detail>", renamable by a front end (Error::renamed).
[[noreturn]] inline void fail_field(const std::string& field, const std::string& detail) {
  throw Error(field, detail, ErrorKind::BadInput);
}
// Bad input in one value of a field: "<field> <value>: <detail>".
[[noreturn]] inline void fail_field_value(const std::string& field, const std::string& value, const std::string& detail) {
  throw Error(field, value, detail, ErrorKind::BadInput);
}

}  // namespace softgfx
