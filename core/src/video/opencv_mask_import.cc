// ReadMask: palette PNGs through libpng (OpenCV would expand the palette to
// colours, losing the indices), everything else through OpenCV.
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "keyanim/video/mask_import.h"
#include "opencv_image.h"

namespace keyanim {

namespace {

namespace fs = std::filesystem;

struct FileCloser {
  void operator()(FILE* f) const { std::fclose(f); }
};

// libpng reports errors by longjmp: each call into it sits in a function
// that holds no C++ object, so nothing is skipped over.
bool ReadHeader(png_structp png, png_infop info, FILE* f) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, f);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  return true;
}

bool ReadIndexRows(png_structp png, png_infop info, png_bytep* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_packing(png);  // 1, 2, 4-bit indices to one byte each
  png_read_update_info(png, info);
  png_read_image(png, rows);
  return true;
}

struct PngReader {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  ~PngReader() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

// A palette PNG's indices as 0 / 255 (non-zero index = animal). An empty
// Image (no error) when the file is not a PNG or has no palette.
Result<Image> ReadPaletteIndices(const std::string& path) {
  std::unique_ptr<FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) return NotFound(path + ": cannot open");
  png_byte sig[8] = {};
  if (std::fread(sig, 1, 8, f.get()) != 8 || png_sig_cmp(sig, 0, 8)) return Image();
  PngReader r;
  if (!r.info) return Internal("libpng: out of memory");
  if (!ReadHeader(r.png, r.info, f.get())) return DataLoss(path + ": not a readable PNG");
  const png_uint_32 w = png_get_image_width(r.png, r.info), h = png_get_image_height(r.png, r.info);
  if (png_get_color_type(r.png, r.info) != PNG_COLOR_TYPE_PALETTE) return Image();
  if (w == 0 || h == 0 || static_cast<uint64_t>(w) * h > (uint64_t{1} << 28))
    return DataLoss(path + ": mask of " + std::to_string(w) + "x" + std::to_string(h) + " pixels");
  Image out = Image::Zeros(static_cast<int>(w), static_cast<int>(h), 1);
  std::vector<png_bytep> rows(h);
  for (png_uint_32 y = 0; y < h; ++y) rows[y] = &out.data[static_cast<size_t>(y) * w];
  if (!ReadIndexRows(r.png, r.info, rows.data())) return DataLoss(path + ": not a readable PNG");
  for (uint8_t& v : out.data) v = v ? 255 : 0;
  return out;
}

}  // namespace

Result<Image> ReadMask(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return NotFound(path + ": no such mask file");
  KEYANIM_ASSIGN_OR_RETURN(Image palette, ReadPaletteIndices(path));
  if (!palette.empty()) return palette;
  const cv::Mat m = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (m.empty()) return DataLoss(path + ": not a readable image");
  const double half = m.depth() == CV_16U ? 32768 : 128;
  std::vector<cv::Mat> ch;
  cv::split(m, ch);
  cv::Mat fg;
  if (ch.size() == 2 || ch.size() == 4) {
    fg = ch.back() >= half;  // alpha
  } else {
    fg = ch[0] >= half;
    for (size_t c = 1; c < ch.size(); ++c) fg |= ch[c] >= half;
  }
  return internal::FromMat(fg);
}

}  // namespace keyanim
