// The lesson file reader: TOML through toml++, each key checked against its table's list.
#include "gyropanel/lesson/lesson_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include <toml++/toml.h>

#include "gyropanel/model/edit_distance.hpp"
#include "gyropanel/model/flight_settings.hpp"
#include "gyropanel/model/number_text.hpp"
#include "gyropanel/model/toml_guard.hpp"

namespace gyropanel::lesson {
namespace {

using Keys = std::vector<std::string>;
const Keys kTopKeys = {"title", "summary", "flight", "instruments", "settings", "cover", "fail", "question"};
const Keys kCoverKeys = {"instruments", "from", "to"};
const Keys kFailKeys = {"system", "at"};
const Keys kQuestionKeys = {"at",  "kind",    "instrument", "reading", "when",    "tolerance",
                            "ask", "explain", "points",     "id",      "choices", "answer"};
const Keys kKinds = {"reading", "predict", "failed", "attitude", "choice"};

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) {
    if (!out.empty()) out += ", ";
    out += w;
  }
  return out;
}

// "; did you mean X?" for a near miss, else " (expected one of: ...)".
std::string suggestion(std::string_view given, const std::vector<std::string>& allowed) {
  std::string best;
  std::size_t best_distance = std::string_view::npos;
  for (const std::string& a : allowed) {
    const std::size_t d = edit_distance(given, a, LetterCase::Ignored);
    if (d < best_distance) {
      best_distance = d;
      best = a;
    }
  }
  if (!best.empty() && best_distance <= std::max<std::size_t>(2, best.size() / 3))
    return "; did you mean " + best + "?";
  return " (expected one of: " + joined(allowed) + ")";
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  std::vector<Diagnostic>& diagnostics() { return diagnostics_; }
  const std::string& file() const { return file_; }

  void error_at(const toml::source_region& where, std::string message) {
    diagnostics_.push_back(
        {file_, int(where.begin.line), int(where.begin.column), Severity::Error, std::move(message)});
  }
  void error_at(const toml::node& where, std::string message) { error_at(where.source(), std::move(message)); }
  void error_in_file(std::string message) {
    diagnostics_.push_back({file_, 0, 0, Severity::Error, std::move(message)});
  }

  void check_keys(const toml::table& t, const Keys& allowed, std::string_view table_name) {
    const std::vector<std::string>& names = allowed;
    for (auto&& [key, node] : t) {
      if (std::find(allowed.begin(), allowed.end(), key.str()) != allowed.end()) continue;
      error_at(key.source(), "unknown key " + std::string(key.str()) +
                                 (table_name.empty() ? "" : " in " + std::string(table_name)) +
                                 suggestion(key.str(), names));
    }
  }

  std::optional<std::string> string_at(const toml::table& t, std::string_view key, bool required,
                                       std::string_view where) {
    const toml::node* n = t.get(key);
    if (!n) {
      if (required) {
        if (where.empty())
          error_in_file("missing " + std::string(key));
        else
          error_at(t, "missing " + std::string(key) + " in " + std::string(where));
      }
      return std::nullopt;
    }
    if (const auto* s = n->as_string()) return s->get();
    error_at(*n, std::string(key) + " must be a string");
    return std::nullopt;
  }

  std::optional<double> number_at(const toml::table& t, std::string_view key) {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    if (const auto v = n->value<double>(); v && std::isfinite(*v) && (n->is_integer() || n->is_floating_point()))
      return *v;
    error_at(*n, std::string(key) + " must be a finite number");
    return std::nullopt;
  }

  // A time of the flight: seconds as a number, or "m:ss" / "h:mm:ss" / seconds as a string.
  std::optional<double> time_at(const toml::table& t, std::string_view key) {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    std::optional<double> s;
    if (n->is_integer() || n->is_floating_point())
      s = n->value<double>();
    else if (const auto* text = n->as_string())
      s = parse_flight_time(text->get());
    if (s && std::isfinite(*s) && *s >= 0.0) return s;
    error_at(*n, std::string(key) + " must be a flight time: seconds (330) or \"m:ss\" (\"5:30\"), not negative");
    return std::nullopt;
  }

 private:
  std::string file_;
  std::vector<Diagnostic> diagnostics_;
};

