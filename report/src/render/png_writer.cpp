#include "mrtsltp/report/render/png_writer.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

#include "mrtsltp/io/atomic_file.hpp"

namespace mrtsltp::report {

namespace {

struct Sink {
  std::vector<std::uint8_t>* out;
  char error[200];
};

void on_error(png_structp png, png_const_charp msg) {
  auto* sink = static_cast<Sink*>(png_get_error_ptr(png));
  std::snprintf(sink->error, sizeof(sink->error), "%s", msg);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

void on_write(png_structp png, png_bytep data, png_size_t length) {
  auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
  try {
    sink->out->insert(sink->out->end(), data, data + length);
  } catch (const std::bad_alloc&) {
    png_error(png, "out of memory");  // longjmps: no C++ exception crosses libpng
  }
}

void on_flush(png_structp) {}

// libpng reports errors by longjmp, which must not skip C++ destructors: this frame holds only
// plain data, and the caller owns the output vector. Returns false with sink->error set on failure.
bool encode_into(const Image& image, int zlib_level, Sink* sink) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, sink, on_error, on_warning);
  if (png == nullptr) {
    std::snprintf(sink->error, sizeof(sink->error), "png_create_write_struct failed");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png)) != 0) {
    if (info == nullptr) {
      std::snprintf(sink->error, sizeof(sink->error), "png_create_info_struct failed");
    }
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, sink, on_write, on_flush);
  png_set_compression_level(png, zlib_level);
  // SUB and UP together compress rendered scenes and flat plots well; trying all five filters on
  // every row (libpng's default) costs time for little gain.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB | PNG_FILTER_UP);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, image.pixel(0, y));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image, int zlib_level) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw std::invalid_argument("encode_png: image is empty or its pixel buffer does not match " +
                                std::to_string(image.width) + "x" + std::to_string(image.height));
  }
  if (zlib_level < 0 || zlib_level > 9) {
    throw std::invalid_argument("encode_png: zlib level must be 0..9, got " +
                                std::to_string(zlib_level));
  }
  std::vector<std::uint8_t> out;
  out.reserve(image.rgb.size() / 4);
  Sink sink{&out, ""};
  if (!encode_into(image, zlib_level, &sink)) {
    throw std::runtime_error(std::string("libpng: ") + sink.error);
  }
  return out;
}

void write_png(const std::string& path, const Image& image, int zlib_level) {
  const std::vector<std::uint8_t> png = encode_png(image, zlib_level);
  io::write_file_atomic(path,
                        std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace mrtsltp::report
