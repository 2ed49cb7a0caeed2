// The lesson's menu items: the Lessons menu (the bundled lessons by title, the recent results,
// leaving the lesson), the instructor's Add question here and Cover, and View > Read-outs.
#include <imgui.h>

#include <algorithm>
#include <filesystem>
#include <utility>

#include "gyropanel/lesson/lesson_reader.hpp"
#include "gyropanel/model/data_paths.hpp"
#include "gyropanel/window/lesson_ui.hpp"

namespace gyropanel::window {

using gauges::InstrumentId;

std::vector<std::string> bundled_lesson_paths() {
  std::vector<std::string> out;
  const std::optional<std::filesystem::path> dir = data_dir();
  std::error_code ec;
  if (dir)
    for (const auto& e : std::filesystem::directory_iterator(*dir / "lessons", ec))
      if (e.path().extension() == ".toml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

// Each bundled lesson's path and its title (its file's name when it cannot be read), read once.
std::vector<std::pair<std::string, std::string>> bundled_lesson_titles() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& path : bundled_lesson_paths()) {
    const lesson::LessonReadResult read = lesson::read_lesson_file(path);
    out.emplace_back(path, read.lesson && !read.lesson->title.empty() ? read.lesson->title
                                                                      : std::filesystem::path(path).stem().string());
  }
  return out;
}

}  // namespace

void lessons_menu(Cockpit& app) {
  if (!ImGui::BeginMenu("Lessons")) return;
  static const std::vector<std::pair<std::string, std::string>> bundled = bundled_lesson_titles();
  for (const auto& [path, title] : bundled)
    if (ImGui::MenuItem(title.c_str())) app.open_lesson(path);
  if (bundled.empty()) ImGui::TextDisabled("No bundled lessons found");
  ImGui::Separator();
  LessonPane& lp = app.lesson_pane;
  if (!lp.recent_read) {
    lp.recent = session::recent_results(session::results_dir(), 10);
    lp.recent_read = true;
  }
  if (ImGui::BeginMenu("Recent results", !lp.recent.empty())) {
    for (std::size_t i = 0; i < lp.recent.size(); ++i) {
      const session::RecentResult& r = lp.recent[i];
      const std::string item = r.title + "  " + r.score + "  " + r.date + "##result" + std::to_string(i);
      if (ImGui::MenuItem(item.c_str())) lp.shown_result = r;
    }
    ImGui::EndMenu();
  }
  if (lp.run && ImGui::MenuItem("Leave the lesson")) app.close_lesson();
  ImGui::EndMenu();
}

void instructor_lesson_items(Cockpit& app) {
  ImGui::Separator();
  if (ImGui::BeginMenu("Add question here", app.lesson_pane.run.has_value() && !app.lesson_pane.debrief)) {
    for (const auto& [kind, label] : question_kind_labels())
      if (ImGui::MenuItem((label + "...").c_str())) app.ask_for_question(kind);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Cover")) {
    for (const std::string& name : gauges::instrument_names()) {
      const InstrumentId id = *gauges::parse_instrument(name);
      if (ImGui::MenuItem(name.c_str(), nullptr, app.lesson_pane.covers[std::size_t(id)])) app.toggle_cover(id);
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Uncover all")) app.lesson_pane.covers = {};
    ImGui::TextDisabled("(or right-click a dial)");
    ImGui::EndMenu();
  }
}

void readouts_menu_item(Cockpit& app) {
  const bool in_lesson = app.lesson_pane.run && !app.lesson_pane.debrief;
  ImGui::MenuItem(in_lesson ? "Read-outs (off in a lesson)" : "Read-outs", nullptr, &app.lesson_pane.readouts,
                  !in_lesson);
}

}  // namespace gyropanel::window