std::optional<LessonInstrument> read_instrument(Reader& r, const toml::node& node, std::string_view part_text,
                                                const toml::node* part_node) {
  const auto* name = node.as_string();
  if (!name) {
    r.error_at(node, "instrument must be a string");
    return std::nullopt;
  }
  const std::optional<Dial> dial = parse_dial(name->get());
  if (!dial) {
    r.error_at(node, "unknown instrument \"" + name->get() + "\"" + suggestion(name->get(), dial_names()));
    return std::nullopt;
  }
  const std::optional<LessonInstrument> instrument = instrument_with_part(*dial, part_text);
  if (!instrument) {
    const std::vector<std::string> parts = part_names(*dial);
    const std::string msg = parts.empty() ? std::string(dial_name(*dial)) + " has one reading: give no reading key"
                                          : "unknown reading \"" + std::string(part_text) + "\" of " +
                                                dial_name(*dial) + suggestion(part_text, parts);
    r.error_at(part_node ? *part_node : node, msg);
  }
  return instrument;
}

void read_settings_table(Reader& r, const toml::table& t, Lesson& lesson) {
  // Each key = value read as the table's own "#! key = value" line would be, at its line.
  std::vector<csv::Comment> lines;
  for (auto&& [key, node] : t) {
    std::string value;
    if (const auto* s = node.as_string())
      value = s->get();
    else if (const auto v = node.value<double>(); v && (node.is_integer() || node.is_floating_point()))
      value = number_text(*v);
    else {
      r.error_at(node, "setting " + std::string(key.str()) + " must be a number or a string");
      continue;
    }
    if (!parse_setting_key(key.str()) || key.str() == "track" || key.str() == "aircraft") {
      std::vector<std::string> names;
      for (int k = 0; k < kSettingKeyCount; ++k)
        if (SettingKey(k) != SettingKey::Track && SettingKey(k) != SettingKey::Aircraft)
          names.emplace_back(setting_key_name(SettingKey(k)));
      r.error_at(key.source(), "unknown setting " + std::string(key.str()) + suggestion(key.str(), names));
      continue;
    }
    lines.push_back({int(key.source().begin.line), "#! " + std::string(key.str()) + " = " + value});
  }
  std::vector<Diagnostic> problems;
  const FlightSettings s = read_settings(lines, 0, r.file(), problems);
  for (Diagnostic& d : problems) {
    d.column = 0;  // the column was the synthetic line's; the line is the lesson's
    r.diagnostics().push_back(std::move(d));
  }
  SettingsOverride& o = lesson.settings;
  for (auto&& [key, node] : t) {
    const std::optional<SettingKey> k = parse_setting_key(key.str());
    if (!k) continue;
    const FlightEnvironment& e = s.environment;
    switch (*k) {
      case SettingKey::OriginLat: o.origin_lat_deg = e.origin_lat_deg; break;
      case SettingKey::OriginLon: o.origin_lon_deg = e.origin_lon_deg; break;
      case SettingKey::FieldElevation: o.field_elevation_m = e.field_elevation_m; break;
      case SettingKey::StartTime: o.start_time_unix_ms = s.start_time_unix_ms; break;
      case SettingKey::Qnh: o.qnh_hpa = e.qnh_hpa; break;
      case SettingKey::IsaDev: o.isa_dev_c = e.isa_dev_c; break;
      case SettingKey::Kollsman: o.kollsman_hpa = e.kollsman_hpa; break;
      case SettingKey::Variation: o.variation_deg = e.variation_deg; break;
      case SettingKey::Dip: o.dip_deg = e.dip_deg; break;
      case SettingKey::Fail: o.failures = e.failures; break;
      case SettingKey::Wind: o.wind = e.wind; break;
      case SettingKey::Turbulence: o.turbulence = e.turbulence; break;
      case SettingKey::TurbulenceSeed: o.turbulence_seed = e.turbulence_seed; break;
      case SettingKey::Track:
      case SettingKey::Aircraft: break;
    }
  }
}

