// Instructor > Add question here: the dialog that writes a [[question]] of any kind for the
// replay's time into the lesson file (session/lesson_authoring.hpp does the writing and the
// checks), and the confirmation with the new question's answer key.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "gyropanel/lesson/lesson_reader.hpp"
#include "gyropanel/model/number_text.hpp"
#include "gyropanel/window/lesson_ui.hpp"

namespace gyropanel::window {

using lesson::QuestionKind;
using AuthorBox = LessonPane::AuthorBox;

const std::vector<std::pair<QuestionKind, std::string>>& question_kind_labels() {
  static const std::vector<std::pair<QuestionKind, std::string>> labels{
      {QuestionKind::Reading, "Reading of an instrument"}, {QuestionKind::Predict, "Prediction of a reading"},
      {QuestionKind::Failed, "Which system has failed"},   {QuestionKind::Attitude, "What the aircraft is doing"},
      {QuestionKind::Choice, "Multiple choice"},
  };
  return labels;
}

const std::vector<lesson::LessonInstrument>& askable_instruments() {
  static const std::vector<lesson::LessonInstrument> all = [] {
    std::vector<lesson::LessonInstrument> out;
    for (const std::string& name : lesson::dial_names()) {
      const lesson::Dial dial = *lesson::parse_dial(name);
      std::vector<std::string> parts = lesson::part_names(dial);
      if (parts.empty()) parts.push_back("");
      for (const std::string& part : parts)
        if (const auto ins = lesson::instrument_with_part(dial, part); ins && lesson::is_readable(*ins))
          out.push_back(*ins);
    }
    return out;
  }();
  return all;
}

std::string instrument_label(lesson::LessonInstrument instrument) {
  const std::string name = lesson::dial_name(instrument.dial);
  const bool parts = !lesson::part_names(instrument.dial).empty();
  return parts ? name + " (" + lesson::part_name(instrument.part) + ")" : name;
}

std::optional<session::NewQuestion> question_of_box(const AuthorBox& box, double duration_s, std::string* why) {
  session::NewQuestion q;
  q.at_s = box.at_s;
  q.kind = QuestionKind(box.kind);
  if (q.kind == QuestionKind::Reading || q.kind == QuestionKind::Predict) {
    if (box.instrument >= 0 && std::size_t(box.instrument) < askable_instruments().size())
      q.instrument = askable_instruments()[std::size_t(box.instrument)];
  }
  if (q.kind == QuestionKind::Predict) {
    q.when_s = lesson::parse_flight_time(box.when);
    if (!q.when_s) {
      *why = "When \"" + box.when + "\" is not a time: write m:ss (6:30) or seconds (390).";
      return std::nullopt;
    }
  }
  if (q.kind == QuestionKind::Choice) {
    q.choices = box.choices;
    q.answer_choice = box.right;
  }
  q.ask = box.ask;
  q.explain = box.explain;
  if (box.points.find_first_not_of(' ') != std::string::npos) {
    char* end = nullptr;
    const double v = std::strtod(box.points.c_str(), &end);
    const bool whole =
        end != box.points.c_str() &&
        std::all_of<const char*>(end, box.points.c_str() + box.points.size(), [](char c) { return c == ' '; });
    if (!whole) {
      *why = "Points must be a number more than 0 (or nothing, for 1).";
      return std::nullopt;
    }
    q.points = v;
  }
  *why = session::question_problem(q, duration_s);
  if (!why->empty()) return std::nullopt;
  return q;
}

void Cockpit::ask_for_question(QuestionKind kind) {
  LessonPane& lp = lesson_pane;
  if (!lp.run || lp.debrief) return;
  replay.clock.pause();
  AuthorBox& box = lp.author;
  const int instrument = box.instrument;  // the last one chosen stays
  box = {};
  box.requested = true;
  const double last_s = std::floor(lp.run->duration_s() * 10.0) / 10.0;  // a tenth within the flight
  box.at_s = std::min(std::round(replay.clock.time() * 10.0) / 10.0, last_s);
  box.kind = int(kind);
  box.instrument = instrument;
  box.when = lesson::flight_time_text(std::min(box.at_s + 60.0, last_s));
  box.choices = {"", ""};
}

namespace {

constexpr const char* kQuestionPopup = "Add a question";

void kind_and_instrument(AuthorBox& box, float width) {
  const auto& kinds = question_kind_labels();
  const auto shown = std::find_if(kinds.begin(), kinds.end(), [&](const auto& k) { return int(k.first) == box.kind; });
  ImGui::SetNextItemWidth(width);
  if (ImGui::BeginCombo("Kind", shown != kinds.end() ? shown->second.c_str() : "")) {
    for (const auto& [kind, label] : kinds)
      if (ImGui::Selectable(label.c_str(), box.kind == int(kind))) box.kind = int(kind);
    ImGui::EndCombo();
  }
  const QuestionKind kind = QuestionKind(box.kind);
  if (kind != QuestionKind::Reading && kind != QuestionKind::Predict) return;
  const std::vector<lesson::LessonInstrument>& all = askable_instruments();
  box.instrument = std::clamp(box.instrument, 0, int(all.size()) - 1);
  ImGui::SetNextItemWidth(width);
  if (ImGui::BeginCombo("Instrument", instrument_label(all[std::size_t(box.instrument)]).c_str())) {
    for (std::size_t k = 0; k < all.size(); ++k)
      if (ImGui::Selectable(instrument_label(all[k]).c_str(), box.instrument == int(k))) box.instrument = int(k);
    ImGui::EndCombo();
  }
}

// A choice question: its text, 2 to 6 choices and the right one marked.
void choice_fields(AuthorBox& box, float width) {
  ImGui::SetNextItemWidth(width);
  ImGui::InputTextWithHint("Question", "the question the choices answer", &box.ask);
  ImGui::TextUnformatted("Choices (mark the right one):");
  std::optional<std::size_t> remove;
  for (std::size_t k = 0; k < box.choices.size(); ++k) {
    ImGui::PushID(int(k));
    if (ImGui::RadioButton("##right", box.right == int(k + 1))) box.right = int(k + 1);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(width - ImGui::GetFrameHeight() * 2.0f);
    ImGui::InputText("##choice", &box.choices[k]);
    ImGui::SameLine();
    ImGui::BeginDisabled(box.choices.size() <= session::kMinChoices);
    if (ImGui::Button("x")) remove = k;
    ImGui::EndDisabled();
    ImGui::PopID();
  }
  if (remove) {
    box.choices.erase(box.choices.begin() + std::ptrdiff_t(*remove));
    if (box.right == int(*remove + 1)) box.right = 0;
    if (box.right > int(*remove + 1)) --box.right;
  }
  ImGui::BeginDisabled(box.choices.size() >= session::kMaxChoices);
  if (ImGui::Button("Add a choice")) box.choices.emplace_back();
  ImGui::EndDisabled();
}

void text_fields(AuthorBox& box, float width, double duration_s) {
  const QuestionKind kind = QuestionKind(box.kind);
  if (kind == QuestionKind::Predict) {
    ImGui::SetNextItemWidth(width * 0.4f);
    ImGui::InputText("When (m:ss or seconds)", &box.when);
    ImGui::TextDisabled("after %s and by the flight's end, %s", lesson::flight_time_text(box.at_s).c_str(),
                        lesson::flight_time_text(duration_s).c_str());
  }
  if (kind == QuestionKind::Choice) {
    choice_fields(box, width);
  } else {
    lesson::Question q;  // the kind's default text, as a hint
    q.kind = kind;
    if (kind == QuestionKind::Reading || kind == QuestionKind::Predict)
      q.instrument = askable_instruments()[std::size_t(std::max(box.instrument, 0))];
    ImGui::SetNextItemWidth(width);
    ImGui::InputTextWithHint("Ask (optional)", lesson::question_text(q).c_str(), &box.ask);
  }
  ImGui::TextUnformatted("Explanation for the debrief (optional):");
  ImGui::InputTextMultiline("##explain", &box.explain, ImVec2(width, ImGui::GetTextLineHeight() * 3.5f));
  if (ImGui::CalcTextSize(box.explain.c_str()).x > width - ImGui::GetStyle().FramePadding.x * 2.0f) {
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);  // ImGui 1.86's box does not wrap: all of it, wrapped
    ImGui::TextDisabled("%s", box.explain.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::SetNextItemWidth(width * 0.4f);
  ImGui::InputTextWithHint("Points (optional)", "1", &box.points);
}

void confirmation(Cockpit& app) {
  AuthorBox& box = app.lesson_pane.author;
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
  ImGui::TextColored(ImVec4(0.5f, 0.9f, 0.5f, 1), "%s", box.added.c_str());
  ImGui::PopTextWrapPos();
  ImGui::TextDisabled("It is in the lesson file; Ctrl+Z takes it out again.");
  if (ImGui::Button("OK") || app.dialogs.escape_pressed() || app.dialogs.enter_pressed()) ImGui::CloseCurrentPopup();
}

void question_fields(Cockpit& app) {
  AuthorBox& box = app.lesson_pane.author;
  const float width = ImGui::GetFontSize() * 24.0f;
  const double duration_s = app.lesson_pane.run->duration_s();
  const std::string file = std::filesystem::path(app.lesson_pane.run->lesson().file).filename().string();
  ImGui::Text("At %s (the replay's time), into %s", lesson::flight_time_text(box.at_s).c_str(), file.c_str());
  kind_and_instrument(box, width);
  text_fields(box, width, duration_s);
  if (!box.error.empty()) {
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
    ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", box.error.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::Separator();
  if (ImGui::Button("Add the question")) {
    if (const std::optional<session::NewQuestion> q = question_of_box(box, duration_s, &box.error))
      app.add_question_here(*q);
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || app.dialogs.escape_pressed()) ImGui::CloseCurrentPopup();
}

}  // namespace

void question_dialog(Cockpit& app) {
  AuthorBox& box = app.lesson_pane.author;
  if (box.requested && !ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId)) {
    box.requested = false;
    ImGui::OpenPopup(kQuestionPopup);
  }
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x * 0.5f, vp->Pos.y + vp->Size.y * 0.4f), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  box.shown = ImGui::BeginPopupModal(kQuestionPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  if (!box.shown) return;
  if (!app.lesson_pane.run)
    ImGui::CloseCurrentPopup();
  else if (box.added.empty())
    question_fields(app);
  else
    confirmation(app);
  ImGui::EndPopup();
}

}  // namespace gyropanel::window
