#include "sim/render/png_writer.h"

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include <unistd.h>
#include <string>
#include <system_error>

#include <png.h>

namespace testbed::sim {
namespace {

// libpng reports errors by longjmp. The functions that call setjmp below keep
// only trivially destructible locals, so jumping out of libpng skips no C++
// destructor; all cleanup lives in RAII objects of their callers.

struct PngError {
  char message[256] = "";
};

void OnPngError(png_structp png, png_const_charp message) {
  auto* error = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(error->message, sizeof(error->message), "%s", message);
  png_longjmp(png, 1);
}

void OnPngWarning(png_structp, png_const_charp) {}  // warnings do not affect output

std::string ErrnoText(int error) {
  return std::error_code(error, std::generic_category()).message();
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

struct WriteStructs {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~WriteStructs() { png_destroy_write_struct(&png, &info); }
};

struct ReadStructs {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~ReadStructs() { png_destroy_read_struct(&png, &info, nullptr); }
};

bool EncodeRgb(png_structp png, png_infop info, std::FILE* file, const Image& image,
               int compression_level) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_compression_level(png, compression_level);
  // One fixed filter: deterministic, much cheaper than libpng's adaptive
  // choice, and "up" suits rendered images (mostly vertically coherent).
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, image.rgb.data() + image.Offset(0, y));
  }
  png_write_end(png, nullptr);
  return true;
}

bool ReadHeader(png_structp png, png_infop info, std::FILE* file, int* width, int* height) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  png_set_expand(png);       // palette -> RGB, low-bit grey -> 8 bit, tRNS -> alpha
  png_set_strip_16(png);     // 16 -> 8 bit
  png_set_strip_alpha(png);  // RGBA -> RGB
  png_set_gray_to_rgb(png);  // grey -> RGB
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  *width = static_cast<int>(png_get_image_width(png, info));
  *height = static_cast<int>(png_get_image_height(png, info));
  return png_get_rowbytes(png, info) == 3 * static_cast<png_size_t>(*width);
}

bool ReadRows(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

}  // namespace

void WritePng(const std::string& path, const Image& image) {
  WritePng(path, image, kPngCompressionLevel);
}

void WritePng(const std::string& path, const Image& image, int compression_level) {
  if (compression_level < 0 || compression_level > 9) {
    throw std::invalid_argument("WritePng(" + path +
                                "): compression level must be in [0, 9], got " +
                                std::to_string(compression_level));
  }
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() !=
          3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
    throw std::invalid_argument("WritePng(" + path + "): image is " + std::to_string(image.width) +
                                "x" + std::to_string(image.height) + " with " +
                                std::to_string(image.rgb.size()) + " bytes; expected " +
                                "positive size and 3 bytes per pixel");
  }
  // Per process: two writers never share a temporary file.
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  FilePtr file(std::fopen(tmp.c_str(), "wb"));
  if (!file) {
    throw std::runtime_error("WritePng: cannot open " + tmp + " for writing: " + ErrnoText(errno));
  }
  auto fail = [&](const std::string& what) {
    file.reset();
    std::remove(tmp.c_str());
    throw std::runtime_error("WritePng: " + what);
  };

  PngError png_error;
  bool encoded = false;
  {
    WriteStructs s;
    s.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &png_error, OnPngError, OnPngWarning);
    if (s.png != nullptr) s.info = png_create_info_struct(s.png);
    if (s.info == nullptr) fail("out of memory creating the libpng writer for " + tmp);
    errno = 0;
    encoded = EncodeRgb(s.png, s.info, file.get(), image, compression_level);
  }
  if (!encoded) {
    const int error = errno;  // a failed fwrite inside libpng leaves errno set
    fail("cannot write " + tmp + ": " + png_error.message +
         (error != 0 ? " (" + ErrnoText(error) + ")" : std::string()));
  }
  if (std::fflush(file.get()) != 0 || std::ferror(file.get()) != 0) {
    fail("cannot write " + tmp + ": " + ErrnoText(errno));
  }
  if (std::fclose(file.release()) != 0) {
    const int error = errno;
    std::remove(tmp.c_str());
    throw std::runtime_error("WritePng: cannot close " + tmp + ": " + ErrnoText(error));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(tmp.c_str());
    throw std::runtime_error("WritePng: cannot rename " + tmp + " to " + path + ": " +
                             ErrnoText(error));
  }
}

Image ReadPng(const std::string& path) {
  FilePtr file(std::fopen(path.c_str(), "rb"));
  if (!file) {
    throw std::runtime_error("ReadPng: cannot open " + path + ": " + ErrnoText(errno));
  }
  png_byte signature[8];
  if (std::fread(signature, 1, sizeof(signature), file.get()) != sizeof(signature) ||
      png_sig_cmp(signature, 0, sizeof(signature)) != 0) {
    throw std::runtime_error("ReadPng: " + path + " is not a PNG file");
  }
  PngError png_error;
  ReadStructs s;
  s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &png_error, OnPngError, OnPngWarning);
  if (s.png != nullptr) s.info = png_create_info_struct(s.png);
  if (s.info == nullptr) throw std::runtime_error("ReadPng: out of memory reading " + path);

  Image image;
  if (!ReadHeader(s.png, s.info, file.get(), &image.width, &image.height)) {
    throw std::runtime_error(
        "ReadPng: cannot read the header of " + path + ": " +
        (png_error.message[0] != '\0' ? png_error.message : "unexpected row format"));
  }
  image.rgb.resize(3 * static_cast<std::size_t>(image.width) *
                   static_cast<std::size_t>(image.height));
  std::unique_ptr<png_bytep[]> rows(new png_bytep[static_cast<std::size_t>(image.height)]);
  for (int y = 0; y < image.height; ++y)
    rows[static_cast<std::size_t>(y)] = image.rgb.data() + image.Offset(0, y);
  if (!ReadRows(s.png, rows.get())) {
    throw std::runtime_error("ReadPng: cannot read " + path + ": " + png_error.message);
  }
  return image;
}

}  // namespace testbed::sim
