// Moving images between the viewer's framebuffers and core Images: the
// screenshot read-back, the inset textures and the headless insets.
// Private to viewer/.
#pragma once

#include <glad/gl.h>

#include <vector>

#include "keyanim/video/image.h"

namespace keyanim::gl {

// The bound read framebuffer's w x h pixels as a top-down BGR Image.
Image ReadFramebuffer(int w, int h);
// Uploads `im` (1, 3 or 4 channels, BGR order) into texture `tex`.
void UploadTexture(GLuint tex, const Image& im);
// `images` drawn as insets stacked at the top left of the bound draw
// framebuffer (w x h), each scaled to a quarter of its width.
void DrawInsets(const std::vector<Image>& images, int w, int h);

}  // namespace keyanim::gl
