#pragma once
// The answer key's and the grade's JSON (docs/lessons.md): what `lesson check --json` and
// `lesson grade --json` print and what the window's result file holds, written in one place.
#include <optional>
#include <string>
#include <string_view>

#include "gyropanel/lesson/grading.hpp"
#include "gyropanel/lesson/lesson.hpp"
#include "gyropanel/model/json_text.hpp"

namespace gyropanel::lesson {

// The key as JSON: a number, the list of failed systems, the two attitude words, the choice.
std::string expected_json(const Question& q, const Answer& a);
// A given answer as JSON; null when the question was not answered.
std::string given_json(const std::optional<GivenAnswer>& g);
// `"title": ..., "score": ..., "max": ..., "questions": [...]`: the grade's members, without the
// braces, so that the result file adds its own after them.
std::string grade_json_members(const Lesson& lesson, const AnswerKey& key, const Grade& grade);

}  // namespace gyropanel::lesson
