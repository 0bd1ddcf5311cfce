#pragma once
// A small command-line option parser shared by every kinviz command: positional arguments,
// "--name value" / "--name=value" options and flags, unknown options rejected with the usage.

#include <exception>
#include <iostream>
#include <map>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace kinviz {

/// Bad command-line input; the CLI prints it with the command's usage and exits 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Declared options of one command and, after parse(), their values.
class Args {
 public:
  /// usage: the one-line synopsis, e.g. "kinviz eval SCENE --time T [--in FRAME] [--json]".
  explicit Args(std::string usage) : usage_(std::move(usage)) {}

  /// Declares an option taking a value; `repeatable` collects every occurrence (--set).
  Args& option(const std::string& name, const std::string& help, bool repeatable = false);
  /// Declares a flag without a value.
  Args& flag(const std::string& name, const std::string& help);
  /// Declares a flag that may take a number: "--crop", "--crop 20" or "--crop=20" (the next
  /// word is its value when it starts with a digit or a point). get() gives "" without one.
  Args& flagWithNumber(const std::string& name, const std::string& help);

  /// Parses argv-style words (after the command word). Throws UsageError.
  void parse(const std::vector<std::string>& words);

  bool has(const std::string& name) const;
  /// The last value of an option, if given.
  std::optional<std::string> get(const std::string& name) const;
  /// Every value of a repeatable option, in order.
  std::vector<std::string> all(const std::string& name) const;
  /// A value parsed as a plain decimal number (parseDecimal); throws UsageError naming the
  /// option when it is not one.
  std::optional<double> number(const std::string& name) const;
  /// A number within [lo, hi] (within (lo, hi] when lo_open); throws UsageError naming the
  /// option and the range otherwise.
  std::optional<double> number(const std::string& name, double lo, double hi,
                               bool lo_open = false) const;
  /// A value parsed as a whole decimal number; throws UsageError naming the option otherwise.
  std::optional<int> integer(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }
  /// How a declared option is given (a value, repeatable, a flag that may take a number), or
  /// nullopt when `name` is not one of the command's options.
  struct OptionKind {
    bool takes_value = false;
    bool repeatable = false;
    bool optional_number = false;
  };
  std::optional<OptionKind> optionKind(const std::string& name) const;
  /// The declared options' names, in the order they were declared.
  const std::vector<std::string>& optionNames() const { return order_; }
  bool helpRequested() const { return help_; }

  const std::string& usage() const { return usage_; }
  /// The one line a usage error prints: "kinviz: MESSAGE (kinviz figure --help shows the
  /// usage)"; the usage itself only with --help.
  std::string usageErrorLine(const std::string& message) const;
  /// Usage line plus one line per option.
  std::string help() const;

 private:
  struct Spec {
    std::string help;
    bool takes_value;
    bool repeatable;
    bool optional_number = false;
  };
  std::string usage_;
  std::vector<std::string> order_;
  std::map<std::string, Spec> specs_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
  bool help_ = false;
};

/// Runs a command's body and maps its errors to exit statuses: UsageError (one line, naming
/// the command's --help) and SceneError-like input errors (any exception type listed in
/// InputErrors, printed as they are: "file:line:col: ...") give 2, every other std::exception 1.
template <typename... InputErrors, typename Body>
int runCommand(const Args& args, Body&& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::cerr << args.usageErrorLine(e.what()) << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "kinviz: out of memory (see docs/limits.md for the sizes kinviz accepts)\n";
    return 1;
  } catch (const std::exception& e) {
    const bool input = (... || (dynamic_cast<const InputErrors*>(&e) != nullptr));
    std::cerr << (input ? "" : "kinviz: ") << e.what() << "\n";
    return input ? 2 : 1;
  }
}

/// "--name", or "-o" for the output: the option as it is spelled on the command line.
std::string optionSpelling(const std::string& name);

/// Parses a plain decimal number: an optional sign, digits with an optional fraction and an
/// optional exponent ("12", "-0.5", ".5", "1e-3"). Anything else (hexadecimal "0x10", "inf",
/// "nan", spaces, a trailing unit) and values that overflow to infinity give std::nullopt.
std::optional<double> parseDecimal(std::string_view text);

/// Parses "WxH" (e.g. 1920x1080, each 1..8192). Throws UsageError.
std::pair<int, int> parseSize(const std::string& text, const std::string& option);

}  // namespace kinviz
