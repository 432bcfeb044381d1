#include "text_stamp.h"

#include <imgui.h>

#include <algorithm>

namespace keyanim::viewer {
namespace {

// The font atlas, built once. An ImFontAtlas needs no ImGui context.
struct Atlas {
  ImFontAtlas atlas;
  ImFont* font = nullptr;
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  Atlas() {
    font = atlas.AddFontDefault();
    atlas.GetTexDataAsAlpha8(&pixels, &width, &height);
  }
};

const Atlas& GetAtlas() {
  static const Atlas* atlas = new Atlas();  // never destroyed: used until exit
  return *atlas;
}

}  // namespace

int TextHeight() { return static_cast<int>(GetAtlas().font->FontSize); }

int StampText(Image& im, int x, int y, const std::string& text, const uint8_t bgr[3]) {
  const Atlas& a = GetAtlas();
  float pen = static_cast<float>(x);
  for (const char ch : text) {
    const ImFontGlyph* g = a.font->FindGlyph(static_cast<ImWchar>(static_cast<unsigned char>(ch)));
    if (g == nullptr) continue;
    const int u0 = static_cast<int>(g->U0 * a.width + 0.5f),
              v0 = static_cast<int>(g->V0 * a.height + 0.5f);
    const int gw = static_cast<int>((g->U1 - g->U0) * a.width + 0.5f);
    const int gh = static_cast<int>((g->V1 - g->V0) * a.height + 0.5f);
    const int ox = static_cast<int>(pen + g->X0), oy = y + static_cast<int>(g->Y0);
    for (int r = 0; r < gh; ++r)
      for (int c = 0; c < gw; ++c) {
        const int px = ox + c, py = oy + r;
        if (px < 0 || py < 0 || px >= im.width || py >= im.height) continue;
        const int cover = a.pixels[(v0 + r) * a.width + u0 + c];
        for (int k = 0; k < 3; ++k)
          im.at(px, py, k) =
              static_cast<uint8_t>((im.at(px, py, k) * (255 - cover) + bgr[k] * cover + 127) / 255);
      }
    pen += g->AdvanceX;
  }
  return static_cast<int>(pen + 0.5f);
}

}  // namespace keyanim::viewer
