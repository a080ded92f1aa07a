#include "io/picture.h"

#include "io/atomic_file.h"
#include "model/limits.h"

#include <stb/stb_image.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace wp {
namespace {

// stb_image pads a JPEG that ends early with zeros and reports success, so a truncated
// file would seed from half a picture. Its end-of-image marker (FF D9) cannot occur inside
// the entropy-coded data (FF is stuffed there), so a whole file has one near its end.
bool jpegHasEnd(std::string_view bytes) {
  const std::size_t tail = bytes.size() < 4096 ? bytes.size() : 4096;
  return bytes.substr(bytes.size() - tail).find("\xFF\xD9") != std::string_view::npos;
}

// stb's own words for why it failed, never null. Some carry bytes of the file (an unknown
// PNG chunk's name): anything but printable ASCII becomes '?', so that a message stays one
// line of text whatever the file holds.
std::string stbReason() {
  const char* r = stbi_failure_reason();
  std::string reason = r ? r : "unknown reason";
  for (char& c : reason)
    if (c < ' ' || c > '~') c = '?';
  return reason;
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

std::uint32_t bigEndian(std::string_view b, std::size_t at, int bytes) {
  std::uint32_t v = 0;
  for (int i = 0; i < bytes; ++i)
    v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(i)]);
  return v;
}

// What stb_image takes for a JPEG: fill bytes (FF), then the start-of-image marker.
bool looksLikeJpeg(std::string_view b) {
  std::size_t i = 0;
  while (i < b.size() && b[i] == '\xFF') ++i;
  return i > 0 && i < b.size() && b[i] == '\xD8';
}

// A progressive JPEG is drawn in scans, each a pass over the whole picture; encoders write
// about ten (libjpeg's default script for colour), but nothing in the format stops a small
// file from repeating them without end, each costing as much time as the first.
constexpr int kMaxJpegScans = 100;

// The JPEG's markers, walked as stb_image walks them (bytes between segments and the
// entropy-coded data skipped, up to the end-of-image marker), before stb_image sees them.
// stb_image 2.27 (Debian 12's) writes past the end of its tables when a Huffman table
// declares more than 256 codes (2.28 refuses it); and it decodes a scan with whatever its
// memory held where the scan's Huffman or quantization tables were never defined, so that
// the same file may decode one time and not the next. The scans are counted too. On a
// problem, jpegIsSafe returns false with one sentence in `error`; what stb_image refuses
// anyway (a malformed segment, a scan before the frame) is left to it.
class JpegMarkers {
 public:
  JpegMarkers(std::string_view b, std::string& error) : b_(b), error_(error) {}
  bool safe();

 private:
  // What reading one segment found: go on to the next, stop and leave the file to
  // stb_image (a malformed segment it refuses anyway), or refuse it (why in error_).
  enum class Found { Next, LeaveToStb, Refused };
  struct Component {
    unsigned id, table;
    std::uint64_t laid = 0;  // progressive: the coefficients a first scan has laid, by bit
  };

  unsigned byte(std::size_t i) const {  // zero past the end, as stb_image reads
    return i < b_.size() ? static_cast<unsigned char>(b_[i]) : 0u;
  }
  Found refuse(std::string why) {
    error_ = std::move(why);
    return Found::Refused;
  }
  Found segment(unsigned marker, std::size_t at, std::size_t length);
  Found quantizationTables(std::size_t at, std::size_t length);
  Found huffmanTables(std::size_t at, std::size_t length);
  void frameHeader(unsigned marker, std::size_t at);
  Found scan(std::size_t at);
  Found scanComponent(std::size_t at, unsigned first, unsigned last, unsigned high);

  std::string_view b_;
  std::string& error_;
  std::array<bool, 4> quantization_{}, dc_{}, ac_{};  // the tables defined so far
  std::vector<Component> frame_;
  bool progressive_ = false;
  int scans_ = 0;
};

bool JpegMarkers::safe() {
  const std::size_t n = b_.size();
  std::size_t i = 0;
  while (byte(i) == 0xFF) ++i;
  ++i;  // the start of image
  while (i < n) {
    if (byte(i) != 0xFF) {  // junk, or entropy-coded data
      ++i;
      continue;
    }
    while (i < n && byte(i) == 0xFF) ++i;
    const unsigned marker = byte(i++);
    if (marker == 0xD9) break;  // end of image
    // No segment: a stuffed zero in the coded data, a restart, TEM, start of image.
    if (marker == 0x00 || (marker >= 0xD0 && marker <= 0xD8) || marker == 0x01) continue;
    if (i + 2 > n) break;
    const std::size_t length = bigEndian(b_, i, 2), at = i + 2;
    i += length;
    const Found found = segment(marker, at, length);
    if (found != Found::Next) return found == Found::LeaveToStb;
  }
  return true;
}

