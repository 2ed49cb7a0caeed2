#pragma once
// The draw-once part of the seed's technique: each dial face is rendered once into an SDL
// target texture and afterwards only copied; the indicators are drawn over it every frame.
#include <cstdint>
#include <deque>
#include <string>
#include <unordered_map>

#include "gyropanel/gauges/panel.hpp"

struct SDL_Renderer;
struct SDL_Texture;

namespace gyropanel::render {

class SdlFaceCache final : public gauges::FaceCache {
 public:
  explicit SdlFaceCache(SDL_Renderer* renderer) : renderer_(renderer) {}
  ~SdlFaceCache() override;
  SdlFaceCache(const SdlFaceCache&) = delete;
  SdlFaceCache& operator=(const SdlFaceCache&) = delete;

  void draw_face(ImDrawList* dl, const gauges::Slot& slot, const std::string& key, const FaceDrawer& draw) override;

  // Call once per frame before drawing: forgets the previous frame's copy requests.
  void begin_frame() { blits_.clear(); }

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

 public:
  // A face copy queued in the draw list as a callback: SDL_RenderCopy is a plain blit, much
  // cheaper than the two textured triangles of ImDrawList::AddImage on the software renderer.
  struct Blit {
    SDL_Renderer* renderer;
    SDL_Texture* texture;
    int x, y, w, h;
  };

 private:
  void queue_blit(ImDrawList* dl, SDL_Texture* tex, const gauges::Slot& slot);
  std::deque<Blit> blits_;  // stable addresses until the frame is rendered
  SDL_Renderer* renderer_;
  std::unordered_map<std::string, Face> faces_;
  std::uint64_t renders_ = 0;
};

}  // namespace gyropanel::render
