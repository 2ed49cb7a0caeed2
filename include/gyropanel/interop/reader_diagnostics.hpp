#pragma once
// The one place the track readers put what they find wrong: each error located FILE:LINE:COL
// in the same words, counted, and capped so that a file of garbage (one error a line) stops
// the reader after kMaxReaderErrors.
#include <string>
#include <utility>
#include <vector>

#include "gyropanel/model/diagnostic.hpp"

namespace gyropanel::interop {

// Readers stop after this many errors.
inline constexpr int kMaxReaderErrors = 20;

// An error diagnostic in `file` at line and column (0 when unknown).
Diagnostic reader_error(const std::string& file, int line, int column, std::string message);

class ReaderDiagnostics {
 public:
  explicit ReaderDiagnostics(std::string file) : file_(std::move(file)) {}

  void error(int line, int column, std::string message);
  // One message is enough (the file is not of the format at all): the reader stops now.
  void stop() { errors_ = kMaxReaderErrors; }

  int errors() const { return errors_; }
  bool any() const { return errors_ > 0; }
  bool full() const { return errors_ >= kMaxReaderErrors; }

  // For the XML parser, which adds its own error (not counted: parsing ends with it).
  std::vector<Diagnostic>& list() { return diagnostics_; }
  std::vector<Diagnostic> take() { return std::move(diagnostics_); }

 private:
  std::string file_;
  std::vector<Diagnostic> diagnostics_;
  int errors_ = 0;
};

}  // namespace gyropanel::interop