JpegMarkers::Found JpegMarkers::segment(unsigned marker, std::size_t at, std::size_t length) {
  if (marker == 0xDB) return quantizationTables(at, length);
  if (marker == 0xC4) return huffmanTables(at, length);
  if (marker >= 0xC0 && marker <= 0xC2) frameHeader(marker, at);
  if (marker == 0xDA) return scan(at);
  return Found::Next;
}

// Each table: its precision and slot, then 64 values.
JpegMarkers::Found JpegMarkers::quantizationTables(std::size_t at, std::size_t length) {
  for (std::size_t t = at; t < at + length - 2;) {
    const unsigned q = byte(t);
    if (q >> 4 > 1 || (q & 15) > 3) return Found::LeaveToStb;
    quantization_[q & 15] = true;
    t += (q >> 4) ? 129 : 65;
  }
  return Found::Next;
}

// Each table: its class and slot, 16 counts, then the values.
JpegMarkers::Found JpegMarkers::huffmanTables(std::size_t at, std::size_t length) {
  for (std::size_t t = at; t < at + length - 2;) {
    const unsigned q = byte(t);
    if (q >> 4 > 1 || (q & 15) > 3) return Found::LeaveToStb;
    unsigned codes = 0;
    for (std::size_t k = 1; k <= 16; ++k) codes += byte(t + k);
    if (codes > 256)
      return refuse("the JPEG image is damaged: a Huffman table has more than 256 codes");
    ((q >> 4) ? ac_ : dc_)[q & 15] = true;
    t += 17 + codes;
  }
  return Found::Next;
}

// The frame: whether it is progressive, and its components.
void JpegMarkers::frameHeader(unsigned marker, std::size_t at) {
  progressive_ = marker == 0xC2;
  frame_.clear();
  for (std::size_t k = 0; k < byte(at + 5); ++k)
    frame_.push_back({byte(at + 6 + 3 * k), byte(at + 8 + 3 * k), 0});
}

// A scan: its components, the tables each uses, and which coefficients it holds.
JpegMarkers::Found JpegMarkers::scan(std::size_t at) {
  if (++scans_ > kMaxJpegScans)
    return refuse("the JPEG image has more than " + std::to_string(kMaxJpegScans) +
                  " scans, which no encoder writes");
  const std::size_t count = byte(at);
  const unsigned first = byte(at + 1 + 2 * count), last = byte(at + 2 + 2 * count);
  const unsigned high = byte(at + 3 + 2 * count) >> 4;
  // A progressive scan holds the DC coefficients alone (0 to 0) or one component's AC
  // coefficients (a range within 1 to 63), and refines (a high bit not 0) only what an
  // earlier scan of that component laid: stb_image 2.27 refines whatever its memory held
  // there, so that the picture decodes one time and not the next.
  if (progressive_ &&
      ((first == 0 && last != 0) || (first > 0 && (count != 1 || last < first || last > 63))))
    return refuse("the JPEG image is damaged: a progressive scan's coefficients are out of order");
  for (std::size_t k = 0; k < count; ++k) {
    const Found found = scanComponent(at + 1 + 2 * k, first, last, high);
    if (found != Found::Next) return found;
  }
  return Found::Next;
}

// One of a scan's components (its id and tables at `at`), coefficients first to last.
JpegMarkers::Found JpegMarkers::scanComponent(std::size_t at, unsigned first, unsigned last,
                                              unsigned high) {
  const unsigned id = byte(at), tables = byte(at + 1);
  const auto c =
      std::find_if(frame_.begin(), frame_.end(), [id](const Component& f) { return f.id == id; });
  if (c == frame_.end() || c->table > 3 || tables >> 4 > 3 || (tables & 15) > 3)
    return Found::LeaveToStb;
  // A progressive scan of DC coefficients reads the DC table (a refinement none), one of AC
  // coefficients the AC table; any other scan both.
  const bool usesDc = !progressive_ || (first == 0 && high == 0);
  const bool usesAc = !progressive_ || first > 0;
  if (!quantization_[c->table] || (usesDc && !dc_[tables >> 4]) || (usesAc && !ac_[tables & 15]))
    return refuse("the JPEG image is damaged: a scan uses a table that was never defined");
  if (progressive_) {
    std::uint64_t& laid = c->laid;  // the coefficients a first scan has laid
    const std::uint64_t range = ((~std::uint64_t{0}) >> (63 - last)) >> first << first;
    if (high == 0)
      laid |= range;
    else if ((laid & range) != range)
      return refuse("the JPEG image is damaged: a scan refines coefficients never laid");
  }
  return Found::Next;
}

