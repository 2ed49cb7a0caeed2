#include "gyropanel/render/panel_painter.hpp"

#include <cerrno>
#include <cstring>
#include <memory>
#include <stdexcept>

#include <SDL.h>
#include <imgui.h>
#include <imgui_impl_sdlrenderer.h>
#include <stb_image_write.h>

namespace gyropanel::render {

void PanelPainter::prepare(const gauges::PanelLayout& layout, float ui_px, bool backend_ready) {
  float lo = 0, hi = 0;
  label_size_range(layout, lo, hi);
  if (fonts_.ensure(ui_px, lo, hi, backend_ready)) cache_.clear();
  cache_.begin_frame();
}

void PanelPainter::paint(ImDrawList* dl, const gauges::PanelLayout& layout, const gauges::PanelData& data,
                         gauges::UnitSystem units, const AircraftProfile* profile, bool background) {
  gauges::GaugeStyle style;
  style.fonts = &fonts_.labels();
  style.profile = profile;
  style.units = units;
  gauges::PanelData shown = data;
  if (shown.compass_face == gauges::CompassFace::Automatic) shown.compass_face = compass_face;
  gauges::draw_panel(dl, layout, shown, style, cache_.enabled ? &cache_ : nullptr, background);
}

Image::Rgb Image::at(int x, int y) const {
  if (x < 0 || y < 0 || x >= width || y >= height) return {-1, -1, -1};
  const std::size_t i = (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

OffscreenRenderer::OffscreenRenderer(int width, int height) : width_(width), height_(height) {
  surface_ = SDL_CreateRGBSurfaceWithFormat(0, width, height, 32, SDL_PIXELFORMAT_ARGB8888);
  if (!surface_) throw std::runtime_error(std::string("cannot create a surface: ") + SDL_GetError());
  renderer_ = SDL_CreateSoftwareRenderer(surface_);
  if (!renderer_) {
    SDL_FreeSurface(surface_);
    throw std::runtime_error(std::string("cannot create the software renderer: ") + SDL_GetError());
  }
  ImGuiContext* previous = ImGui::GetCurrentContext();
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.DisplaySize = ImVec2(float(width), float(height));
  io.DeltaTime = 1.0f / 60.0f;
  ImGui_ImplSDLRenderer_Init(renderer_);
  painter_ = new PanelPainter(renderer_);
  ImGui::SetCurrentContext(previous ? previous : context_);
}

OffscreenRenderer::~OffscreenRenderer() {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(context_);
  delete painter_;  // frees the face textures while the renderer exists
  ImGui_ImplSDLRenderer_Shutdown();
  ImGui::DestroyContext(context_);
  if (previous != context_) ImGui::SetCurrentContext(previous);
  SDL_DestroyRenderer(renderer_);
  SDL_FreeSurface(surface_);
}

void OffscreenRenderer::render(const gauges::PanelLayout& layout, const gauges::PanelData& data,
                               gauges::UnitSystem units, const AircraftProfile* profile) {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(context_);
  painter_->prepare(layout, 15.0f, true);
  ImGui_ImplSDLRenderer_NewFrame();
  ImGui::NewFrame();
  painter_->paint(ImGui::GetBackgroundDrawList(), layout, data, units, profile);
  finish_frame();
  ImGui::SetCurrentContext(previous);
}

void OffscreenRenderer::finish_frame() {
  ImGui::Render();
  const ImU32 bg = gauges::colour::kPanel;
  SDL_SetRenderDrawColor(renderer_, bg & 0xFF, (bg >> 8) & 0xFF, (bg >> 16) & 0xFF, 255);
  SDL_RenderClear(renderer_);
  ImGui_ImplSDLRenderer_RenderDrawData(ImGui::GetDrawData());
  SDL_RenderFlush(renderer_);
}

void OffscreenRenderer::render_with(float ui_px, const std::function<void(ImDrawList*, ImFont*)>& draw) {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(context_);
  painter_->fonts().ensure(ui_px, ui_px, ui_px, true);
  ImGui_ImplSDLRenderer_NewFrame();
  ImGui::NewFrame();
  ImFont* font = painter_->fonts().ui();
  if (font) ImGui::PushFont(font);
  draw(ImGui::GetBackgroundDrawList(), font);
  if (font) ImGui::PopFont();
  finish_frame();
  ImGui::SetCurrentContext(previous);
}

Image OffscreenRenderer::read() const {
  Image img;
  img.width = width_;
  img.height = height_;
  img.rgb.resize(std::size_t(width_) * std::size_t(height_) * 3);
  SDL_RenderReadPixels(renderer_, nullptr, SDL_PIXELFORMAT_RGB24, img.rgb.data(), width_ * 3);
  return img;
}

bool OffscreenRenderer::write_png(const std::string& path, std::string* error) const {
  return render::write_png(path, read(), error);
}

bool write_png(const std::string& path, const Image& image, std::string* error) {
  errno = 0;
  if (!stbi_write_png(path.c_str(), image.width, image.height, 3, image.rgb.data(), image.width * 3)) {
    if (error) *error = errno ? std::strerror(errno) : "cannot write the PNG";
    return false;
  }
  return true;
}

}  // namespace gyropanel::render
