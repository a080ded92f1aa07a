#include "video/video_writer.h"

#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libswscale/swscale.h>
}

namespace wp {
namespace {

// What each format is made of in FFmpeg's terms.
struct FormatSpec {
  VideoFormat format;
  const char* extension;
  const char* name;
  const char* muxer;
  const char* encoder;   // preferred encoder, by name
  AVCodecID fallback;    // any encoder of this codec when the preferred one is missing
  AVPixelFormat pixels;  // what the encoder is fed
};

// WebP gets BGRA rather than YUV so that libwebp converts the colours itself; GIF gets RGB 3-3-2, a
// fixed palette the gif encoder takes as is.
constexpr FormatSpec kFormats[] = {
    {VideoFormat::Mp4, ".mp4", "MP4", "mp4", "libx264", AV_CODEC_ID_H264, AV_PIX_FMT_YUV420P},
    {VideoFormat::WebP, ".webp", "WebP", "webp", "libwebp_anim", AV_CODEC_ID_WEBP, AV_PIX_FMT_BGRA},
    {VideoFormat::Gif, ".gif", "GIF", "gif", "gif", AV_CODEC_ID_GIF, AV_PIX_FMT_RGB8},
};

const FormatSpec& specOf(VideoFormat format) {
  for (const FormatSpec& spec : kFormats)
    if (spec.format == format) return spec;
  return kFormats[0];
}

std::string ffmpegError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

std::string sizeProblem(const FormatSpec& spec, int width, int height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width < 1 || height < 1 || width > kMaxVideoSide || height > kMaxVideoSide)
    return "the size " + size + " is out of range (1 to " + std::to_string(kMaxVideoSide) +
           " pixels a side)";
  // 4:2:0 chroma has one sample per 2x2 pixels, so H.264 in yuv420p needs even sides.
  if (spec.format == VideoFormat::Mp4 && (width % 2 != 0 || height % 2 != 0))
    return "an MP4 needs an even width and height, and " + size + " is not";
  return {};
}

std::string fpsProblem(const FormatSpec& spec, double fps) {
  const double most = spec.format == VideoFormat::Gif ? kMaxGifFps : kMaxVideoFps;
  if (fps > 0 && fps <= most) return {};
  char text[96];
  std::snprintf(text, sizeof text, "%g frames a second is out of range (above 0, at most %g%s)",
                fps, most, spec.format == VideoFormat::Gif ? " for a GIF" : "");
  return text;
}

}  // namespace

std::optional<VideoFormat> videoFormatOf(const std::string& path) {
  const std::size_t dot = path.find_last_of("./");
  if (dot == std::string::npos || path[dot] != '.') return std::nullopt;
  std::string extension = path.substr(dot);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const FormatSpec& spec : kFormats)
    if (extension == spec.extension) return spec.format;
  return std::nullopt;
}

const char* videoFormatName(VideoFormat format) {
  return specOf(format).name;
}

// Everything of one video being written. Its destructor stops the encoding thread, frees
// the FFmpeg objects and removes the temporary file, so every way out of a failure is
// simply dropping it.
//
// The FFmpeg objects belong to the encoding thread from open() until the thread is joined
// (finish, or the destructor); the caller and the thread share only the buffers and the
// queue, under `mutex`.
struct VideoWriter::Encoder {
  std::string path;     // the target
  std::string partial;  // the temporary file beside it
  VideoFormat format = VideoFormat::Mp4;
  bool trailerDue = false;  // the header is written and the trailer not yet tried
  int fd = -1;              // kept open on `partial` for the final fsync
  AVCodecContext* codec = nullptr;
  AVFormatContext* muxer = nullptr;
  AVStream* stream = nullptr;
  SwsContext* scaler = nullptr;  // RGBA (or, for MP4, the packed RGB) to the encoder's pixels
  SwsContext* packer = nullptr;  // MP4: RGBA to packed 24-bit BGR first
  std::vector<std::uint8_t> packed;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  int width = 0;
  int height = 0;
  std::int64_t nextPts = 0;  // the encoding thread's

