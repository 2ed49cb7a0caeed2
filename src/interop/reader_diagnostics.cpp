// The track readers' errors: one form of message, one count, one cap.
#include "gyropanel/interop/reader_diagnostics.hpp"

#include <utility>

namespace gyropanel::interop {

Diagnostic reader_error(const std::string& file, int line, int column, std::string message) {
  return Diagnostic{file, line, column, Severity::Error, std::move(message)};
}

void ReaderDiagnostics::error(int line, int column, std::string message) {
  diagnostics_.push_back(reader_error(file_, line, column, std::move(message)));
  ++errors_;
}

}  // namespace gyropanel::interop
