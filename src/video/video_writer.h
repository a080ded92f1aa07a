// Time-lapse files: H.264 MP4, animated WebP and GIF, encoded by FFmpeg's libraries. A
// video is written to a hidden temporary file beside its target and renamed over it only
// when complete, so a cancelled or failed export never leaves a partial file behind nor
// damages a file already at the target.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace wp {

enum class VideoFormat { Mp4, WebP, Gif };

// By the file's extension (.mp4, .webp, .gif, case-insensitive); nullopt otherwise.
std::optional<VideoFormat> videoFormatOf(const std::string& path);
const char* videoFormatName(VideoFormat format);  // "MP4", "WebP", "GIF"

// Limits that open() enforces.
inline constexpr int kMaxVideoSide = 8192;   // larger than any canvas; H.264's top level
                                             // (6.2) is about 8192x4320
inline constexpr double kMaxVideoFps = 240;  // more than any display shows
inline constexpr double kMaxGifFps = 50;     // GIF delays are whole hundredths of a second,
                                             // and players stretch delays under 2 to 10

// Encoding runs on a thread of the writer's own, pipelined with whoever draws the frames:
// addFrame hands a frame over and returns while the one before is still being converted and
// encoded. At most kQueuedVideoFrames frames wait for the encoder; addFrame waits while they
// all do. A failure of the encoder comes back from a later addFrame, or from finish, with
// its reason; the video is cancelled then, as it is on a failure of addFrame itself.
inline constexpr int kQueuedVideoFrames = 2;

enum class RowOrder { TopDown, BottomUp };  // BottomUp: as glReadPixels gives them

class VideoWriter {
 public:
  VideoWriter();
  ~VideoWriter();  // cancels an unfinished video (and stops its thread): nothing is left
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Starts a video at `path` (format by extension), width x height pixels, `fps` frames a
  // second. Encodes into a temporary file in the same folder (.NAME.partial-XXXXXX). False
  // with one sentence in `error` when the extension, size, frame rate or folder will not
  // do, or when a video is already open; nothing is created then.
  bool open(const std::string& path, int width, int height, double fps, std::string& error);
  // One frame: RGBA8, width*height*4 bytes, rows top to bottom. Alpha is ignored: a canvas
  // is opaque, and what glReadPixels gives as alpha is whatever blending left there. The
  // pixels are copied: `rgba` may be reused as soon as this returns. On failure (this
  // frame's or an earlier one's, found by the encoder since) the video is cancelled.
  bool addFrame(const std::uint8_t* rgba, std::string& error);
  // The same without the copy: frameBuffer gives the buffer the next frame is to be put in
  // (width*height*4 bytes, waiting while the encoder holds every one), and addFrame(rows)
  // hands it over. frameBuffer gives nullptr when there is no video or it has failed
  // (`error` says why; the video is cancelled then). Until addFrame, frameBuffer gives the
  // same buffer again.
  std::uint8_t* frameBuffer(std::string& error);
  bool addFrame(RowOrder rows, std::string& error);
  // Encodes the frames still waiting, flushes the encoder, writes the trailer, flushes the
  // file to disk and renames it over `path`. On any failure the temporary file is removed
  // and false returned with the reason.
  bool finish(std::string& error);
  void cancel();  // removes the temporary file; does nothing when no video is open

  bool isOpen() const;
  int frames() const;  // frames added to the video being written (0 when none is open)

 private:
  struct Encoder;
  std::unique_ptr<Encoder> encoder_;
};

}  // namespace wp