void read_covers(Reader& r, const toml::array& covers, Lesson& lesson) {
  for (const toml::node& node : covers) {
    const toml::table* t = node.as_table();
    if (!t) {
      r.error_at(node, "cover must be a table: [[cover]]");
      continue;
    }
    r.check_keys(*t, kCoverKeys, "[[cover]]");
    Cover c;
    c.place = {int(t->source().begin.line), int(t->source().begin.column)};
    const toml::array* names = (*t)["instruments"].as_array();
    if (!names || names->empty()) r.error_at(*t, "a [[cover]] needs instruments = [\"attitude\", ...]");
    if (names)
      for (const toml::node& n : *names)
        if (const auto i = read_instrument(r, n, "", nullptr)) c.instruments.push_back(*i);
    c.from_s = r.time_at(*t, "from").value_or(0.0);
    c.to_s = r.time_at(*t, "to");
    if (c.to_s && *c.to_s <= c.from_s) r.error_at(*(*t)["to"].node(), "to must be after from");
    lesson.covers.push_back(std::move(c));
  }
}

void read_failures(Reader& r, const toml::array& fails, Lesson& lesson) {
  std::vector<Failure> failures = lesson.settings.failures.value_or(std::vector<Failure>{});
  for (const toml::node& node : fails) {
    const toml::table* t = node.as_table();
    if (!t) {
      r.error_at(node, "fail must be a table: [[fail]]");
      continue;
    }
    r.check_keys(*t, kFailKeys, "[[fail]]");
    const std::optional<std::string> system = r.string_at(*t, "system", true, "[[fail]]");
    const std::optional<double> at = r.time_at(*t, "at");
    if (!system) continue;
    const std::optional<FailureKind> kind = parse_failure_name(*system);
    if (!kind) {
      r.error_at(*(*t)["system"].node(), "unknown system \"" + *system + "\"" +
                                             suggestion(*system, {"vacuum", "pitot", "static", "electrical"}));
      continue;
    }
    failures.push_back({*kind, at.value_or(0.0)});
  }
  if (!failures.empty()) lesson.settings.failures = std::move(failures);
}

void read_choice(Reader& r, const toml::table& t, Question& q) {
  const toml::array* choices = t["choices"].as_array();
  if (!choices || choices->size() < 2) {
    r.error_at(t, "a choice question needs choices = [\"...\", \"...\"] (two or more)");
    return;
  }
  for (const toml::node& c : *choices) {
    if (const auto* s = c.as_string())
      q.choices.push_back(s->get());
    else
      r.error_at(c, "each choice must be a string");
  }
  const toml::node* answer = t.get("answer");
  const std::optional<std::int64_t> n = answer ? answer->value<std::int64_t>() : std::nullopt;
  if (!answer || !answer->is_integer()) {
    r.error_at(answer ? *answer : static_cast<const toml::node&>(t),
               "a choice question needs answer = N, the right choice (1-based)");
  } else if (*n < 1 || *n > std::int64_t(choices->size())) {
    r.error_at(*answer, "answer = " + std::to_string(*n) + " is out of range: there are " +
                            std::to_string(choices->size()) + " choices");
  } else {
    q.answer_choice = int(*n);
  }
}

// The keys a kind takes beyond at, kind, ask, explain, points and id.
bool key_fits_kind(std::string_view key, QuestionKind kind) {
  const bool dial_key = key == "instrument" || key == "reading" || key == "tolerance";
  if (dial_key) return kind == QuestionKind::Reading || kind == QuestionKind::Predict;
  if (key == "when") return kind == QuestionKind::Predict;
  if (key == "choices" || key == "answer") return kind == QuestionKind::Choice;
  return true;
}

void read_question_dial(Reader& r, const toml::table& t, Question& q) {
  const toml::node* instrument = t.get("instrument");
  const toml::node* part = t.get("reading");
  const std::string part_text = part && part->as_string() ? part->as_string()->get() : "";
  if (part && !part->as_string()) r.error_at(*part, "reading must be a string");
  if (!instrument) {
    r.error_at(t, std::string("a ") + question_kind_name(q.kind) + " question needs instrument = \"...\"");
  } else if (const auto i = read_instrument(r, *instrument, part_text, part)) {
    if (is_readable(*i))
      q.instrument = i;
    else
      r.error_at(*instrument, std::string(dial_name(i->dial)) + " has no reading to ask for; it can only be covered");
  }
  q.tolerance = r.number_at(t, "tolerance");
  if (q.tolerance && *q.tolerance < 0.0) r.error_at(*t.get("tolerance"), "tolerance must not be negative");
}

