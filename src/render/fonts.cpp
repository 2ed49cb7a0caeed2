#include "gyropanel/render/fonts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <imgui_impl_sdlrenderer.h>

namespace gyropanel::render {

namespace {
// ASCII, the degree sign and the multiplication sign: all the panel writes.
const ImWchar kLabelGlyphs[] = {0x0020, 0x007E, 0x00B0, 0x00B0, 0x00D7, 0x00D7, 0};
// The interface writes what people type into tables and lessons: Latin-1 and Latin Extended-A,
// typographic punctuation (quotes, dashes, the ellipsis), arrows and the common math signs.
const ImWchar kInterfaceGlyphs[] = {0x0020, 0x00FF, 0x0100, 0x017F, 0x2000, 0x206F, 0x2190, 0x21FF, 0x2200, 0x22FF, 0};
}  // namespace

std::string find_label_font() {
  if (const char* env = std::getenv("GYROPANEL_FONT"); env && *env) return env;
  const std::string path = std::string(GYROPANEL_DEJAVU_DIR) + "/DejaVuSans.ttf";
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) ? path : std::string();
}

void label_size_range(const gauges::PanelLayout& layout, float& lo_px, float& hi_px) {
  lo_px = 1e9f;
  hi_px = 0.0f;
  for (const auto& s : layout.slots) {
    const float lo = gauges::is_bar(s.id) ? (s.max.y - s.min.y) * 0.20f : s.radius * 0.08f;
    const float hi = gauges::is_bar(s.id) ? (s.max.y - s.min.y) * 0.26f : s.radius * 0.20f;
    lo_px = std::min(lo_px, lo);
    hi_px = std::max(hi_px, hi);
  }
  if (hi_px <= 0.0f) lo_px = hi_px = 13.0f;
  lo_px = std::max(6.0f, lo_px);
  hi_px = std::clamp(hi_px, lo_px, 160.0f);
}

bool FontManager::ensure(float ui_px, float lo_px, float hi_px, bool backend_ready) {
  if (built_ && ui_px == ui_px_ && lo_px >= lo_px_ && hi_px <= hi_px_) return false;
  ImGuiIO& io = ImGui::GetIO();
  if (backend_ready && built_) ImGui_ImplSDLRenderer_DestroyFontsTexture();
  io.Fonts->Clear();
  labels_.clear();
  path_ = find_label_font();
  // Bake a little beyond the request so small resizes need no rebuild.
  lo_px_ = std::floor(lo_px / 1.15f);
  hi_px_ = std::ceil(hi_px * 1.15f);
  ui_px_ = ui_px;
  truetype_ = false;
  ImFontConfig cfg;
  cfg.OversampleH = 1;  // labels are drawn at their baked size: no need to oversample
  cfg.OversampleV = 1;
  cfg.PixelSnapH = true;
  if (!path_.empty()) {
    ui_ = io.Fonts->AddFontFromFileTTF(path_.c_str(), ui_px, &cfg, kInterfaceGlyphs);
    if (ui_) {
      truetype_ = true;
      for (float px : gauges::FontSet::sizes_to_bake(lo_px_, hi_px_))
        if (ImFont* f = io.Fonts->AddFontFromFileTTF(path_.c_str(), px, &cfg, kLabelGlyphs)) labels_.add(px, f);
    }
  }
  if (!truetype_) {
    io.Fonts->Clear();
    ImFontConfig def;
    def.SizePixels = 13.0f;
    ui_ = io.Fonts->AddFontDefault(&def);
    labels_.add(13.0f, ui_);
    labels_.exact = false;
  } else {
    labels_.exact = true;
  }
  io.Fonts->Build();
  io.FontDefault = ui_;
  if (backend_ready) ImGui_ImplSDLRenderer_CreateFontsTexture();
  built_ = true;
  return true;
}

}  // namespace gyropanel::render
