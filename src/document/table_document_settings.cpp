// TableDocument::settings and set_settings: the `#!` setting lines live in the header's
// leading text (the comment lines above it), so reading and rewriting them touches nothing
// else of the file. A rewrite changes only the lines of the settings that changed: every
// other line, a malformed setting line too, stays byte for byte where the instructor wrote it.
#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <set>
#include <string_view>
#include <vector>

#include "gyropanel/document/table_document.hpp"
#include "gyropanel/model/csv.hpp"

namespace gyropanel {
namespace {

// The text's lines, each with its line break ("" for a last line without one), split as
// csv::parse counts them (LF, CR LF, lone CR), so line n of the parse is lines[n - 1].
std::vector<std::string_view> split_lines_keeping_breaks(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find_first_of("\r\n", at);
    if (end == std::string_view::npos)
      end = text.size();
    else
      end += text.compare(end, 2, "\r\n") == 0 ? 2 : 1;
    lines.push_back(text.substr(at, end - at));
    at = end;
  }
  return lines;
}

std::string_view without_break(std::string_view line) {
  if (!line.empty() && line.back() == '\n') line.remove_suffix(1);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

// What a rewrite does to the lines (numbered from 1); line 0 of `insert_after` is "before the
// first setting line", or the end of the text when there is none.
struct LineEdits {
  std::map<int, std::string> replace;  // the line's new text, without its break
  std::set<int> remove;
  std::map<int, std::string> insert_after;  // whole lines, with their breaks
};

class SettingsRewrite {
 public:
  SettingsRewrite(std::string_view text, std::string_view line_break, const std::string& file_name)
      : lines_(split_lines_keeping_breaks(text)), line_break_(line_break), comments_(csv::parse(text).comments) {
    std::vector<Diagnostic> ignored;  // validate() reports them, at their place in the file
    old_ = read_setting_lines(comments_, 0, file_name, ignored);
    for (const csv::Comment& c : comments_) {
      const std::optional<SettingLineParts> parts = split_setting_line(c.text);
      if (!parts) continue;
      setting_texts_[c.line] = &c.text;
      if (first_setting_line_ == 0) first_setting_line_ = c.line;
      const std::optional<SettingKey> key = parse_setting_key(parts->key);
      if (key) last_line_of_[std::size_t(*key)] = c.line;
    }
  }

  std::string apply(const FlightSettings& settings) {
    for (const SettingKeyInfo& k : setting_key_table()) {
      if (k.kind == SettingKind::Failures)
        rewrite_failures(settings);
      else if (k.kind == SettingKind::Wind)
        rewrite_wind(settings);
      else
        rewrite_key(k, settings);
    }
    return assemble();
  }

 private:
  void rewrite_key(const SettingKeyInfo& k, const FlightSettings& settings) {
    const std::vector<std::string> was = setting_values(old_.settings, k.key);
    const std::vector<std::string> now = setting_values(settings, k.key);
    if (was == now) return;
    const int line = old_.line_of[std::size_t(k.key)];
    if (line == 0) {
      for (const std::string& v : now) insert(anchor_for(k.key), k, v);
    } else if (now.empty()) {
      edits_.remove.insert(line);
    } else {
      replace_value(line, now.front());
    }
  }

  // The failures still set keep their lines; the ones gone lose theirs; new ones follow the last.
  void rewrite_failures(const FlightSettings& settings) {
    const std::vector<Failure>& was = old_.settings.environment.failures;
    const std::vector<Failure>& now = settings.environment.failures;
    if (was == now) return;
    std::vector<bool> kept(was.size(), false);
    std::vector<Failure> added;
    for (const Failure& f : now) {
      std::size_t i = 0;
      while (i < was.size() && (kept[i] || !(was[i] == f))) ++i;
      if (i < was.size())
        kept[i] = true;
      else
        added.push_back(f);
    }
    for (std::size_t i = 0; i < was.size(); ++i)
      if (!kept[i]) edits_.remove.insert(old_.failure_lines[i]);
    const SettingKeyInfo& k = setting_key_info(SettingKey::Fail);
    const int anchor = old_.failure_lines.empty() ? anchor_for(SettingKey::Fail) : old_.failure_lines.back();
    for (const Failure& f : added) {
      FlightSettings one;
      one.environment.failures = {f};
      insert(anchor, k, setting_values(one, SettingKey::Fail).front());
    }
  }

  // The wind layers still set keep their lines; the ones gone lose theirs; new ones follow the last.
  void rewrite_wind(const FlightSettings& settings) {
    const std::vector<std::string> was = setting_values(old_.settings, SettingKey::Wind);
    const std::vector<std::string> now = setting_values(settings, SettingKey::Wind);
    if (was == now) return;
    std::vector<bool> kept(was.size(), false);
    for (const std::string& v : now) {
      const auto it = std::find(was.begin(), was.end(), v);
      if (it != was.end() && !kept[std::size_t(it - was.begin())]) {
        kept[std::size_t(it - was.begin())] = true;
        continue;
      }
      const int anchor = old_.wind_lines.empty() ? anchor_for(SettingKey::Wind) : old_.wind_lines.back();
      insert(anchor, setting_key_info(SettingKey::Wind), v);
    }
    for (std::size_t i = 0; i < was.size() && i < old_.wind_lines.size(); ++i)
      if (!kept[i]) edits_.remove.insert(old_.wind_lines[i]);
  }

  // A new setting goes after a line of its key that does not read (so that the new line is
  // not "set twice"), else after the line of the nearest key before it (in the table's order)
  // that the file has, else before the first setting line.
  int anchor_for(SettingKey key) const {
    if (last_line_of_[std::size_t(key)] != 0) return last_line_of_[std::size_t(key)];
    for (int j = int(key) - 1; j >= 0; --j) {
      if (SettingKey(j) == SettingKey::Fail && !old_.failure_lines.empty()) return old_.failure_lines.back();
      if (old_.line_of[std::size_t(j)] != 0) return old_.line_of[std::size_t(j)];
    }
    return 0;
  }

  void insert(int anchor, const SettingKeyInfo& k, const std::string& value) {
    edits_.insert_after[anchor] += "#! " + std::string(k.name) + " = " + value + std::string(line_break_);
  }

  // Only the value's characters change: the spacing, the quotes and the padding stay.
  void replace_value(int line, const std::string& value) {
    const auto it = setting_texts_.find(line);
    if (it == setting_texts_.end() || line < 1 || std::size_t(line) > lines_.size()) return;
    const std::optional<SettingLineParts> parts = split_setting_line(*it->second);
    if (!parts) return;
    const std::string_view written = without_break(lines_[std::size_t(line - 1)]);
    const std::size_t skipped = written.size() - it->second->size();  // a byte-order mark on line 1
    std::string text(written.substr(0, skipped + parts->value_begin));
    text += setting_value_as_written(*parts, value);
    text += written.substr(skipped + parts->value_end);
    edits_.replace[line] = std::move(text);
  }

  std::string assemble() const {
    std::string out;
    const auto inserted = [&](int anchor) {
      const auto it = edits_.insert_after.find(anchor);
      return it == edits_.insert_after.end() ? std::string() : it->second;
    };
    for (std::size_t i = 0; i < lines_.size(); ++i) {
      const int line = int(i) + 1;
      if (line == first_setting_line_) out += inserted(0);
      if (edits_.remove.count(line)) continue;
      const auto replaced = edits_.replace.find(line);
      if (replaced == edits_.replace.end())
        out += lines_[i];
      else
        out += replaced->second + std::string(lines_[i].substr(without_break(lines_[i]).size()));
      const std::string after = inserted(line);
      if (!after.empty() && without_break(lines_[i]).size() == lines_[i].size()) out += line_break_;
      out += after;
    }
    if (first_setting_line_ == 0 && !inserted(0).empty()) {
      if (!out.empty() && out.back() != '\n' && out.back() != '\r') out += line_break_;  // a last line without a break
      out += inserted(0);
    }
    return out;
  }

  std::vector<std::string_view> lines_;
  std::string_view line_break_;
  std::vector<csv::Comment> comments_;
  SettingsRead old_;
  std::map<int, const std::string*> setting_texts_;  // the setting lines as the parse read them
  int first_setting_line_ = 0;
  std::array<int, kSettingKeyCount> last_line_of_{};  // the last line of each key, read or not
  LineEdits edits_;
};

}  // namespace

FlightSettings TableDocument::settings() const {
  const std::string& text = has_header_ ? header_.leading : trailer_;
  std::vector<Diagnostic> ignored;  // validate() reports them, at their place in the file
  return read_settings(csv::parse(text).comments, 0, display_name(), ignored);
}

Change TableDocument::set_settings(const FlightSettings& settings) {
  if (settings == this->settings()) return {};  // the lines stay as they were written
  const std::size_t where = has_header_ ? kHeaderRow : kTrailer;
  const std::string_view line_break = crlf_ ? "\r\n" : "\n";
  const std::string& old_text = *leading_at(where);
  std::string text = SettingsRewrite(old_text, line_break, display_name()).apply(settings);
  if (text == old_text) return {};
  Change undo;
  undo.label = "Change flight settings";
  undo.steps.push_back(apply_step(table_edit::SetLeading{where, std::move(text)}));
  return undo;
}

}  // namespace gyropanel
