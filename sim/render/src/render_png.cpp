// write_png with libpng (RGBA8, row 0 at the top, no timestamp chunk, so the
// same pixels always give the same bytes).

#include <png.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "oto/sim/render.hpp"

namespace oto::sim {

void write_png(const std::filesystem::path& path, int width, int height,
               const std::vector<uint8_t>& rgba) {
  const std::string file = path.string();
  if (width <= 0 || height <= 0 ||
      rgba.size() != 4 * static_cast<size_t>(width) * static_cast<size_t>(height))
    throw std::runtime_error(file + ": cannot write PNG: pixel buffer does not match " +
                             std::to_string(width) + "x" + std::to_string(height) + " RGBA");
  std::unique_ptr<FILE, int (*)(FILE*)> fp(std::fopen(file.c_str(), "wb"), &std::fclose);
  if (!fp) throw std::runtime_error(file + ": cannot open for writing");

  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error(file + ": cannot initialise libpng");
  }
  // libpng reports errors by longjmp; nothing with a destructor is created
  // between setjmp and the end of writing.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(file + ": cannot write PNG (libpng error)");
  }
  png_init_io(png, fp.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y)
    png_write_row(png, rgba.data() + 4 * static_cast<size_t>(width) * static_cast<size_t>(y));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(fp.get()) != 0 || std::ferror(fp.get()))
    throw std::runtime_error(file + ": cannot write PNG (I/O error)");
  const int rc = std::fclose(fp.release());
  if (rc != 0) throw std::runtime_error(file + ": cannot write PNG (close failed)");
}

}  // namespace oto::sim
