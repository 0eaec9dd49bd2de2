#pragma once
// An Image as a cairo image surface (opaque RGB), for the vector writers' embedded 3D views.
// Internal: cairo's types stay inside render/src.

#include <cairo.h>

#include <cstdint>

#include "vleader/render/image.hpp"

namespace vleader::render::detail {

/// A new surface the caller destroys (cairo_surface_destroy); the image's alpha is dropped.
inline cairo_surface_t* cairoImage(const Image& img) {
  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, img.width, img.height);
  cairo_surface_flush(surf);
  unsigned char* data = cairo_image_surface_get_data(surf);
  const int stride = cairo_image_surface_get_stride(surf);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      reinterpret_cast<std::uint32_t*>(data + std::size_t(y) * stride)[x] =
          std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2];
    }
  cairo_surface_mark_dirty(surf);
  return surf;
}

}  // namespace vleader::render::detail