bool jpegIsSafe(std::string_view b, std::string& error) {
  return JpegMarkers(b, error).safe();
}

// A binary PGM or PPM's header, read as stb_image 2.27 reads it (whitespace and comments,
// then digits, three times), which it does into an int without a check, so that a long
// number overflows (undefined behaviour; 2.28 refuses it); and it reads the pixels without
// a check that they are there, leaving the rest of its buffer as it was (whatever that
// memory held). So both are checked here.
struct PnmHeader {
  std::array<std::int64_t, 3> number{};  // width, height, largest value
  bool tooLong = false;                  // a number beyond an int
  std::size_t pixels = 0;                // where the pixels start
};

std::optional<PnmHeader> readPnmHeader(std::string_view b) {
  if (b.size() < 2 || b[0] != 'P' || (b[1] != '5' && b[1] != '6')) return std::nullopt;
  auto space = [](char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
  };
  PnmHeader h;
  std::size_t i = 2;
  for (std::int64_t& value : h.number) {
    for (;;) {
      while (i < b.size() && space(b[i])) ++i;
      if (i >= b.size() || b[i] != '#') break;
      while (i < b.size() && b[i] != '\n' && b[i] != '\r') ++i;
    }
    for (; i < b.size() && b[i] >= '0' && b[i] <= '9'; ++i) {
      value = value * 10 + (b[i] - '0');
      if (value > INT32_MAX) {
        h.tooLong = true;
        return h;
      }
    }
  }
  h.pixels = i + 1;  // after the one whitespace that ends the header
  return h;
}

bool pnmIsShort(std::string_view b, const PnmHeader& h) {
  const std::uint64_t samples = (b[1] == '6' ? 3 : 1) * (h.number[2] > 255 ? 2 : 1);
  return b.size() < h.pixels + static_cast<std::uint64_t>(h.number[0] * h.number[1]) * samples;
}

// The size of a PNG's pixels as stored, filter bytes included (stb_image's reckoning), for
// `bits` bits a pixel; Adam7 interlacing stores seven smaller pictures.
std::uint64_t pngRawBytes(std::uint64_t width, std::uint64_t height, std::uint64_t bits,
                          bool interlaced) {
  auto rows = [bits](std::uint64_t w, std::uint64_t h) {
    return w == 0 || h == 0 ? 0 : h * (1 + (w * bits + 7) / 8);
  };
  if (!interlaced) return rows(width, height);
  constexpr std::array<std::uint64_t, 7> x0 = {0, 4, 0, 2, 0, 1, 0}, y0 = {0, 0, 4, 0, 2, 0, 1},
                                         dx = {8, 8, 4, 4, 2, 2, 1}, dy = {8, 8, 8, 4, 4, 2, 2};
  std::uint64_t total = 0;
  for (std::size_t p = 0; p < 7; ++p) {
    if (width <= x0[p] || height <= y0[p]) continue;
    total += rows((width - x0[p] + dx[p] - 1) / dx[p], (height - y0[p] + dy[p] - 1) / dy[p]);
  }
  return total;
}

// Bytes that a PNG's data may inflate to beyond its rows, let be.
constexpr std::uint64_t kPngSlack = 65536;

