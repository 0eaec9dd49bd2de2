#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "vleader/common/atomic_file.hpp"
#include "vleader/common/input_error.hpp"
#include "vleader/render/image.hpp"

namespace vleader::render {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};

// A write that fails (a full disk, a file-size limit) is an output that cannot be written, named
// like every other (docs/outputs.md), not an internal error.
[[noreturn]] void writeFailed(const std::string& path, int err) {
  throw InputError({path, "", 0, 0}, std::string("write failed (") + (err ? std::strerror(err) : "is the disk full?") +
                                         ")");
}

// libpng's default handler prints its own line before the jump; the message above says it all.
void quietPngError(png_structp png, png_const_charp) { png_longjmp(png, 1); }

}  // namespace

void writePng(const Image& image, const std::string& path) {
  // Temporary name + rename (docs/outputs.md): an interrupted write never leaves a truncated PNG.
  const AtomicTarget target = prepareAtomicWrite(path);
  const std::string& tmp = target.temporary;
  {
    std::unique_ptr<std::FILE, FileCloser> f(std::fopen(tmp.c_str(), "wb"));
    if (!f) writeFailed(path, errno);
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, quietPngError, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) {
      png_destroy_write_struct(&png, &info);
      throw std::runtime_error("libpng initialisation failed");
    }
    std::vector<png_byte> row(std::size_t(image.width) * 3);
    if (setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      const int err = std::ferror(f.get()) ? errno : 0;
      f.reset();
      std::remove(tmp.c_str());
      writeFailed(path, err);
    }
    png_init_io(png, f.get());
    // Fixed settings: the file depends only on the pixels. Level 3 with the "up"/"sub" filters is
    // much faster than the default on figure-like images and barely larger.
    png_set_compression_level(png, 3);
    png_set_filter(png, 0, PNG_FILTER_SUB | PNG_FILTER_UP);
    png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y) {
      const std::uint8_t* src = image.pixel(0, y);
      for (int x = 0; x < image.width; ++x) {
        row[std::size_t(x) * 3 + 0] = src[x * 4 + 0];
        row[std::size_t(x) * 3 + 1] = src[x * 4 + 1];
        row[std::size_t(x) * 3 + 2] = src[x * 4 + 2];
      }
      png_write_row(png, row.data());
    }
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (std::fflush(f.get()) != 0 || std::fclose(f.release()) != 0) {
      const int err = errno;
      f.reset();
      std::remove(tmp.c_str());
      writeFailed(path, err);
    }
  }
  commitAtomicWrite(target);
}

Image readPng(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) throw InputError({path, "", 0, 0}, "cannot open PNG file");
  png_byte sig[8];
  if (std::fread(sig, 1, 8, f.get()) != 8 || png_sig_cmp(sig, 0, 8) != 0)
    throw InputError({path, "", 0, 0}, "not a PNG file");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error("libpng initialisation failed");
  }
  Image image;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError({path, "", 0, 0}, "corrupt PNG file");
  }
  png_init_io(png, f.get());
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  const int w = int(png_get_image_width(png, info)), h = int(png_get_image_height(png, info));
  const int type = png_get_color_type(png, info);
  if (png_get_bit_depth(png, info) == 16) png_set_strip_16(png);
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  if (png_get_bit_depth(png, info) < 8) png_set_expand(png);
  if (!(type & PNG_COLOR_MASK_ALPHA)) png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  image = Image(w, h);
  std::vector<png_bytep> rows(h);
  for (int y = 0; y < h; ++y) rows[y] = image.pixel(0, y);
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

}  // namespace vleader::render
