// PNG in and out through Debian's libstb-dev headers (stb_image_write, stb_image).
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <string>

#include "core/errors.hpp"
#include "core/file_io.hpp"
#include "render/render.hpp"

namespace pourlab::render {

void write_png(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw RenderError(path + ": no picture to write (empty image)");
  }
  // Encoded in memory, then written through core/file_io.hpp (a temporary file renamed over a
  // regular file only, every write checked), so --snapshot never replaces a FIFO or a symlink
  // and a full disk is an error rather than half a picture.
  std::string png;
  auto append = [](void* out, void* data, int size) {
    static_cast<std::string*>(out)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
  };
  if (stbi_write_png_to_func(append, &png, image.width, image.height, 4, image.rgba.data(), image.width * 4) == 0) {
    throw RenderError(path + ": cannot encode the PNG");
  }
  try {
    write_file_atomically(path, png, "PNG");
  } catch (const WriteError&) {
    throw;  // a full disk: a failure (exit 1), not a bad path
  } catch (const InputError& e) {
    throw RenderError(e.what());  // a path that cannot take a file: refused as before
  }
}

Image read_png(const std::string& path) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (data == nullptr) {
    throw RenderError(path + ": cannot read the PNG (" + stbi_failure_reason() + ")");
  }
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(data, data + static_cast<std::size_t>(w) * h * 4);
  stbi_image_free(data);
  return img;
}

}  // namespace pourlab::render
