// The library's small exception tree. The CLI maps these to messages and exit codes:
// InputError -> 1 (bad file, bad mesh), UsageError -> 2 (bad options). Normal outcomes
// (no net found, timeout) are statuses in result structs, never exceptions.
#pragma once

#include <stdexcept>
#include <string>

namespace foldkit {

// Something is wrong with what the user gave us (file, mesh, net). `where` names the file.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& where, const std::string& what)
      : std::runtime_error(where.empty() ? what : where + ": " + what) {}
};

// Options that contradict each other or are out of range.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writing an output failed (unwritable path, full disk). Earlier outputs stay intact.
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& where, const std::string& what) : std::runtime_error(where + ": " + what) {}
};

}  // namespace foldkit
