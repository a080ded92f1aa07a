#include "io/picture.h"

#include "io/atomic_file.h"
#include "model/limits.h"

#include <stb/stb_image.h>

#include <cstdlib>
#include <memory>

namespace wp {
namespace {

// stb_image pads a JPEG that ends early with zeros and reports success, so a truncated
// file would seed from half a picture. Its end-of-image marker (FF D9) cannot occur inside
// the entropy-coded data (FF is stuffed there), so a whole file has one near its end.
bool jpegHasEnd(std::string_view bytes) {
  const std::size_t tail = bytes.size() < 4096 ? bytes.size() : 4096;
  return bytes.substr(bytes.size() - tail).find("\xFF\xD9") != std::string_view::npos;
}

// stb's own words for why it failed, never null.
std::string stbReason() {
  const char* r = stbi_failure_reason();
  return r ? r : "unknown reason";
}

std::uint32_t littleEndian(std::string_view b, std::size_t at, int bytes) {
  std::uint32_t v = 0;
  for (int i = bytes - 1; i >= 0; --i)
    v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(i)]);
  return v;
}

// stb_image reads a BMP that ends early as if the missing rows were black. An uncompressed
// BMP says where its pixels start and how big they are, so a short one can be told.
bool bmpIsShort(std::string_view b) {
  if (b.size() < 30 || b[0] != 'B' || b[1] != 'M') return false;
  const std::uint64_t start = littleEndian(b, 10, 4);
  const std::uint32_t header = littleEndian(b, 14, 4);
  std::uint64_t width = 0, height = 0, bits = 0, compression = 0;
  if (header == 12) {  // OS/2
    width = littleEndian(b, 18, 2);
    height = littleEndian(b, 20, 2);
    bits = littleEndian(b, 24, 2);
  } else if (header >= 40 && b.size() >= 34) {
    width = static_cast<std::uint64_t>(std::abs(static_cast<std::int32_t>(littleEndian(b, 18, 4))));
    height =
        static_cast<std::uint64_t>(std::abs(static_cast<std::int32_t>(littleEndian(b, 22, 4))));
    bits = littleEndian(b, 28, 2);
    compression = littleEndian(b, 30, 4);
  } else {
    return false;
  }
  if (compression != 0 && compression != 3) return false;  // run-length coded: no fixed size
  const std::uint64_t rowBytes = (width * bits + 31) / 32 * 4;
  return b.size() < start + rowBytes * height;
}

struct StbFree {
  void operator()(unsigned char* p) const { stbi_image_free(p); }
};

}  // namespace

bool decodePicture(std::string_view bytes, int channels, Picture& out, std::string& error) {
  if (bytes.empty()) {
    error = "not an image: the file is empty";
    return false;
  }
  if (bytes.size() > static_cast<std::size_t>(INT32_MAX)) {
    error = "the image file is too large";
    return false;
  }
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int length = static_cast<int>(bytes.size());
  int width = 0, height = 0, stored = 0;
  if (!stbi_info_from_memory(data, length, &width, &height, &stored)) {
    error = "not an image in a format this build reads (PNG, JPEG, BMP, GIF, TGA, PNM, PSD): " +
            stbReason();
    return false;
  }
  if (width <= 0 || height <= 0) {
    error = "the image is " + std::to_string(width) + "x" + std::to_string(height) +
            " pixels: it has no pixels";
    return false;
  }
  if (width > kMaxImageSide || height > kMaxImageSide ||
      std::int64_t{width} * height > kMaxImagePixels) {
    error = "the image is " + std::to_string(width) + "x" + std::to_string(height) +
            " pixels, larger than the limit of " + std::to_string(kMaxImageSide) +
            " pixels a side and " + std::to_string(kMaxImagePixels / 1'000'000) + " megapixels";
    return false;
  }
  if (pictureFileType(bytes) == "jpeg" && !jpegHasEnd(bytes)) {
    error = "the JPEG image is truncated: it has no end-of-image marker";
    return false;
  }
  if (bmpIsShort(bytes)) {
    error = "the BMP image is truncated: it holds fewer pixels than its header says";
    return false;
  }
  int w = 0, h = 0, n = 0;
  const std::unique_ptr<unsigned char, StbFree> decoded(
      stbi_load_from_memory(data, length, &w, &h, &n, channels));
  if (!decoded) {
    error = "the image is damaged or truncated: " + stbReason();
    return false;
  }
  if (w != width || h != height || n < 1 || n > 4) {
    error = "the image is damaged: its header and its pixels disagree";
    return false;
  }
  Picture picture;
  picture.width = w;
  picture.height = h;
  picture.channels = channels == 0 ? n : channels;
  const unsigned char* px = decoded.get();
  picture.pixels.assign(px, px + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) *
                                     static_cast<std::size_t>(picture.channels));
  out = std::move(picture);
  return true;
}

bool readEmbeddablePicture(const std::string& path, PictureRef& out, std::string& error) {
  std::string bytes;
  if (!readFile(path, kMaxImageFileBytes, bytes, error)) return false;
  const std::string_view type = pictureFileType(bytes);
  if (type.empty()) {
    error = path +
            ": only PNG and JPEG pictures can be carried inside a painting (this one "
            "stays linked)";
    return false;
  }
  Picture shown;
  if (!decodePicture(bytes, 0, shown, error)) {
    error = path + ": " + error;
    return false;
  }
  out = carryPicture(type, std::move(bytes));
  return true;
}

bool loadPicture(const std::string& path, int channels, Picture& out, std::string& error) {
  std::string bytes;
  if (!readFile(path, kMaxImageFileBytes, bytes, error)) return false;
  if (!decodePicture(bytes, channels, out, error)) {
    error = path + ": " + error;
    return false;
  }
  return true;
}

}  // namespace wp
