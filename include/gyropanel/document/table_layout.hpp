#pragma once
// Private to the TableDocument sources: turning a document into bytes and back, with the
// byte offsets of what was written so validation can put the reader's messages on cells.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "gyropanel/document/table_document.hpp"

namespace gyropanel {

// Where one record landed in the serialized text (byte offsets).
struct RecordSpan {
  std::size_t begin = 0;                  // its first byte (after its leading comment lines)
  std::size_t end = 0;                    // just before its line break
  std::vector<std::size_t> field_starts;  // where the reader says each field starts
};

struct DocumentLayout {
  static TableDocument load(std::string_view text, std::string file_path);
  // spans (optional) gets the header first, then one span per row.
  static std::string write(const TableDocument& doc, std::vector<RecordSpan>* spans);
};

}  // namespace gyropanel
