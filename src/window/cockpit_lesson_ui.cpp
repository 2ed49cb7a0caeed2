// The lesson's widgets: the question box (placed clear of the instruments it asks about), the
// debrief, the result's "save it elsewhere" box and a result shown. The menus are in
// cockpit_lesson_menus.cpp.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <utility>

#include "gyropanel/lesson/lesson_reader.hpp"
#include "gyropanel/model/number_text.hpp"
#include "gyropanel/render/lesson_panel.hpp"
#include "gyropanel/window/lesson_ui.hpp"
#include "gyropanel/window/path_box.hpp"

namespace gyropanel::window {

using gauges::InstrumentId;
using lesson::QuestionKind;

std::vector<InstrumentId> question_instruments(const lesson::Question& q) {
  switch (q.kind) {
    case QuestionKind::Reading:
    case QuestionKind::Predict: return {render::panel_instrument(q.instrument->dial)};
    case QuestionKind::Attitude:  // the partial panel a trainee answers from
      return {InstrumentId::Attitude, InstrumentId::TurnSlip, InstrumentId::Vsi, InstrumentId::Altimeter,
              InstrumentId::Airspeed};
    case QuestionKind::Failed:  // the instruments each system drives
      return {InstrumentId::Attitude, InstrumentId::HeadingIndicator, InstrumentId::TurnSlip,
              InstrumentId::Airspeed, InstrumentId::Altimeter,        InstrumentId::Vsi};
    case QuestionKind::Choice: return {};
  }
  return {};
}

namespace {

float overlap(ImVec2 a0, ImVec2 a1, ImVec2 b0, ImVec2 b1) {
  const float w = std::min(a1.x, b1.x) - std::max(a0.x, b0.x), h = std::min(a1.y, b1.y) - std::max(a0.y, b0.y);
  return w > 0 && h > 0 ? w * h : 0.0f;
}

}  // namespace

ImVec2 place_over_panel(const gauges::PanelLayout& layout, const std::vector<InstrumentId>& keep_clear, ImVec2 size) {
  constexpr int kSteps = 12;
  const ImVec2 room(std::max(0.0f, layout.max.x - layout.min.x - size.x),
                    std::max(0.0f, layout.max.y - layout.min.y - size.y));
  ImVec2 best = layout.min;
  float best_cost = -1.0f;
  for (int j = 0; j <= kSteps; ++j)
    for (int i = 0; i <= kSteps; ++i) {
      const ImVec2 p(layout.min.x + room.x * float(i) / kSteps, layout.min.y + room.y * float(j) / kSteps);
      const ImVec2 q(p.x + size.x, p.y + size.y);
      float cost = 0.0f;
      for (const gauges::Slot& s : layout.slots) {
        const bool asked = std::find(keep_clear.begin(), keep_clear.end(), s.id) != keep_clear.end();
        cost += overlap(p, q, s.box_min, s.box_max) * (asked ? 1000.0f : 1.0f);
      }
      if (best_cost < 0 || cost < best_cost) {
        best_cost = cost;
        best = p;
      }
    }
  return best;
}

namespace {

std::string answer_text(const lesson::Question& q, const lesson::Answer& a) {
  switch (q.kind) {
    case QuestionKind::Reading:
    case QuestionKind::Predict:
      return number_text(a.value, 1) + " " + a.unit + " (+/- " + number_text(a.tolerance) + ")";
    case QuestionKind::Failed: {
      std::string out;
      for (const std::string& s : a.systems) out += (out.empty() ? "" : " or ") + s;
      return out.empty() ? "none" : out;
    }
    case QuestionKind::Attitude: return a.attitude[0] + ", " + a.attitude[1];
    case QuestionKind::Choice: return q.choices[std::size_t(a.value) - 1];
  }
  return "";
}

std::string given_text(const lesson::Question& q, const std::optional<lesson::GivenAnswer>& g) {
  if (!g) return "not answered";
  if (g->type == lesson::GivenAnswer::Type::Text) return g->text;
  if (g->type == lesson::GivenAnswer::Type::Words) return g->words[0] + ", " + g->words[1];
  if (q.kind == QuestionKind::Choice) return q.choices[std::size_t(g->number) - 1];
  return number_text(g->number);
}

lesson::GivenAnswer text_answer(const std::string& word) {
  lesson::GivenAnswer g;
  g.type = lesson::GivenAnswer::Type::Text;
  g.text = word;
  return g;
}

lesson::GivenAnswer number_answer(double v) {
  lesson::GivenAnswer g;
  g.number = v;
  return g;
}

// A reading: the number typed, in the question's unit.
void number_answer_row(Cockpit& app, const lesson::Answer& key) {
  LessonPane& lp = app.lesson_pane;
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7.0f);
  if (std::exchange(lp.focus_answer, false)) ImGui::SetKeyboardFocusHere();
  bool go = ImGui::InputText("##answer", &lp.number_text, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  ImGui::TextUnformatted(key.unit.c_str());
  ImGui::SameLine();
  go = ImGui::Button("Answer") || go;
  if (!go) return;
  const char* text = lp.number_text.c_str();
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  const bool whole =
      end != text && std::all_of<const char*>(end, text + lp.number_text.size(), [](char c) { return c == ' '; });
  if (!whole || !std::isfinite(v))
    lp.answer_error = "Type a number in " + key.unit;
  else
    app.answer_question(number_answer(v));
}

// An attitude: one word of each row, then Answer.
void attitude_rows(Cockpit& app) {
  LessonPane& lp = app.lesson_pane;
  const auto row = [](const std::vector<std::string>& words, int& chosen) {
    for (std::size_t k = 0; k < words.size(); ++k) {
      if (k) ImGui::SameLine();
      if (ImGui::RadioButton(words[k].c_str(), chosen == int(k))) chosen = int(k);
    }
  };
  row(session::attitude_vertical_choices(), lp.vertical);
  row(session::attitude_bank_choices(), lp.bank);
  ImGui::BeginDisabled(lp.vertical < 0 || lp.bank < 0);
  if (ImGui::Button("Answer")) {
    lesson::GivenAnswer g;
    g.type = lesson::GivenAnswer::Type::Words;
    g.words = {session::attitude_vertical_choices()[std::size_t(lp.vertical)],
               session::attitude_bank_choices()[std::size_t(lp.bank)]};
    app.answer_question(std::move(g));
  }
  ImGui::EndDisabled();
}

void answer_widgets(Cockpit& app, const lesson::Question& q, const lesson::Answer& key) {
  switch (q.kind) {
    case QuestionKind::Reading:
    case QuestionKind::Predict: number_answer_row(app, key); break;
    case QuestionKind::Choice:
      for (std::size_t k = 0; k < q.choices.size(); ++k)
        if (ImGui::Button(q.choices[k].c_str())) app.answer_question(number_answer(double(k + 1)));
      break;
    case QuestionKind::Failed:
      for (std::size_t k = 0; k < session::failed_choices().size(); ++k) {
        if (k) ImGui::SameLine();
        if (ImGui::Button(session::failed_choices()[k].c_str()))
          app.answer_question(text_answer(session::failed_choices()[k]));
      }
      break;
    case QuestionKind::Attitude: attitude_rows(app); break;
  }
}

constexpr ImGuiWindowFlags kOverPanel = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                                        ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove;

void question_box(Cockpit& app) {
  LessonPane& lp = app.lesson_pane;
  if (!lp.run || !lp.asking || lp.debrief) return;
  if (lp.author.requested || lp.author.shown) return;  // a modal's new window behind it would close it
  const std::size_t i = *lp.asking;
  const lesson::Question& q = lp.run->lesson().questions[i];
  const ImVec2 guess =
      lp.box_size.x > 0 ? lp.box_size : ImVec2(ImGui::GetFontSize() * 26.0f, ImGui::GetFontSize() * 7.0f);
  ImGui::SetNextWindowPos(place_over_panel(app.display.panel_layout, question_instruments(q), guess));
  ImGui::SetNextWindowBgAlpha(0.95f);
  const std::string title = "Question " + std::to_string(i + 1) + " of " +
                            std::to_string(lp.run->lesson().questions.size()) + " at " +
                            lesson::flight_time_text(q.at_s) + "###lesson-question";
  ImGui::Begin(title.c_str(), nullptr, kOverPanel);
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28.0f);
  ImGui::TextUnformatted(lesson::question_text(q).c_str());
  ImGui::PopTextWrapPos();
  if (q.when_s)
    ImGui::TextDisabled("(then: at %s on the flight clock, %s from now)", lesson::flight_time_text(*q.when_s).c_str(),
                        lesson::flight_time_text(*q.when_s - q.at_s).c_str());
  answer_widgets(app, q, lp.run->key().answers[i]);
  if (!lp.answer_error.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", lp.answer_error.c_str());
  ImGui::TextDisabled("The replay waits here until it is answered; going back is allowed.");
  lp.box_size = ImGui::GetWindowSize();
  ImGui::End();
}

}  // namespace

namespace {

void debrief_row(Cockpit& app, std::size_t i, const lesson::QuestionGrade& g) {
  const LessonPane& lp = app.lesson_pane;
  const lesson::Question& q = lp.run->lesson().questions[i];
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  const std::string label = q.id + "##debrief" + std::to_string(i);
  if (ImGui::Selectable(label.c_str(), lp.reviewing == i, ImGuiSelectableFlags_SpanAllColumns)) app.review_question(i);
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(lesson::flight_time_text(q.at_s).c_str());
  ImGui::TableNextColumn();
  ImGui::TextWrapped("%s", lesson::question_text(q).c_str());
  ImGui::TableNextColumn();
  ImGui::PushStyleColor(ImGuiCol_Text, g.correct ? ImVec4(0.5f, 0.9f, 0.5f, 1) : ImVec4(1, 0.5f, 0.45f, 1));
  ImGui::TextWrapped("%s", given_text(q, lp.run->given(i)).c_str());
  ImGui::PopStyleColor();
  ImGui::TableNextColumn();
  ImGui::TextWrapped("%s", answer_text(q, lp.run->key().answers[i]).c_str());
  ImGui::TableNextColumn();
  ImGui::Text("%s / %s", number_text(g.points).c_str(), number_text(g.max_points).c_str());
  ImGui::TableNextColumn();
  ImGui::TextWrapped("%s", q.explain.c_str());
}

void debrief_window(Cockpit& app) {
  LessonPane& lp = app.lesson_pane;
  if (!lp.run || !lp.debrief) return;
  const lesson::Grade grade = lp.run->grade();
  const float em = ImGui::GetFontSize();
  const ImVec2 size(std::min(em * 56.0f, app.display.panel_layout.max.x - app.display.panel_layout.min.x),
                    lp.box_size.y > 0 ? lp.box_size.y : em * 16.0f);
  const std::vector<InstrumentId> keep =
      lp.reviewing ? question_instruments(lp.run->lesson().questions[*lp.reviewing]) : std::vector<InstrumentId>{};
  ImGui::SetNextWindowPos(place_over_panel(app.display.panel_layout, keep, size));
  ImGui::SetNextWindowSize(ImVec2(size.x, 0));
  ImGui::SetNextWindowBgAlpha(0.95f);
  const std::string title = "Debrief: " + lp.run->lesson().title + "###lesson-debrief";
  ImGui::Begin(title.c_str(), nullptr, kOverPanel & ~ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::Text("Score: %s of %s points.  Click a question to see the panel at its moment.",
              number_text(grade.score).c_str(), number_text(grade.max).c_str());
  if (ImGui::BeginTable("debrief", 7, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH)) {
    ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_WidthFixed, em * 1.5f);
    ImGui::TableSetupColumn("at", ImGuiTableColumnFlags_WidthFixed, em * 2.6f);
    ImGui::TableSetupColumn("question", ImGuiTableColumnFlags_WidthStretch, 3.0f);
    ImGui::TableSetupColumn("given", ImGuiTableColumnFlags_WidthStretch, 1.3f);
    ImGui::TableSetupColumn("right answer", ImGuiTableColumnFlags_WidthStretch, 1.6f);
    ImGui::TableSetupColumn("points", ImGuiTableColumnFlags_WidthFixed, em * 3.0f);
    ImGui::TableSetupColumn("why", ImGuiTableColumnFlags_WidthStretch, 4.0f);
    ImGui::TableHeadersRow();
    for (std::size_t i = 0; i < grade.questions.size(); ++i) debrief_row(app, i, grade.questions[i]);
    ImGui::EndTable();
  }
  if (!lp.result_path.empty()) ImGui::TextDisabled("Result saved to %s", lp.result_path.c_str());
  if (ImGui::Button("Leave the lesson")) app.close_lesson();
  lp.box_size = ImGui::GetWindowSize();
  ImGui::End();
}

constexpr const char* kSaveResultPopup = "Save the lesson's result";
constexpr const char* kResultPopup = "Lesson result";

void centre_next_lesson_popup() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x * 0.5f, vp->Pos.y + vp->Size.y * 0.35f), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
}