// stb_image reads a PNG's IDAT chunks whole before it looks at a pixel, growing a buffer to
// each one's declared length (gigabytes, for a file of a hundred bytes that says so), and
// inflates their data to whatever size it comes to, whatever the header says: a few
// megabytes of zeros inflate to gigabytes. So the chunks are walked first: each must fit
// in the file, and the data is inflated here, into a small buffer that is thrown away, to
// see that it holds no more than the header's rows (and that it is deflate data at all).
// On a problem, returns false with one sentence in `error`; what stb_image refuses anyway
// (a PNG without IHDR, of an unknown kind) is left to it.
bool pngIsSafe(std::string_view b, std::string& error) {
  std::size_t at = 8;
  bool apple = false;  // Apple's CgBI PNGs: deflate data without zlib's header
  std::uint64_t limit = 0;
  z_stream z{};
  bool inflating = false, ended = false;
  std::array<unsigned char, 1 << 16> scratch;
  struct End {
    z_stream* z;
    bool* on;
    ~End() {
      if (*on) inflateEnd(z);
    }
  } end{&z, &inflating};
  while (at + 8 <= b.size()) {
    const std::uint64_t length = bigEndian(b, at, 4);
    const std::string_view type = b.substr(at + 4, 4);
    at += 8;
    if (length > b.size() - at) {
      error = "the PNG image is truncated: a chunk runs past the end of the file";
      return false;
    }
    const std::string_view data = b.substr(at, static_cast<std::size_t>(length));
    at += static_cast<std::size_t>(length) + 4;  // and the CRC
    if (type == "CgBI") apple = true;
    if (type == "IHDR" && length >= 13 && limit == 0) {
      static constexpr std::array<int, 7> kChannels = {1, 0, 3, 1, 2, 0, 4};  // by colour type
      const unsigned colour = static_cast<unsigned char>(data[9]);
      if (colour >= kChannels.size() || kChannels[colour] == 0) return true;
      const std::uint64_t bits =
          static_cast<std::uint64_t>(kChannels[colour]) * static_cast<unsigned char>(data[8]);
      limit = pngRawBytes(bigEndian(data, 0, 4), bigEndian(data, 4, 4), bits, data[12] != 0);
    }
    if (type == "IEND") break;
    if (type != "IDAT" || ended) continue;
    if (limit == 0) return true;  // no usable IHDR first: stb_image refuses it
    std::string_view in = data;
    if (!inflating) {
      // zlib's two-byte header is skipped, so that its checks are stb_image's alone.
      if (!apple && in.size() < 2) return true;
      if (!apple) in.remove_prefix(2);
      if (inflateInit2(&z, -15) != Z_OK) return true;
      inflating = true;
    }
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));  // NOLINT: zlib's API
    z.avail_in = static_cast<uInt>(in.size());
    while (z.avail_in > 0 && !ended) {
      z.next_out = scratch.data();
      z.avail_out = static_cast<uInt>(scratch.size());
      const int r = inflate(&z, Z_NO_FLUSH);
      if (z.total_out > limit + kPngSlack) {
        error =
            "the PNG image is damaged: its compressed pixels inflate to more than its "
            "size says (a decompression bomb)";
        return false;
      }
      if (r == Z_STREAM_END) {
        ended = true;
      } else if (r == Z_BUF_ERROR) {
        break;  // no progress possible: the chunk is used up
      } else if (r != Z_OK) {
        error = "the PNG image is damaged: its compressed pixels are not valid deflate data";
        return false;
      }
    }
  }
  return true;
}

// A PNG's bytes without its empty IDAT chunks, when it has any (nullopt otherwise). They
// hold no data, and a PNG may have them, but stb_image 2.27 copies an empty first one into
// its data buffer before it has one, a memcpy to a null pointer (found by fuzzing): the
// copy it gets instead reads the same. Chunks that run past the end are left as they are.
std::optional<std::string> pngWithoutEmptyData(std::string_view b) {
  std::vector<std::pair<std::size_t, std::size_t>> empty;  // [from, to) of each
  for (std::size_t at = 8; at + 12 <= b.size();) {
    const std::uint64_t length = bigEndian(b, at, 4);
    if (length > b.size() - at - 12) break;
    if (length == 0 && b.substr(at + 4, 4) == "IDAT") empty.emplace_back(at, at + 12);
    at += 12 + static_cast<std::size_t>(length);
  }
  if (empty.empty()) return std::nullopt;
  std::string out;
  out.reserve(b.size());
  std::size_t from = 0;
  for (const auto& [cut, next] : empty) {
    out.append(b.substr(from, cut - from));
    from = next;
  }
  out.append(b.substr(from));
  return out;
}