void read_question(Reader& r, const toml::table& t, std::size_t number, Lesson& lesson) {
  Question q;
  q.place = {int(t.source().begin.line), int(t.source().begin.column)};
  q.id = std::to_string(number);
  const std::optional<std::string> kind = r.string_at(t, "kind", true, "[[question]]");
  const auto k = kind ? std::find(kKinds.begin(), kKinds.end(), *kind) : kKinds.end();
  if (kind && k == kKinds.end())
    r.error_at(*t.get("kind"), "unknown kind \"" + *kind + "\"" + suggestion(*kind, kKinds));
  if (k == kKinds.end()) return;
  q.kind = QuestionKind(k - kKinds.begin());
  r.check_keys(t, kQuestionKeys, "[[question]]");
  for (auto&& [key, node] : t)
    if (!key_fits_kind(key.str(), q.kind) &&
        std::find(kQuestionKeys.begin(), kQuestionKeys.end(), key.str()) != kQuestionKeys.end())
      r.error_at(key.source(), std::string(key.str()) + " does not belong to a " + *kind + " question");
  const std::optional<double> at = r.time_at(t, "at");
  if (!at && !t.get("at")) r.error_at(t, "a question needs at = \"m:ss\", when the replay pauses for it");
  q.at_s = at.value_or(0.0);
  if (q.kind == QuestionKind::Reading || q.kind == QuestionKind::Predict) read_question_dial(r, t, q);
  if (q.kind == QuestionKind::Predict) {
    q.when_s = r.time_at(t, "when");
    if (!t.get("when"))
      r.error_at(t, "a predict question needs when = \"m:ss\", the moment it asks about");
    else if (q.when_s && at && *q.when_s <= *at)
      r.error_at(*t.get("when"), "when must be after at");
  }
  if (q.kind == QuestionKind::Choice) read_choice(r, t, q);
  if (const auto id = r.string_at(t, "id", false, "")) q.id = *id;
  q.ask = r.string_at(t, "ask", false, "").value_or("");
  q.explain = r.string_at(t, "explain", false, "").value_or("");
  if (const auto points = r.number_at(t, "points")) {
    if (*points <= 0.0) r.error_at(*t.get("points"), "points must be more than 0");
    q.points = *points;
  }
  for (const Question& other : lesson.questions)
    if (other.id == q.id)
      r.error_at(
          t.get("id") ? *t.get("id") : static_cast<const toml::node&>(t),
          "question id \"" + q.id + "\" is already used by the question at line " + std::to_string(other.place.line));
  lesson.questions.push_back(std::move(q));
}

void read_top(Reader& r, const toml::table& root, Lesson& lesson) {
  r.check_keys(root, kTopKeys, "");
  lesson.title = r.string_at(root, "title", true, "").value_or("");
  lesson.summary = r.string_at(root, "summary", false, "").value_or("");
  lesson.flight_file = r.string_at(root, "flight", true, "").value_or("");
  if (const toml::node* f = root.get("flight"))
    lesson.flight_place = {int(f->source().begin.line), int(f->source().begin.column)};
  if (const auto mode = r.string_at(root, "instruments", false, "")) {
    if (const auto m = parse_instrument_mode(*mode))
      lesson.mode = *m;
    else
      r.error_at(*root.get("instruments"), "instruments must be \"real\" or \"ideal\"");
  }
  if (const toml::node* s = root.get("settings")) {
    if (const toml::table* t = s->as_table())
      read_settings_table(r, *t, lesson);
    else
      r.error_at(*s, "settings must be a table: [settings]");
  }
  const auto array_of_tables = [&](std::string_view key) -> const toml::array* {
    const toml::node* n = root.get(key);
    if (!n) return nullptr;
    if (const toml::array* a = n->as_array()) return a;
    r.error_at(*n, std::string(key) + " must be written [[" + std::string(key) + "]]");
    return nullptr;
  };
  if (const toml::array* a = array_of_tables("cover")) read_covers(r, *a, lesson);
  if (const toml::array* a = array_of_tables("fail")) read_failures(r, *a, lesson);
  if (const toml::array* a = array_of_tables("question")) {
    std::size_t number = 0;
    for (const toml::node& n : *a) {
      ++number;
      if (const toml::table* t = n.as_table())
        read_question(r, *t, number, lesson);
      else
        r.error_at(n, "question must be a table: [[question]]");
    }
  }
}

}  // namespace

