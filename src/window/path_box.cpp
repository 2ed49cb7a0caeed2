#include "gyropanel/window/path_box.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

namespace gyropanel::window {

namespace {

struct CompletionRequest {
  Completion* completion;
  const std::vector<std::string>* file_types;
};

int complete_callback(ImGuiInputTextCallbackData* data) {
  const auto* request = static_cast<const CompletionRequest*>(data->UserData);
  Completion* completion = request->completion;
  if (data->EventFlag == ImGuiInputTextFlags_CallbackCompletion) {
    *completion = complete_path(std::string(data->Buf, std::size_t(data->BufTextLen)), *request->file_types);
    data->DeleteChars(0, data->BufTextLen);
    data->InsertChars(0, completion->completed.c_str());
  }
  return 0;
}

}  // namespace

bool path_box(std::string& path, Completion& completion, std::size_t max_listed,
              const std::vector<std::string>& file_types) {
  CompletionRequest request{&completion, &file_types};
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 36.0f);
  // Selected whole each time the box takes the keyboard, as the table's cells are: the text
  // left from the last time is replaced by typing, not added to.
  const bool enter = ImGui::InputText(
      "##path", &path,
      ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CallbackCompletion | ImGuiInputTextFlags_AutoSelectAll,
      complete_callback, &request);
  if (completion.candidates.size() > 1) {
    ImGui::TextDisabled("%zu matches:", completion.candidates.size());
    std::size_t shown = 0;
    for (const auto& c : completion.candidates) {
      if (++shown > max_listed) {
        ImGui::TextDisabled("...");
        break;
      }
      ImGui::BulletText("%s", c.c_str());
    }
  }
  return enter;
}

}  // namespace gyropanel::window
