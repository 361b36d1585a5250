#pragma once
// Error types and the documented exit codes of the tool.
#include <stdexcept>
#include <string>

namespace tdem {

/// Exit codes of `tdem` (documented in docs/INPUT.md).
enum ExitCode : int {
  kExitOk = 0,
  kExitFailure = 1,      ///< a validation case failed, or an unexpected internal error
  kExitInputError = 2,   ///< the user's input (scenario, file, option) is wrong
  kExitNumerical = 3,    ///< the run stopped on numerical trouble (NaN, runaway overlap, ...)
  kExitOutputError = 4,  ///< an output or checkpoint could not be written (disk full, ...)
  kExitInterrupted = 130 ///< stopped by SIGINT/SIGTERM after writing its outputs
};

/// A user's mistake: carries the place (file:line), the key and what was expected.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string key, const std::string& message)
      : std::runtime_error(format(file, line, key, message)),
        m_file(std::move(file)),
        m_line(line),
        m_key(std::move(key)) {}
  const std::string& file() const { return m_file; }
  int line() const { return m_line; }
  const std::string& key() const { return m_key; }

 private:
  static std::string format(const std::string& file, int line, const std::string& key,
                            const std::string& message) {
    std::string s;
    s.reserve(file.size() + key.size() + message.size() + 24);
    s.append(file.empty() ? "<input>" : file.c_str());
    if (line > 0) s.append(":").append(std::to_string(line));
    s.append(": ");
    if (!key.empty()) s.append("'").append(key).append("': ");
    s.append(message);
    return s;
  }
  std::string m_file;
  int m_line;
  std::string m_key;
};

/// An output file or checkpoint could not be written (disk full, no permission). The run
/// stops; files written earlier, the last good checkpoint among them, are kept.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Numerical trouble detected during a run (NaN, runaway overlap, unstable step).
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tdem
