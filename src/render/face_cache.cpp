#include "gyropanel/render/face_cache.hpp"

#include <cmath>

#include <SDL.h>
#include <imgui.h>
#include <imgui_impl_sdlrenderer.h>

namespace gyropanel::render {

SdlFaceCache::~SdlFaceCache() { clear(); }

namespace {
void blit_callback(const ImDrawList*, const ImDrawCmd* cmd) {
  const auto* blit = static_cast<const SdlFaceCache::Blit*>(cmd->UserCallbackData);
  // The clip rectangle in force where the face was queued (the backend sets one per command).
  const SDL_Rect clip{int(cmd->ClipRect.x), int(cmd->ClipRect.y), int(cmd->ClipRect.z - cmd->ClipRect.x),
                      int(cmd->ClipRect.w - cmd->ClipRect.y)};
  SDL_RenderSetClipRect(blit->renderer, &clip);
  const SDL_Rect dst{blit->x, blit->y, blit->w, blit->h};
  SDL_RenderCopy(blit->renderer, blit->texture, nullptr, &dst);
}
}  // namespace

void SdlFaceCache::queue_blit(ImDrawList* dl, SDL_Texture* tex, const gauges::Slot& slot) {
  blits_.push_back(Blit{renderer_, tex, int(std::lround(slot.box_min.x)), int(std::lround(slot.box_min.y)),
                        int(std::lround(slot.box_max.x - slot.box_min.x)),
                        int(std::lround(slot.box_max.y - slot.box_min.y))});
  dl->AddCallback(blit_callback, &blits_.back());
}

void SdlFaceCache::clear() {
  for (auto& [key, face] : faces_)
    if (face.texture) SDL_DestroyTexture(face.texture);
  faces_.clear();
}

void SdlFaceCache::sweep_unused() {
  for (auto it = faces_.begin(); it != faces_.end();) {
    if (!it->second.used) {
      if (it->second.texture) SDL_DestroyTexture(it->second.texture);
      it = faces_.erase(it);
    } else {
      it->second.used = false;
      ++it;
    }
  }
}

void SdlFaceCache::draw_face(ImDrawList* dl, const gauges::Slot& slot, const std::string& key, const FaceDrawer& draw) {
  if (!enabled) {
    draw(dl, ImVec2(0, 0));
    return;
  }
  if (auto it = faces_.find(key); it != faces_.end()) {
    it->second.used = true;
    queue_blit(dl, it->second.texture, slot);
    return;
  }
  const int w = int(std::lround(slot.box_max.x - slot.box_min.x));
  const int h = int(std::lround(slot.box_max.y - slot.box_min.y));
  SDL_Texture* tex =
      w > 0 && h > 0 ? SDL_CreateTexture(renderer_, SDL_PIXELFORMAT_ARGB8888, SDL_TEXTUREACCESS_TARGET, w, h) : nullptr;
  if (!tex) {  // no target textures on this renderer: draw the face directly
    draw(dl, ImVec2(0, 0));
    return;
  }
  // Build the face in a draw list of its own, in the texture's coordinates.
  ImDrawList list(ImGui::GetDrawListSharedData());
  list._ResetForNewFrame();
  list.PushTextureID(ImGui::GetIO().Fonts->TexID);
  list.PushClipRect(ImVec2(0, 0), ImVec2(float(w), float(h)));
  draw(&list, ImVec2(-slot.box_min.x, -slot.box_min.y));
  ImDrawList* lists[] = {&list};
  ImDrawData data;
  data.Valid = true;
  data.CmdLists = lists;
  data.CmdListsCount = 1;
  data.TotalVtxCount = list.VtxBuffer.Size;
  data.TotalIdxCount = list.IdxBuffer.Size;
  data.DisplayPos = ImVec2(0, 0);
  data.DisplaySize = ImVec2(float(w), float(h));
  data.FramebufferScale = ImVec2(1, 1);

  SDL_Texture* previous = SDL_GetRenderTarget(renderer_);
  SDL_SetRenderTarget(renderer_, tex);
  const ImU32 bg = gauges::colour::kPanel;
  SDL_SetRenderDrawColor(renderer_, bg & 0xFF, (bg >> 8) & 0xFF, (bg >> 16) & 0xFF, 255);
  SDL_RenderClear(renderer_);
  ImGui_ImplSDLRenderer_RenderDrawData(&data);
  SDL_SetRenderTarget(renderer_, previous);
  // The face fills its box with the panel colour around the dial: an opaque copy is enough.
  SDL_SetTextureBlendMode(tex, SDL_BLENDMODE_NONE);
  ++renders_;
  faces_[key] = Face{tex, true};
  queue_blit(dl, tex, slot);
}

}  // namespace gyropanel::render
