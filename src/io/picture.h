// Reading pictures (PNG, JPEG, BMP, GIF, TGA, PNM, PSD: what stb_image reads), the one
// reader for every picture the program opens: seeding's and the importer's (as grey,
// seed/grey_image.h) and the renderer's underlay. The header is checked against the
// limits of model/limits.h before a pixel is decoded, so a picture that declares more
// pixels than the limits is refused at once, without a large allocation; truncated JPEG
// and BMP files, which stb_image would fill out with black, are refused too, and so is the
// damage that would mislead stb_image 2.27 (Debian 12's; docs/fuzzing.md): PNG data that
// inflates beyond its rows or chunks longer than the file, JPEG tables it would overrun or
// never gets, PNM numbers it would overflow.
#pragma once

#include "model/document.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace wp {

// 8-bit pixels, row-major from the top row, `channels` bytes each (1 grey, 2 grey and
// alpha, 3 RGB, 4 RGBA).
struct Picture {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> pixels;
};

// What decodePicture checks before it decodes a pixel, alone: that `bytes` are a picture in
// a format this build reads, within the limits, and not damaged in the ways the decoder
// would be misled by (truncated, tables it would overrun, data that inflates beyond the
// header's size). True with its size in pixels; false with decodePicture's sentence in
// `error`, the size untouched.
bool readPictureSize(std::string_view bytes, int& width, int& height, std::string& error);

// Decodes a picture held in memory: as stored (`channels` 0) or converted to 1 to 4
// channels. On failure returns false with one sentence in `error` and leaves `out`
// untouched: empty, not a picture, damaged or truncated, 0x0, or beyond the limits.
bool decodePicture(std::string_view bytes, int channels, Picture& out, std::string& error);

// The same for a file (a regular file only, read up to kMaxImageFileBytes); messages start
// with the file's path.
bool loadPicture(const std::string& path, int channels, Picture& out, std::string& error);

// A picture file's bytes as they are, to be carried inside a painting (sheet.picture):
// PNG or JPEG only, and only a picture that loadPicture would read (it is decoded once, to
// see). On failure returns false with one sentence starting with the path.
bool readEmbeddablePicture(const std::string& path, PictureRef& out, std::string& error);

}  // namespace wp
