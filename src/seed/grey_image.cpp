#include "seed/grey_image.h"

#include "io/picture.h"

namespace wp {
namespace {

// Rec. 601 luma in integers, rounded: the usual "colour to grey".
std::uint8_t luma(unsigned r, unsigned g, unsigned b) {
  return static_cast<std::uint8_t>((299 * r + 587 * g + 114 * b + 500) / 1000);
}

// Lays a grey value with coverage `alpha` over white paper.
std::uint8_t overWhite(unsigned grey, unsigned alpha) {
  return static_cast<std::uint8_t>((grey * alpha + 255 * (255 - alpha) + 127) / 255);
}

// A picture as stored (1 to 4 channels) as grey.
GreyImage toGrey(const Picture& picture) {
  const int n = picture.channels;
  GreyImage grey;
  grey.width = picture.width;
  grey.height = picture.height;
  const std::size_t count =
      static_cast<std::size_t>(grey.width) * static_cast<std::size_t>(grey.height);
  grey.pixels.resize(count);
  const unsigned char* px = picture.pixels.data();
  for (std::size_t i = 0; i < count; ++i, px += n) {
    switch (n) {
      case 1: grey.pixels[i] = px[0]; break;
      case 2: grey.pixels[i] = overWhite(px[0], px[1]); break;
      case 3: grey.pixels[i] = luma(px[0], px[1], px[2]); break;
      default: grey.pixels[i] = overWhite(luma(px[0], px[1], px[2]), px[3]); break;
    }
  }
  return grey;
}

}  // namespace

bool decodeGreyImage(std::string_view bytes, GreyImage& out, std::string& error) {
  Picture picture;
  if (!decodePicture(bytes, 0, picture, error)) return false;
  out = toGrey(picture);
  return true;
}

bool loadGreyImage(const std::string& path, GreyImage& out, std::string& error) {
  Picture picture;
  if (!loadPicture(path, 0, picture, error)) return false;
  out = toGrey(picture);
  return true;
}

}  // namespace wp
