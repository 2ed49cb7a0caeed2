#pragma once
// Fonts: DejaVu Sans (fonts-dejavu-core) baked at the pixel sizes the dials need, with
// ImGui's built-in font as the fallback when the file is missing.
#include <string>

#include <imgui.h>

#include "gyropanel/gauges/gauge_common.hpp"
#include "gyropanel/gauges/panel.hpp"

struct SDL_Renderer;

namespace gyropanel::render {

// Where DejaVu Sans is looked for: $GYROPANEL_FONT, then the Debian package's path.
std::string find_label_font();

class FontManager {
 public:
  // Makes the current ImGui context's atlas hold the UI font at ui_px and label fonts that
  // cover [lo_px, hi_px]. Rebuilds (and re-uploads through the SDL_Renderer backend when it is
  // initialised) only when the current atlas does not cover the range. Returns true when the
  // atlas was rebuilt, which invalidates every cached face.
  bool ensure(float ui_px, float lo_px, float hi_px, bool backend_ready);

  const gauges::FontSet& labels() const { return labels_; }
  ImFont* ui() const { return ui_; }
  bool truetype() const { return truetype_; }
  const std::string& font_path() const { return path_; }

 private:
  gauges::FontSet labels_;
  ImFont* ui_ = nullptr;
  float ui_px_ = 0.0f, lo_px_ = 0.0f, hi_px_ = 0.0f;
  bool truetype_ = false;
  bool built_ = false;
  std::string path_;
};

// The range of label sizes a layout draws (what FontManager::ensure wants).
void label_size_range(const gauges::PanelLayout& layout, float& lo_px, float& hi_px);

}  // namespace gyropanel::render