  // The pipeline. RGBA buffers: the one the caller fills (`filling`), and those queued for
  // the thread; the thread gives a buffer back as soon as it has converted it, before the
  // encoder runs.
  struct Queued {
    int buffer;
    RowOrder rows;
  };
  std::vector<std::vector<std::uint8_t>> buffers;
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<int> freeBuffers;  // under mutex
  std::deque<Queued> queue;      // under mutex
  bool closing = false;          // under mutex: no more frames; the thread ends when drained
  bool stopping = false;         // under mutex: cancelled; the thread ends at once
  bool failed = false;           // under mutex: the thread stopped early, for `failure`
  std::string failure;           // under mutex
  int filling = -1;              // the caller's
  int added = 0;                 // the caller's: frames handed over
  std::thread worker;

  ~Encoder() {
    stopThread();
    // FFmpeg 5.1's GIF muxer holds the last packet until the next one or the trailer and
    // frees it only in the trailer (it has no deinit), so a cancelled GIF gets its trailer,
    // into the file about to be removed. Not MP4: its trailer rewrites the whole file.
    if (trailerDue && format == VideoFormat::Gif) av_write_trailer(muxer);
    if (muxer != nullptr) {
      if (muxer->pb != nullptr) avio_closep(&muxer->pb);
      avformat_free_context(muxer);
    }
    avcodec_free_context(&codec);
    sws_freeContext(scaler);
    sws_freeContext(packer);
    av_frame_free(&frame);
    av_packet_free(&packet);
    if (fd >= 0) ::close(fd);
    if (!partial.empty()) ::unlink(partial.c_str());
  }

  std::string cannot(const std::string& why) const { return "cannot write " + path + ": " + why; }

  // Opening, in the order open() takes them; each says what failed in `error`.
  bool openEncoder(const FormatSpec& spec, AVRational frameRate, std::string& error);
  bool openFile(const FormatSpec& spec, AVRational frameRate, std::string& error);
  bool openConverters(const FormatSpec& spec, std::string& error);
  // A failed write, in the words every writer uses (a full disk, a read-only one), when
  // FFmpeg's code is a system error (AVERROR(errno) is -errno on POSIX).
  std::string writeFailed(int result) const {
    return result < 0 && result > -4096 ? writeFailure(path, -result) : cannot(ffmpegError(result));
  }

  // avio keeps the first write failure (a full disk, say) in its error field rather than
  // returning it from every call.
  int writeError() const { return muxer != nullptr && muxer->pb != nullptr ? muxer->pb->error : 0; }

  // Sends `input` (nullptr: end of stream) and writes every packet the encoder gives back.
  bool encode(const AVFrame* input, std::string& error) {
    int result = avcodec_send_frame(codec, input);
    if (result < 0) {
      error = cannot("the encoder refused a frame (" + ffmpegError(result) + ")");
      return false;
    }
    while ((result = avcodec_receive_packet(codec, packet)) >= 0) {
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      result = av_interleaved_write_frame(muxer, packet);  // takes the packet's data
      if (result >= 0) result = writeError();
      if (result < 0) {
        error = writeFailed(result);
        return false;
      }
    }
    if (result != AVERROR(EAGAIN) && result != AVERROR_EOF) {
      error = cannot("the encoder failed (" + ffmpegError(result) + ")");
      return false;
    }
    return true;
  }

  // Converts one RGBA frame into the encoder's pixels, in `frame`.
  bool convert(const std::uint8_t* rgba, RowOrder rows, std::string& error) {
    // The encoder may still hold the previous frame's buffer (GIF compares against it).
    const int result = av_frame_make_writable(frame);
    if (result < 0) {
      error = cannot(ffmpegError(result));
      return false;
    }
    const int stride = width * 4;
    // Bottom-up rows are read from the last row up, by a negative stride.
    const std::uint8_t* source[1] = {
        rows == RowOrder::TopDown ? rgba : rgba + static_cast<std::size_t>(height - 1) * stride};
    const int sourceStride[1] = {rows == RowOrder::TopDown ? stride : -stride};
    if (packer != nullptr) {
      std::uint8_t* bgr[1] = {packed.data()};
      const int bgrStride[1] = {width * 3};
      sws_scale(packer, source, sourceStride, 0, height, bgr, bgrStride);
      const std::uint8_t* bgrSource[1] = {packed.data()};
      sws_scale(scaler, bgrSource, bgrStride, 0, height, frame->data, frame->linesize);
    } else {
      sws_scale(scaler, source, sourceStride, 0, height, frame->data, frame->linesize);
    }
    frame->pts = nextPts++;
    return true;
  }

