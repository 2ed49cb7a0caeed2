#pragma once
// Test support for the views (header only, not part of the library): an ImGui context with a
// built font atlas for drawing without a window, geometric probes over an ImDrawList's
// vertices, and a small software rasteriser for pixel probes (no SDL, no GPU). PNGs for a
// person to look at: GYROPANEL_PROBE_PNG_DIR=/tmp/probes.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <imgui.h>
#include <stb_image_write.h>

namespace gyropanel::views::testing {

// An ImGui context inside a frame (NewFrame done), with a standalone draw list to draw into.
class ImGuiHarness {
 public:
  explicit ImGuiHarness(ImVec2 display = ImVec2(1280, 800)) : display_(display) {
    ctx_ = ImGui::CreateContext();
    ImGui::SetCurrentContext(ctx_);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = display;
    io.DeltaTime = 1.0f / 60.0f;
    io.IniFilename = nullptr;
    io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
    unsigned char* px = nullptr;
    io.Fonts->GetTexDataAsRGBA32(&px, &atlas_w_, &atlas_h_);
    atlas_.assign(px, px + std::size_t(atlas_w_) * std::size_t(atlas_h_) * 4);
    io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(std::intptr_t(1)));
    ImGui::NewFrame();
    in_frame_ = true;
  }
  ~ImGuiHarness() {
    if (in_frame_) ImGui::EndFrame();
    list_.reset();
    ImGui::DestroyContext(ctx_);
  }
  ImGuiHarness(const ImGuiHarness&) = delete;
  ImGuiHarness& operator=(const ImGuiHarness&) = delete;

  // A fresh, empty draw list (the previous one is discarded).
  ImDrawList* fresh_list() {
    list_ = std::make_unique<ImDrawList>(ImGui::GetDrawListSharedData());
    list_->_ResetForNewFrame();
    list_->Flags |= ImDrawListFlags_AllowVtxOffset;
    list_->PushTextureID(ImGui::GetIO().Fonts->TexID);
    list_->PushClipRect(ImVec2(0, 0), display_);
    return list_.get();
  }
  // Ends the current frame and starts the next (for widget tests driving the mouse). The
  // input goes in between: EndFrame clears the wheel, NewFrame reads the mouse.
  template <typename Input>
  void next_frame(Input&& input) {
    ImGui::Render();
    input(ImGui::GetIO());
    ImGui::NewFrame();
  }
  void next_frame() {
    next_frame([](ImGuiIO&) {});
  }
  ImVec2 display() const { return display_; }
  const std::vector<unsigned char>& atlas() const { return atlas_; }
  int atlas_width() const { return atlas_w_; }
  int atlas_height() const { return atlas_h_; }

 private:
  ImVec2 display_;
  ImGuiContext* ctx_ = nullptr;
  std::unique_ptr<ImDrawList> list_;
  std::vector<unsigned char> atlas_;
  int atlas_w_ = 0, atlas_h_ = 0;
  bool in_frame_ = false;
};

// ---- Geometric probes -------------------------------------------------------------------

// Vertices drawn in exactly this colour (the anti-aliasing fringe has alpha 0: not included).
inline std::vector<ImVec2> vertices_with(const ImDrawList& dl, ImU32 col) {
  std::vector<ImVec2> out;
  for (const ImDrawVert& v : dl.VtxBuffer)
    if (v.col == col) out.push_back(v.pos);
  return out;
}

struct Box {
  ImVec2 min{1e30f, 1e30f}, max{-1e30f, -1e30f};
  bool empty() const { return min.x > max.x; }
  bool inside(ImVec2 lo, ImVec2 hi, float tol = 0.0f) const {
    return min.x >= lo.x - tol && min.y >= lo.y - tol && max.x <= hi.x + tol && max.y <= hi.y + tol;
  }
};
inline Box bounds(const std::vector<ImVec2>& pts) {
  Box b;
  for (const ImVec2& p : pts) {
    b.min = ImVec2(std::min(b.min.x, p.x), std::min(b.min.y, p.y));
    b.max = ImVec2(std::max(b.max.x, p.x), std::max(b.max.y, p.y));
  }
  return b;
}
// Is any of pts within tol pixels of p?
inline bool any_near(const std::vector<ImVec2>& pts, ImVec2 p, float tol) {
  for (const ImVec2& q : pts)
    if (std::fabs(q.x - p.x) <= tol && std::fabs(q.y - p.y) <= tol) return true;
  return false;
}

