#pragma once
// Everything needed to put the panel on an SDL_Renderer, shared by the window and the
// headless render command so that a PNG shows exactly what the window shows.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gyropanel/gauges/panel.hpp"
#include "gyropanel/render/face_cache.hpp"
#include "gyropanel/render/fonts.hpp"

struct SDL_Renderer;
struct SDL_Surface;
struct ImGuiContext;

namespace gyropanel::render {

class PanelPainter {
 public:
  explicit PanelPainter(SDL_Renderer* renderer) : cache_(renderer) {}

  // Before ImGui::NewFrame: makes the fonts cover what layout draws. A font rebuild drops
  // every cached face (their text came from the old atlas).
  void prepare(const gauges::PanelLayout& layout, float ui_px, bool backend_ready);
  // Inside a frame: faces (cached) and indicators into dl.
  void paint(ImDrawList* dl, const gauges::PanelLayout& layout, const gauges::PanelData& data, gauges::UnitSystem units,
             const AircraftProfile* profile, bool background = false);

  SdlFaceCache& cache() { return cache_; }
  FontManager& fonts() { return fonts_; }

  // The window's View -> Compass face choice: paint() shows it wherever the data leaves the
  // face automatic (a request's own choice, as render --compass-face makes, wins).
  gauges::CompassFace compass_face = gauges::CompassFace::Automatic;

 private:
  SdlFaceCache cache_;
  FontManager fonts_;
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, 3 bytes a pixel
  struct Rgb {
    int r, g, b;
  };
  Rgb at(int x, int y) const;
};

// Draws through SDL's software renderer into an off-screen surface: no display, no GPU, no
// SDL_Init(VIDEO). Holds its own ImGui context.
class OffscreenRenderer {
 public:
  OffscreenRenderer(int width, int height);  // throws std::runtime_error when SDL fails
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders one frame of layout (in this image's pixels) and keeps it for read() / write_png().
  void render(const gauges::PanelLayout& layout, const gauges::PanelData& data, gauges::UnitSystem units,
              const AircraftProfile* profile);
  // Renders one frame of something else drawn with the same fonts (the analysis views):
  // `draw` gets the background draw list and the UI font baked at ui_px.
  void render_with(float ui_px, const std::function<void(ImDrawList*, ImFont*)>& draw);
  Image read() const;
  bool write_png(const std::string& path, std::string* error = nullptr) const;

  int width() const { return width_; }
  int height() const { return height_; }
  PanelPainter& painter() { return *painter_; }

 private:
  void finish_frame();  // ImGui's draw data onto the cleared panel colour, flushed
  int width_, height_;
  SDL_Surface* surface_ = nullptr;
  SDL_Renderer* renderer_ = nullptr;
  ImGuiContext* context_ = nullptr;
  PanelPainter* painter_ = nullptr;
};

bool write_png(const std::string& path, const Image& image, std::string* error = nullptr);

}  // namespace gyropanel::render