// A picture's pixels of `from` channels as `to` channels, as stb_image converts them: grey
// repeated, colour to grey by stb_image's luma, alpha 255 where there was none.
std::vector<std::uint8_t> convertChannels(const unsigned char* px, std::size_t count, int from,
                                          int to) {
  std::vector<std::uint8_t> out(count * static_cast<std::size_t>(to));
  std::uint8_t* o = out.data();
  for (std::size_t i = 0; i < count; ++i, px += from) {
    const bool colour = from >= 3;
    const unsigned r = px[0], g = colour ? px[1] : r, b = colour ? px[2] : r;
    const auto grey = static_cast<std::uint8_t>(colour ? (77 * r + 150 * g + 29 * b) >> 8 : r);
    const std::uint8_t alpha = from == 2 || from == 4 ? px[from - 1] : 255;
    switch (to) {
      case 1: o[0] = grey; break;
      case 2:
        o[0] = grey;
        o[1] = alpha;
        break;
      default:
        o[0] = static_cast<std::uint8_t>(r);
        o[1] = static_cast<std::uint8_t>(g);
        o[2] = static_cast<std::uint8_t>(b);
        if (to == 4) o[3] = alpha;
        break;
    }
    o += to;
  }
  return out;
}

struct StbFree {
  void operator()(unsigned char* p) const { stbi_image_free(p); }
};

}  // namespace

bool readPictureSize(std::string_view bytes, int& width, int& height, std::string& error) {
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
  // Before stb_image reads the header: a JPEG that would overrun its tables, a PNM whose
  // numbers would overflow.
  if (looksLikeJpeg(bytes) && !jpegIsSafe(bytes, error)) return false;
  const std::optional<PnmHeader> pnm = readPnmHeader(bytes);
  if (pnm && pnm->tooLong) {
    error = "the PNM image is damaged: a number in its header is too large";
    return false;
  }
  int w0 = 0, h0 = 0, stored = 0;
  const bool known = stbi_info_from_memory(data, length, &w0, &h0, &stored);
  std::int64_t w = w0, h = h0;
  // stb_image takes a PNG of over 2^30 bytes decoded for no picture at all: its header
  // says what it is, and so what limit it is beyond.
  if (!known && pictureFileType(bytes) == "png" && bytes.size() >= 24 &&
      bytes.substr(12, 4) == "IHDR") {
    w = bigEndian(bytes, 16, 4);
    h = bigEndian(bytes, 20, 4);
  }
  if (w > kMaxImageSide || h > kMaxImageSide || w * h > kMaxImagePixels) {
    error = "the image is " + std::to_string(w) + "x" + std::to_string(h) +
            " pixels, larger than the limit of " + std::to_string(kMaxImageSide) +
            " pixels a side and " + std::to_string(kMaxImagePixels / 1'000'000) + " megapixels";
    return false;
  }
  if (!known) {
    error = "not an image in a format this build reads (PNG, JPEG, BMP, GIF, TGA, PNM, PSD): " +
            stbReason();
    return false;
  }
  if (w <= 0 || h <= 0) {
    error =
        "the image is " + std::to_string(w) + "x" + std::to_string(h) + " pixels: it has no pixels";
    return false;
  }
  // Within the limits, a PNG may still allocate and inflate far more than its header says.
  if (pictureFileType(bytes) == "png" && !pngIsSafe(bytes, error)) return false;
  if (looksLikeJpeg(bytes) && !jpegHasEnd(bytes)) {
    error = "the JPEG image is truncated: it has no end-of-image marker";
    return false;
  }
  if (pnm && pnmIsShort(bytes, *pnm)) {
    error = "the PNM image is truncated: it holds fewer pixels than its header says";
    return false;
  }
  if (bmpIsShort(bytes)) {
    error = "the BMP image is truncated: it holds fewer pixels than its header says";
    return false;
  }
  width = static_cast<int>(w);
  height = static_cast<int>(h);
  return true;
}

bool decodePicture(std::string_view bytes, int channels, Picture& out, std::string& error) {
  int width = 0, height = 0;
  if (!readPictureSize(bytes, width, height, error)) return false;
  std::optional<std::string> cleaned;
  if (pictureFileType(bytes) == "png" && (cleaned = pngWithoutEmptyData(bytes))) bytes = *cleaned;
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int length = static_cast<int>(bytes.size());
  // stb_image 2.27 converts a 16-bit PNM to other channels as if it were 8-bit, reading past
  // the end of its pixels: such a picture is decoded as stored and converted here.
  const bool convertHere =
      channels != 0 && bytes[0] == 'P' && stbi_is_16_bit_from_memory(data, length);
  int w = 0, h = 0, n = 0;
  const std::unique_ptr<unsigned char, StbFree> decoded(
      stbi_load_from_memory(data, length, &w, &h, &n, convertHere ? 0 : channels));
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
  const std::size_t count = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (convertHere && n != channels)
    picture.pixels = convertChannels(px, count, n, channels);
  else
    picture.pixels.assign(px, px + count * static_cast<std::size_t>(picture.channels));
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