// ---- Software rasteriser ----------------------------------------------------------------

struct Rgba {
  int r = 0, g = 0, b = 0, a = 0;
};

struct Raster {
  int width = 0, height = 0;
  std::vector<float> rgb;  // linear blend buffer, 3 floats a pixel, 0 ... 255
  Rgba at(int x, int y) const {
    if (x < 0 || y < 0 || x >= width || y >= height) return {};
    const float* p = &rgb[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3];
    return {int(std::lround(p[0])), int(std::lround(p[1])), int(std::lround(p[2])), 255};
  }
  // Pixels in [x0, x1) x [y0, y1) within tol of a colour.
  int count(int x0, int y0, int x1, int y1, ImU32 col, int tol = 40) const {
    const ImVec4 c = ImGui::ColorConvertU32ToFloat4(col);
    int n = 0;
    for (int y = std::max(0, y0); y < std::min(height, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(width, x1); ++x) {
        const Rgba p = at(x, y);
        if (std::abs(p.r - int(c.x * 255)) <= tol && std::abs(p.g - int(c.y * 255)) <= tol &&
            std::abs(p.b - int(c.z * 255)) <= tol)
          ++n;
      }
    return n;
  }
  bool write_png(const std::string& path) const {
    std::vector<unsigned char> out(std::size_t(width) * std::size_t(height) * 3);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = (unsigned char)std::clamp(std::lround(rgb[i]), 0L, 255L);
    return stbi_write_png(path.c_str(), width, height, 3, out.data(), width * 3) != 0;
  }
};

// Fills every triangle of dl (vertex colours interpolated, times the font atlas's alpha at
// the interpolated uv), blended over the background, inside each command's clip rectangle.
inline Raster rasterize(const ImDrawList& dl, const ImGuiHarness& h, ImU32 background = IM_COL32(0, 0, 0, 255)) {
  Raster r;
  r.width = int(h.display().x);
  r.height = int(h.display().y);
  const ImVec4 bg = ImGui::ColorConvertU32ToFloat4(background);
  r.rgb.resize(std::size_t(r.width) * std::size_t(r.height) * 3);
  for (std::size_t i = 0; i < r.rgb.size(); i += 3) {
    r.rgb[i] = bg.x * 255;
    r.rgb[i + 1] = bg.y * 255;
    r.rgb[i + 2] = bg.z * 255;
  }
  const auto& atlas = h.atlas();
  // Bilinear, as ImGui expects of a renderer (its anti-aliased thin lines are textured).
  auto texel = [&](int x, int y) {
    x = std::clamp(x, 0, h.atlas_width() - 1);
    y = std::clamp(y, 0, h.atlas_height() - 1);
    return float(atlas[(std::size_t(y) * std::size_t(h.atlas_width()) + std::size_t(x)) * 4 + 3]) / 255.0f;
  };
  auto tex_alpha = [&](float u, float v) {
    const float fx = u * float(h.atlas_width()) - 0.5f, fy = v * float(h.atlas_height()) - 0.5f;
    const int x = int(std::floor(fx)), y = int(std::floor(fy));
    const float ax = fx - float(x), ay = fy - float(y);
    return (texel(x, y) * (1 - ax) + texel(x + 1, y) * ax) * (1 - ay) +
           (texel(x, y + 1) * (1 - ax) + texel(x + 1, y + 1) * ax) * ay;
  };
  for (const ImDrawCmd& cmd : dl.CmdBuffer) {
    if (cmd.UserCallback || cmd.ElemCount == 0) continue;
    const int cx0 = std::max(0, int(std::floor(cmd.ClipRect.x))), cy0 = std::max(0, int(std::floor(cmd.ClipRect.y)));
    const int cx1 = std::min(r.width, int(std::ceil(cmd.ClipRect.z))),
              cy1 = std::min(r.height, int(std::ceil(cmd.ClipRect.w)));
    for (unsigned e = 0; e + 2 < cmd.ElemCount; e += 3) {
      const ImDrawVert* v[3];
      for (int k = 0; k < 3; ++k)
        v[k] = &dl.VtxBuffer[int(cmd.VtxOffset + dl.IdxBuffer[int(cmd.IdxOffset + e + unsigned(k))])];
      // Doubles and a small tolerance: long thin triangles (grid lines) have pixel centres on
      // their shared diagonal, which float rounding would leave in neither triangle.
      const double area = double(v[1]->pos.x - v[0]->pos.x) * double(v[2]->pos.y - v[0]->pos.y) -
                          double(v[2]->pos.x - v[0]->pos.x) * double(v[1]->pos.y - v[0]->pos.y);
      if (std::fabs(area) < 1e-9) continue;
      const int x0 = std::max(cx0, int(std::floor(std::min({v[0]->pos.x, v[1]->pos.x, v[2]->pos.x}))));
      const int x1 = std::min(cx1, int(std::ceil(std::max({v[0]->pos.x, v[1]->pos.x, v[2]->pos.x}))));
      const int y0 = std::max(cy0, int(std::floor(std::min({v[0]->pos.y, v[1]->pos.y, v[2]->pos.y}))));
      const int y1 = std::min(cy1, int(std::ceil(std::max({v[0]->pos.y, v[1]->pos.y, v[2]->pos.y}))));
      ImVec4 c[3];
      for (int k = 0; k < 3; ++k) c[k] = ImGui::ColorConvertU32ToFloat4(v[k]->col);
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          const double px = x + 0.5, py = y + 0.5;
          auto edge = [&](const ImDrawVert* a, const ImDrawVert* b) {
            return (double(b->pos.x) - a->pos.x) * (py - a->pos.y) - (px - a->pos.x) * (double(b->pos.y) - a->pos.y);
          };
          const double e0 = edge(v[1], v[2]) / area, e1 = edge(v[2], v[0]) / area, e2 = edge(v[0], v[1]) / area;
          if (e0 < -1e-7 || e1 < -1e-7 || e2 < -1e-7) continue;
          const float w0 = float(e0), w1 = float(e1), w2 = float(e2);
          const float u = w0 * v[0]->uv.x + w1 * v[1]->uv.x + w2 * v[2]->uv.x;
          const float t = w0 * v[0]->uv.y + w1 * v[1]->uv.y + w2 * v[2]->uv.y;
          const float a = (w0 * c[0].w + w1 * c[1].w + w2 * c[2].w) * tex_alpha(u, t);
          float* d = &r.rgb[(std::size_t(y) * std::size_t(r.width) + std::size_t(x)) * 3];
          d[0] = d[0] * (1 - a) + (w0 * c[0].x + w1 * c[1].x + w2 * c[2].x) * 255 * a;
          d[1] = d[1] * (1 - a) + (w0 * c[0].y + w1 * c[1].y + w2 * c[2].y) * 255 * a;
          d[2] = d[2] * (1 - a) + (w0 * c[0].z + w1 * c[1].z + w2 * c[2].z) * 255 * a;
        }
    }
  }
  return r;
}

// Keeps the picture when GYROPANEL_PROBE_PNG_DIR is set.
inline void keep_png(const Raster& r, const std::string& name) {
  if (const char* dir = std::getenv("GYROPANEL_PROBE_PNG_DIR")) r.write_png(std::string(dir) + "/" + name + ".png");
}

}  // namespace gyropanel::views::testing