  // The encoding thread: converts and encodes the queued frames in order until the queue is
  // closed and drained, or until it is stopped or a frame fails.
  void run() {
    std::string error;
    for (;;) {
      Queued next{};
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return stopping || closing || !queue.empty(); });
        if (stopping || queue.empty()) return;
        next = queue.front();
        queue.pop_front();
      }
      const bool converted =
          convert(buffers[static_cast<std::size_t>(next.buffer)].data(), next.rows, error);
      {
        std::lock_guard lock(mutex);
        freeBuffers.push_back(next.buffer);
      }
      changed.notify_all();
      if (!converted || !encode(frame, error)) {
        {
          std::lock_guard lock(mutex);
          failed = true;
          failure = error;
        }
        changed.notify_all();
        return;
      }
    }
  }

  bool startThread(std::string& error) {
    const std::size_t bytes =
        static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
    // One for the caller to fill, and the queued ones.
    buffers.resize(kQueuedVideoFrames + 1);
    for (std::size_t i = 0; i < buffers.size(); ++i) {
      buffers[i].resize(bytes);
      freeBuffers.push_back(static_cast<int>(i));
    }
    try {
      worker = std::thread([this] { run(); });
    } catch (const std::system_error& e) {
      error = cannot(std::string("no thread to encode on (") + e.what() + ")");
      return false;
    }
    return true;
  }

  // Ends the thread: at once when `drain` is false, else after the queued frames.
  void stopThread(bool drain = false) {
    if (!worker.joinable()) return;
    {
      std::lock_guard lock(mutex);
      (drain ? closing : stopping) = true;
    }
    changed.notify_all();
    worker.join();
  }

  // The buffer to fill next; -1 with the thread's failure in `error` when it has stopped.
  int bufferToFill(std::string& error) {
    if (filling >= 0) return filling;
    std::unique_lock lock(mutex);
    changed.wait(lock, [&] { return failed || !freeBuffers.empty(); });
    if (failed) {
      error = failure;
      return -1;
    }
    filling = freeBuffers.back();
    freeBuffers.pop_back();
    return filling;
  }

  void submit(RowOrder rows) {
    {
      std::lock_guard lock(mutex);
      queue.push_back({filling, rows});
    }
    changed.notify_all();
    filling = -1;
    ++added;
  }
};

VideoWriter::VideoWriter() = default;
VideoWriter::~VideoWriter() = default;

bool VideoWriter::isOpen() const {
  return encoder_ != nullptr;
}
int VideoWriter::frames() const {
  return encoder_ ? encoder_->added : 0;
}
void VideoWriter::cancel() {
  encoder_.reset();
}

namespace {

// The encoder's settings for each format.
void configureCodec(const FormatSpec& spec, AVCodecContext& codec, AVDictionary*& options) {
  codec.pix_fmt = spec.pixels;
  if (spec.format == VideoFormat::Mp4) {
    // crf 20: between x264's default 23 and 18, which is about visually lossless.
    // "veryfast": the encoder's time is what the export adds to drawing, and it is half
    // "fast"'s for a file no larger (docs/benchmarks.md, "Replay and time-lapse export").
    av_dict_set(&options, "crf", "20", 0);
    av_dict_set(&options, "preset", "veryfast", 0);
    // The writer's own thread calls the encoder; x264's threads besides it are worth their
    // cost (7% more CPU time on one thread's work) only on the cores the drawing leaves: all
    // but one. On two cores that is none, and x264 works on the writer's thread alone.
    codec.thread_count = static_cast<int>(std::max(2u, std::thread::hardware_concurrency()) - 1);
    codec.color_range = AVCOL_RANGE_MPEG;
    codec.colorspace = AVCOL_SPC_BT709;
    codec.color_primaries = AVCOL_PRI_BT709;
    codec.color_trc = AVCOL_TRC_BT709;
  }
  if (spec.format == VideoFormat::WebP) av_dict_set(&options, "quality", "80", 0);
}

}  // namespace

namespace {

// Why a video cannot be written at `path` with these figures, or empty. The folder is judged
// by creating the temporary file in it (createTemporaryBeside, before any encoding): one
// wording for every file the app writes (writeFailure).
std::string openProblem(const std::string& path, const FormatSpec& spec, int width, int height,
                        double fps) {
  std::string problem = sizeProblem(spec, width, height);
  if (problem.empty()) problem = fpsProblem(spec, fps);
  struct stat target {};
  if (problem.empty() && ::stat(path.c_str(), &target) == 0 && S_ISDIR(target.st_mode))
    problem = "it is a folder";
  return problem;
}

}  // namespace

