// gyropanel lesson check|grade: a lesson's answer key, and a trainee's answers graded.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>

#include "gyropanel/cli/commands.hpp"
#include "gyropanel/cli/output.hpp"
#include "gyropanel/lesson/answer_key.hpp"
#include "gyropanel/lesson/grade_json.hpp"
#include "gyropanel/lesson/grading.hpp"
#include "gyropanel/lesson/lesson_reader.hpp"
#include "gyropanel/model/data_paths.hpp"
#include "gyropanel/model/number_text.hpp"

namespace gyropanel::cli {
namespace {

using namespace gyropanel::lesson;

std::string expected_text(const Question& q, const Answer& a) {
  switch (q.kind) {
    case QuestionKind::Reading:
    case QuestionKind::Predict: return number_text(a.value, 1) + " " + a.unit + " +/- " + number_text(a.tolerance);
    case QuestionKind::Failed: {
      std::string out;
      for (const std::string& s : a.systems) out += (out.empty() ? "" : " or ") + s;
      return out.empty() ? "none" : out;
    }
    case QuestionKind::Attitude: return a.attitude[0] + ", " + a.attitude[1];
    case QuestionKind::Choice:
      return std::to_string(int(a.value)) + " (\"" + q.choices[std::size_t(a.value) - 1] + "\")";
  }
  return "";
}

std::string question_json(const Question& q, const Answer& a) {
  std::string out = "{\"id\": " + json_string(q.id) + ", \"at_s\": " + json_number(q.at_s);
  if (q.when_s) out += ", \"when_s\": " + json_number(*q.when_s);
  out += ", \"kind\": " + json_string(question_kind_name(q.kind));
  if (q.instrument)
    out += ", \"instrument\": " + json_string(dial_name(q.instrument->dial)) +
           ", \"reading\": " + json_string(trace_column(*q.instrument));
  out += ", \"answer\": " + expected_json(q, a);
  if (q.instrument) out += ", \"unit\": " + json_string(a.unit) + ", \"tolerance\": " + json_number(a.tolerance);
  return out + ", \"points\": " + json_number(q.points) + "}";
}

double total_points(const Lesson& lesson) {
  double sum = 0.0;
  for (const Question& q : lesson.questions) sum += q.points;
  return sum;
}

void print_key(const Lesson& lesson, const AnswerKey& key, bool json) {
  if (json) {
    std::printf("{\"title\": %s, \"flight\": %s, \"questions\": [", json_string(lesson.title).c_str(),
                json_string(lesson.flight_file).c_str());
    for (std::size_t i = 0; i < lesson.questions.size(); ++i)
      std::printf("%s%s", i ? ", " : "", question_json(lesson.questions[i], key.answers[i]).c_str());
    std::printf("]}\n");
    return;
  }
  std::printf("%s: ok, \"%s\", %zu questions (%s points), flight %s (%s), %s instruments\n", lesson.file.c_str(),
              lesson.title.c_str(), lesson.questions.size(), number_text(total_points(lesson)).c_str(),
              lesson.flight_path.c_str(), flight_time_text(key.flight.trajectory->duration_s()).c_str(),
              instrument_mode_name(key.flight.instruments->mode()));
  for (std::size_t i = 0; i < lesson.questions.size(); ++i) {
    const Question& q = lesson.questions[i];
    std::string what = question_kind_name(q.kind);
    if (q.instrument) what.append(" ").append(instrument_phrase(*q.instrument));
    if (q.when_s) what.append(" at ").append(flight_time_text(*q.when_s));
    std::printf("  %-4s at %-7s %-52s = %s\n", q.id.c_str(), flight_time_text(q.at_s).c_str(), what.c_str(),
                expected_text(q, key.answers[i]).c_str());
  }
}

void print_grade(const Lesson& lesson, const AnswerKey& key, const Grade& grade, bool json) {
  if (json) {
    std::printf("{%s}\n", grade_json_members(lesson, key, grade).c_str());
    return;
  }
  std::printf("%s: %s of %s points\n", lesson.title.c_str(), number_text(grade.score).c_str(),
              number_text(grade.max).c_str());
  for (std::size_t i = 0; i < grade.questions.size(); ++i) {
    const QuestionGrade& g = grade.questions[i];
    const std::string given = g.given ? "given " + given_json(g.given) : "not answered";
    std::printf("  %-4s %-5s %s, expected %s\n", g.id.c_str(), g.correct ? "right" : "wrong", given.c_str(),
                expected_text(lesson.questions[i], key.answers[i]).c_str());
  }
}

struct Args {
  std::string action, lesson_path, answers_path;
  bool json = false;
};

// A path as given, or else a bundled lesson's name (model/data_paths.hpp).
std::string lesson_file(const std::string& given) {
  std::error_code ec;
  if (std::filesystem::exists(given, ec)) return given;
  const std::optional<std::filesystem::path> bundled = bundled_lesson(given);
  return bundled ? bundled->string() : given;
}

int run_lesson(const Args& args) {
  LessonReadResult read = read_lesson_file(lesson_file(args.lesson_path));
  print_diagnostics(read.diagnostics);
  if (!read.lesson) return kExitBadInput;
  AnswerKeyResult key = make_answer_key(*read.lesson);
  print_diagnostics(key.diagnostics);
  if (!key.key) return kExitBadInput;
  if (args.action == "check") {
    print_key(*read.lesson, *key.key, args.json);
    return kExitOk;
  }
  if (args.answers_path.empty()) {
    std::fprintf(stderr, "gyropanel lesson grade: --answers ANSWERS.json is required\n");
    return kExitUsage;
  }
  const AnswersReadResult answers = read_answers_file(args.answers_path);
  print_diagnostics(answers.diagnostics);
  if (!answers.answers) return kExitBadInput;
  const GradeResult grade = grade_answers(*read.lesson, *key.key, *answers.answers, args.answers_path);
  print_diagnostics(grade.diagnostics);
  if (!grade.grade) return kExitBadInput;
  print_grade(*read.lesson, *key.key, *grade.grade, args.json);
  return kExitOk;
}

}  // namespace

CommandRegistrar lesson_command() {
  return {"lesson", "Check a lesson's answer key, or grade a trainee's answers", [](CommandBuilder& cmd) {
            auto args = std::make_shared<Args>();
            cmd.option("ACTION", args->action, "check: print the answer key; grade: score --answers")
                .required()
                .one_of({"check", "grade"});
            cmd.option("LESSON", args->lesson_path,
                       "The lesson (TOML), or a bundled lesson's name (e.g. static-blockage)")
                .required();
            cmd.option("--answers", args->answers_path, "grade: the trainee's answers (JSON)");
            cmd.flag("--json", args->json, "Print JSON");
            cmd.on_run([args]() -> int { return run_lesson(*args); });
          }};
}

}  // namespace gyropanel::cli
