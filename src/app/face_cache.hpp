#pragma once
// The draw-once part of the seed's technique: each dial face is rendered once into an SDL
// target texture and afterwards only copied; the indicators are drawn over it every frame.
#include <cstdint>
#include <string>
#include <unordered_map>

#include "panel.hpp"

struct SDL_Renderer;
struct SDL_Texture;

namespace gyropanel::app {

class SdlFaceCache final : public gauges::FaceCache {
 public:
  explicit SdlFaceCache(SDL_Renderer* renderer) : renderer_(renderer) {}
  ~SdlFaceCache() override;
  SdlFaceCache(const SdlFaceCache&) = delete;
  SdlFaceCache& operator=(const SdlFaceCache&) = delete;

  void draw_face(ImDrawList* dl, const gauges::Slot& slot, const std::string& key,
                 const FaceDrawer& draw) override;

  // Forget every face (resize, DPI or font change). Textures are freed.
  void clear();
  // Drops faces not used since the last call (after a layout change).
  void sweep_unused();

  std::size_t size() const { return faces_.size(); }
  std::uint64_t renders() const { return renders_; }  // faces drawn (cache misses) so far
  bool enabled = true;  // false: draw every face directly, every frame (for the benchmark)

 private:
  struct Face {
    SDL_Texture* texture = nullptr;
    bool used = true;
  };
  SDL_Renderer* renderer_;
  std::unordered_map<std::string, Face> faces_;
  std::uint64_t renders_ = 0;
};

}  // namespace gyropanel::app