// The result could not be written where results go: the reason, and a path box for another place.
void save_result_dialog(Cockpit& app) {
  LessonPane::SaveBox& box = app.lesson_pane.save_box;
  if (box.requested && !ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId)) {
    box.requested = false;
    box.completion = {};
    ImGui::OpenPopup(kSaveResultPopup);
  }
  centre_next_lesson_popup();
  if (!ImGui::BeginPopupModal(kSaveResultPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 36.0f);
  ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", box.error.c_str());
  ImGui::PopTextWrapPos();
  ImGui::TextUnformatted("Save it to (Tab completes):");
  bool go = path_box(box.path, box.completion, 8, {".json"});
  ImGui::Separator();
  if (ImGui::Button("Save")) go = true;
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Do not save it") || app.dialogs.escape_pressed();
  if ((go && !box.path.empty() && app.save_result_to(box.path)) || cancel) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

void result_dialog(Cockpit& app) {
  std::optional<session::RecentResult>& shown = app.lesson_pane.shown_result;
  if (shown && !ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId)) ImGui::OpenPopup(kResultPopup);
  centre_next_lesson_popup();
  if (!ImGui::BeginPopupModal(kResultPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  if (shown) {
    ImGui::TextUnformatted(shown->title.c_str());
    ImGui::Text("%s points, %s", shown->score.empty() ? "?" : shown->score.c_str(), shown->date.c_str());
    ImGui::TextDisabled("%s", shown->path.c_str());
  }
  if (ImGui::Button("OK") || app.dialogs.escape_pressed() || app.dialogs.enter_pressed()) {
    shown.reset();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace

void draw_lesson_windows(Cockpit& app) {
  question_box(app);
  debrief_window(app);
  save_result_dialog(app);
  result_dialog(app);
  question_dialog(app);
}

}  // namespace gyropanel::window