const char* question_kind_name(QuestionKind kind) { return kKinds[std::size_t(kind)].c_str(); }

std::string question_text(const Question& q) {
  if (!q.ask.empty()) return q.ask;
  switch (q.kind) {
    case QuestionKind::Reading: return "What does " + instrument_phrase(*q.instrument) + " read?";
    case QuestionKind::Predict: return "What will " + instrument_phrase(*q.instrument) + " read then?";
    case QuestionKind::Failed: return "Which system has failed?";
    case QuestionKind::Attitude: return "What is the aircraft really doing?";
    case QuestionKind::Choice: return "Choose one.";
  }
  return "";
}

std::optional<double> parse_flight_time(std::string_view text) {
  double total = 0.0;
  int fields = 0;
  while (true) {
    const std::size_t colon = text.find(':');
    const std::string_view part = text.substr(0, colon);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size() || !(v >= 0.0)) return std::nullopt;
    if (fields > 0 && !(v < 60.0)) return std::nullopt;  // minutes and seconds after a colon
    if (colon != std::string_view::npos && part.find('.') != std::string_view::npos) return std::nullopt;
    total = total * 60.0 + v;
    ++fields;
    if (colon == std::string_view::npos) break;
    if (fields == 3) return std::nullopt;
    text.remove_prefix(colon + 1);
  }
  return total;
}

std::string flight_time_text(double t_s) {
  const long long tenths = std::llround(t_s * 10.0);
  char buf[48];
  if (tenths % 10 == 0)
    std::snprintf(buf, sizeof buf, "%lld:%02lld", tenths / 600, (tenths / 10) % 60);
  else
    std::snprintf(buf, sizeof buf, "%lld:%02lld.%lld", tenths / 600, (tenths / 10) % 60, tenths % 10);
  return buf;
}

LessonReadResult read_lesson_text(std::string_view text, const std::string& file_name) {
  LessonReadResult result;
  Reader r(file_name);
  Lesson lesson;
  lesson.file = file_name;
  if (std::optional<Diagnostic> d = find_non_ascii_outside_toml_strings(text, file_name)) {
    result.diagnostics.push_back(std::move(*d));  // never handed to toml++ (toml_guard.hpp)
    return result;
  }
  try {
#if TOML_EXCEPTIONS
    const toml::table root = toml::parse(text, file_name);
    read_top(r, root, lesson);
  } catch (const toml::parse_error& e) {
    r.error_at(e.source(), "TOML syntax error: " + std::string(e.description()));
#else
    toml::parse_result parsed = toml::parse(text, file_name);
    if (!parsed)
      r.error_at(parsed.error().source(), "TOML syntax error: " + std::string(parsed.error().description()));
    else
      read_top(r, parsed.table(), lesson);
#endif
  } catch (const std::exception& e) {  // e.g. bad_alloc: still a diagnostic, never a throw
    r.error_in_file(std::string("cannot read the lesson: ") + e.what());
  }
  result.diagnostics = std::move(r.diagnostics());
  std::stable_sort(result.diagnostics.begin(), result.diagnostics.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.line < b.line; });
  if (!has_errors(result.diagnostics)) {
    const std::filesystem::path folder = std::filesystem::path(file_name).parent_path();
    lesson.flight_path = (folder / lesson.flight_file).lexically_normal().string();
    result.lesson = std::move(lesson);
  }
  return result;
}

LessonReadResult read_lesson_file(const std::string& path) {
  LessonReadResult result;
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxLessonFileBytes) {
    result.diagnostics.push_back(
        {path, 0, 0, Severity::Error,
         ec ? "cannot read the lesson: " + ec.message()
            : "the lesson is larger than " + std::to_string(kMaxLessonFileBytes >> 20) + " MiB"});
    return result;
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) {
    result.diagnostics.push_back({path, 0, 0, Severity::Error, "cannot read the lesson"});
    return result;
  }
  return read_lesson_text(text.str(), path);
}

}  // namespace gyropanel::lesson
