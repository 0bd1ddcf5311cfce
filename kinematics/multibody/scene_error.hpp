#pragma once
// Errors in what a user wrote, located in the scene file: the scene layer throws them while
// reading and building, the core while evaluating (a motion that is not finite at some time).

#include <stdexcept>
#include <string>

namespace kinviz {

/// Bad scene input: what() is "file:line:col: message" (line and column 1-based; control
/// characters and bytes that are not UTF-8 of the file name and message written as escapes
/// \xNN, so it is one line of valid UTF-8).
class SceneError : public std::runtime_error {
 public:
  SceneError(std::string file, int line, int column, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string message_;
};

/// A scene that cannot be evaluated at some time: a motion that is not finite there, or a time
/// beyond a documented limit (docs/limits.md). what() is "file:line:col: message" at the
/// scene element concerned; an input error like SceneError.
class EvaluationError : public SceneError {
 public:
  using SceneError::SceneError;
};

/// A number as a message writes it: "not a number" for a NaN of either sign (the C library
/// prints "-nan"), "inf" or "-inf", else as a stream prints it.
std::string numberWord(double x);

}  // namespace kinviz