// The codec, found (the spec's encoder, else its fallback), configured and opened, and the
// muxer that will hold its stream.
bool VideoWriter::Encoder::openEncoder(const FormatSpec& spec, AVRational frameRate,
                                       std::string& error) {
  const AVCodec* found = avcodec_find_encoder_by_name(spec.encoder);
  if (found == nullptr) found = avcodec_find_encoder(spec.fallback);
  if (found == nullptr) {
    error = cannot(std::string("this FFmpeg has no ") + spec.name + " encoder");
    return false;
  }
  codec = avcodec_alloc_context3(found);
  frame = av_frame_alloc();
  packet = av_packet_alloc();
  if (codec == nullptr || frame == nullptr || packet == nullptr) {
    error = cannot("out of memory");
    return false;
  }
  // The time base is one frame, so frame n has pts n.
  codec->width = width;
  codec->height = height;
  codec->framerate = frameRate;
  codec->time_base = av_inv_q(frameRate);

  const int result = avformat_alloc_output_context2(&muxer, nullptr, spec.muxer, partial.c_str());
  if (result < 0 || muxer == nullptr) {
    error = cannot(std::string("no ") + spec.name + " muxer (" + ffmpegError(result) + ")");
    return false;
  }
  // MP4 keeps codec headers in its sample description, not in the stream.
  if (muxer->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;

  AVDictionary* codecOptions = nullptr;
  configureCodec(spec, *codec, codecOptions);
  const int opened = avcodec_open2(codec, found, &codecOptions);
  av_dict_free(&codecOptions);
  if (opened < 0) {
    error = cannot(std::string("the ") + spec.name + " encoder would not start (" +
                   ffmpegError(opened) + ")");
    return false;
  }
  return true;
}

// The stream in the muxer, the temporary file opened through FFmpeg, and the header written.
bool VideoWriter::Encoder::openFile(const FormatSpec& spec, AVRational frameRate,
                                    std::string& error) {
  stream = avformat_new_stream(muxer, nullptr);
  if (stream == nullptr) {
    error = cannot("out of memory");
    return false;
  }
  stream->time_base = codec->time_base;  // a hint; the muxer may choose its own
  stream->avg_frame_rate = frameRate;
  int result = avcodec_parameters_from_context(stream->codecpar, codec);
  if (result >= 0) result = avio_open(&muxer->pb, partial.c_str(), AVIO_FLAG_WRITE);
  if (result < 0) {
    error = cannot(ffmpegError(result));
    return false;
  }
  AVDictionary* muxerOptions = nullptr;
  // Loop forever, as an animation on a web page is expected to. For MP4, the index goes
  // first so that a player can start before the whole file has arrived.
  if (spec.format == VideoFormat::Mp4) av_dict_set(&muxerOptions, "movflags", "+faststart", 0);
  if (spec.format != VideoFormat::Mp4) av_dict_set(&muxerOptions, "loop", "0", 0);
  result = avformat_write_header(muxer, &muxerOptions);
  av_dict_free(&muxerOptions);
  trailerDue = result >= 0;
  if (result >= 0) result = writeError();
  if (result < 0) {
    error = cannot(ffmpegError(result));
    return false;
  }
  return true;
}

// From the caller's RGBA to the encoder's pixels, and the frame they go into.
bool VideoWriter::Encoder::openConverters(const FormatSpec& spec, std::string& error) {
  // Alpha is dropped: RGB0 reads the fourth byte as padding (and a BGRA target gets 255).
  // MP4 goes through packed BGR: swscale has fast paths from RGB0 to BGR24 and from BGR24 to
  // yuv420p (the latter without SWS_ACCURATE_RND), nearly twice as fast as RGB0 to yuv420p
  // directly for the same pixels within 1 (docs/benchmarks.md, "Replay and time-lapse
  // export").
  const bool viaBgr = spec.format == VideoFormat::Mp4;
  scaler = sws_getContext(width, height, viaBgr ? AV_PIX_FMT_BGR24 : AV_PIX_FMT_RGB0, width, height,
                          spec.pixels, viaBgr ? SWS_BICUBIC : SWS_BICUBIC | SWS_ACCURATE_RND,
                          nullptr, nullptr, nullptr);
  if (viaBgr) {
    packer = sws_getContext(width, height, AV_PIX_FMT_RGB0, width, height, AV_PIX_FMT_BGR24,
                            SWS_POINT, nullptr, nullptr, nullptr);
    packed.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  }
  if (scaler == nullptr || (viaBgr && packer == nullptr)) {
    error = cannot("no conversion from RGBA to the encoder's pixels");
    return false;
  }
  if (spec.format == VideoFormat::Mp4) {
    // The matrix the stream is tagged with (see configureCodec); swscale's default is BT.601.
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(scaler, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  }
  frame->format = spec.pixels;
  frame->width = width;
  frame->height = height;
  const int result = av_frame_get_buffer(frame, 0);
  if (result < 0) {
    error = cannot(ffmpegError(result));
    return false;
  }
  return true;
}

bool VideoWriter::open(const std::string& path, int width, int height, double fps,
                       std::string& error) {
  if (encoder_) {
    error = "cannot start " + path + ": a video is already being written";
    return false;
  }
  const std::optional<VideoFormat> format = videoFormatOf(path);
  if (!format) {
    error = "cannot write " + path + ": a video's name must end in .mp4, .webp or .gif";
    return false;
  }
  const FormatSpec& spec = specOf(*format);
  if (const std::string problem = openProblem(path, spec, width, height, fps); !problem.empty()) {
    error = "cannot write " + path + ": " + problem;
    return false;
  }
  // Our own messages say what went wrong; FFmpeg's chatter would only clutter stderr.
  av_log_set_level(AV_LOG_ERROR);

  auto encoder = std::make_unique<Encoder>();
  Encoder& e = *encoder;
  e.path = path;
  e.format = spec.format;
  e.width = width;
  e.height = height;
  removeStaleTemporaries(folderOf(path));
  e.fd = createTemporaryBeside(path, e.partial, error);
  if (e.fd < 0) return false;
  // Whatever fails from here, the Encoder's destructor closes and removes what was made.
  const AVRational frameRate = av_d2q(fps, 1001000);
  if (!e.openEncoder(spec, frameRate, error) || !e.openFile(spec, frameRate, error) ||
      !e.openConverters(spec, error) || !e.startThread(error))
    return false;
  encoder_ = std::move(encoder);
  return true;
}

std::uint8_t* VideoWriter::frameBuffer(std::string& error) {
  if (!encoder_) {
    error = "cannot add a frame: no video is being written";
    return nullptr;
  }
  const int buffer = encoder_->bufferToFill(error);
  if (buffer < 0) {
    encoder_.reset();
    return nullptr;
  }
  return encoder_->buffers[static_cast<std::size_t>(buffer)].data();
}

bool VideoWriter::addFrame(RowOrder rows, std::string& error) {
  if (frameBuffer(error) == nullptr) return false;
  encoder_->submit(rows);
  return true;
}

bool VideoWriter::addFrame(const std::uint8_t* rgba, std::string& error) {
  std::uint8_t* buffer = frameBuffer(error);
  if (buffer == nullptr) return false;
  std::memcpy(buffer, rgba, encoder_->buffers.front().size());
  encoder_->submit(RowOrder::TopDown);
  return true;
}

bool VideoWriter::finish(std::string& error) {
  if (!encoder_) {
    error = "cannot finish: no video is being written";
    return false;
  }
  // Dropped on every way out: on success the temporary file has become the target.
  const std::unique_ptr<Encoder> owned = std::move(encoder_);
  Encoder& e = *owned;
  if (e.added == 0) {
    error = e.cannot("no frames were added");
    return false;
  }
  // The frames still queued are encoded; then the FFmpeg objects are this thread's again.
  e.stopThread(true);
  if (e.failed) {
    error = e.failure;
    return false;
  }
  if (!e.encode(nullptr, error)) return false;
  e.trailerDue = false;
  int result = av_write_trailer(e.muxer);
  if (result >= 0) result = e.writeError();
  if (result >= 0) result = avio_closep(&e.muxer->pb);
  if (result < 0) {
    error = e.writeFailed(result);
    return false;
  }
  if (::fsync(e.fd) != 0 || ::rename(e.partial.c_str(), e.path.c_str()) != 0) {
    error = writeFailure(e.path, errno);
    return false;
  }
  e.partial.clear();  // it is the target now: the destructor must leave it
  syncFolderOf(e.path);
  return true;
}

}  // namespace wp
