#pragma once
// A small JSON reader that keeps where each value was written (line and column), which the
// answers file's messages need and the usual JSON libraries do not keep. Used by the lesson layer.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gyropanel::lesson::json {

struct Member;

struct Value {
  enum class Type { Null, Bool, Number, String, Array, Object };
  Type type = Type::Null;
  bool boolean = false;
  double number = 0.0;
  bool is_integer = false;  // written without a fraction or an exponent
  std::string string;
  std::vector<Value> items;     // Array
  std::vector<Member> members;  // Object, in the file's order
  int line = 0, column = 0;

  const Value* member(std::string_view key) const;
};

struct Member {
  std::string key;
  Value value;
};

inline const Value* Value::member(std::string_view key) const {
  for (const Member& m : members)
    if (m.key == key) return &m.value;
  return nullptr;
}

struct ParseError {
  int line = 0, column = 0;
  std::string message;
};

// The document, or the first syntax error. Nesting deeper than 64 levels is an error.
std::optional<Value> parse(std::string_view text, ParseError& error);

}  // namespace gyropanel::lesson::json
