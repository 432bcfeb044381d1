#include "frame_image.h"

#include <algorithm>
#include <cstdint>

namespace keyanim::gl {

// Bottom-up RGBA rows from glReadPixels -> top-down BGR Image.
Image ReadFramebuffer(int w, int h) {
  std::vector<uint8_t> rgba(static_cast<size_t>(w) * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  Image im = Image::Zeros(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        im.at(x, y, c) = rgba[(static_cast<size_t>(h - 1 - y) * w + x) * 4 + (2 - c)];
  return im;
}

void UploadTexture(GLuint tex, const Image& im) {
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const GLenum fmt = im.channels == 1 ? GL_RED : im.channels == 3 ? GL_BGR : GL_BGRA;
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, im.width, im.height, 0, fmt, GL_UNSIGNED_BYTE,
               im.data.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  if (im.channels == 1) {
    const GLint swizzle[] = {GL_RED, GL_RED, GL_RED, GL_ONE};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
  }
}

// Copies `im` (top-down rows) into the bound draw framebuffer's rectangle
// whose top-left corner is (x, y) from the top, scaled to iw x ih: a blit
// needs no shader, and swapping the destination rows flips it upright.
namespace {

void BlitInset(const Image& im, int x, int y, int iw, int ih, int fb_h) {
  Image rgb = im;
  if (im.channels == 1) {  // a blit reads only red from a one-channel texture
    rgb = Image::Zeros(im.width, im.height, 3);
    for (int r = 0; r < im.height; ++r)
      for (int c = 0; c < im.width; ++c)
        for (int k = 0; k < 3; ++k) rgb.at(c, r, k) = im.at(c, r, 0);
  }
  GLuint tex = 0, read = 0;
  glGenTextures(1, &tex);
  UploadTexture(tex, rgb);
  GLint draw = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
  glGenFramebuffers(1, &read);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, read);
  glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
  glBlitFramebuffer(0, 0, rgb.width, rgb.height, x, fb_h - y, x + iw, fb_h - y - ih,
                    GL_COLOR_BUFFER_BIT, GL_LINEAR);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(draw));
  glDeleteFramebuffers(1, &read);
  glDeleteTextures(1, &tex);
}

}  // namespace

void DrawInsets(const std::vector<Image>& images, int w, int h) {
  int y = 8;
  for (const Image& im : images) {
    const int iw = w / 4, ih = iw * im.height / std::max(im.width, 1);
    BlitInset(im, 8, y, iw, ih, h);
    y += ih + 4;
  }
}

}  // namespace keyanim::gl
