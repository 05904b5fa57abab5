#pragma once
// Typed errors for bad user input, and the process exit codes `main` maps them to.
// Programmer errors assert; anything a user can cause throws one of these.

#include <stdexcept>
#include <string>

namespace attache {

/// Process exit codes, documented in README.md ("Exit codes"). Bands:
/// 0 success, 1–9 expected planning outcomes, 64–79 bad input, 70 internal.
enum class ExitCode : int {
  Success = 0,
  NoSolution = 1,     ///< proven unsolvable / no path / no IK solution
  TimedOut = 2,       ///< time limit reached before an answer
  ResourceLimit = 3,  ///< memory or node limit reached
  Cancelled = 4,      ///< cancelled by the user
  Invalid = 5,        ///< a plan was produced but failed validation
  Usage = 64,         ///< bad command-line flags
  DataError = 65,     ///< malformed or semantically wrong input file
  NoInput = 66,       ///< input file missing or unreadable
  ModuleError = 67,   ///< module library or symbol missing, wrong arity
  Internal = 70,      ///< a bug: please report
  CantCreate = 73,    ///< output path not writable
};

/// Where in a user's file something went wrong. line/column are 1-based; 0 = unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  /// "file:line:column" (omits unknown parts).
  std::string str() const;
};

/// Base of every error a user can cause. what() is the full human-readable message.
class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

/// Bad command-line usage.
class UsageError : public Error {
 public:
  explicit UsageError(const std::string& message) : Error(ExitCode::Usage, message) {}
};

/// A file that cannot be opened or read.
class FileNotFoundError : public Error {
 public:
  FileNotFoundError(const std::string& path, const std::string& why)
      : Error(ExitCode::NoInput, path + ": cannot read file: " + why), path_(path) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Malformed or semantically wrong content, with its location. Message: "file:line:col: error: msg".
class ParseError : public Error {
 public:
  ParseError(SourceLocation where, const std::string& message)
      : Error(ExitCode::DataError, where.str() + ": error: " + message),
        where_(std::move(where)),
        message_(message) {}
  const SourceLocation& where() const { return where_; }
  /// The message without the location prefix.
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

/// A module library that cannot be loaded or used.
class ModuleLoadError : public Error {
 public:
  explicit ModuleLoadError(const std::string& message) : Error(ExitCode::ModuleError, message) {}
};

/// An output file that cannot be written.
class OutputError : public Error {
 public:
  OutputError(const std::string& path, const std::string& why)
      : Error(ExitCode::CantCreate, path + ": cannot write: " + why) {}
};

}  // namespace attache
