// SPDX-License-Identifier: GPL-3.0-or-later
// Animations through FFmpeg's libraries, in memory: an AVIOContext over a std::string (seekable,
// which the MP4 muxer needs to write its index at the end), libx264 or the GIF encoder, libswscale
// for RGB to yuv420p. FFmpeg 5.1 (Debian 12) API.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "hovcov/error.hpp"
#include "hovcov/io/output_file.hpp"
#include "hovcov/render/animation.hpp"
#include "hovcov/render/render_config.hpp"

namespace hovcov::render {
namespace {

std::string av_message(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

void check(int code, const char* what) {
  if (code < 0) throw std::runtime_error(std::string("hovcov::render: FFmpeg: ") + what + ": " + av_message(code));
}

// The file being written: bytes and a position, for libavformat's write and seek callbacks.
struct Memory {
  std::string bytes;
  std::size_t pos = 0;
};
int write_memory(void* opaque, std::uint8_t* buf, int size) {
  auto* m = static_cast<Memory*>(opaque);
  const auto n = static_cast<std::size_t>(size);
  if (m->pos + n > m->bytes.size()) m->bytes.resize(m->pos + n);
  std::memcpy(m->bytes.data() + m->pos, buf, n);
  m->pos += n;
  return size;
}
std::int64_t seek_memory(void* opaque, std::int64_t offset, int whence) {
  auto* m = static_cast<Memory*>(opaque);
  if (whence == AVSEEK_SIZE) return static_cast<std::int64_t>(m->bytes.size());
  std::int64_t base = 0;
  if ((whence & 3) == SEEK_CUR) base = static_cast<std::int64_t>(m->pos);
  if ((whence & 3) == SEEK_END) base = static_cast<std::int64_t>(m->bytes.size());
  const std::int64_t to = base + offset;
  if (to < 0) return -1;
  m->pos = static_cast<std::size_t>(to);
  return to;
}

// The GIF palette: the 255 most frequent colours of the first frame at 5 bits a channel (ties
// by colour), then each colour's nearest entry, looked up per 15-bit colour.
struct Palette {
  std::array<std::uint32_t, 256> argb{};
  std::vector<std::uint8_t> index;  // per 15-bit colour
  explicit Palette(const Image& first) {
    std::vector<std::uint32_t> count(1u << 15, 0);
    const auto& px = first.pixels();
    for (std::size_t i = 0; i < px.size(); i += 3) ++count[key(px[i], px[i + 1], px[i + 2])];
    std::vector<std::uint32_t> keys;
    for (std::uint32_t k = 0; k < count.size(); ++k) {
      if (count[k] > 0) keys.push_back(k);
    }
    std::stable_sort(keys.begin(), keys.end(), [&](std::uint32_t a, std::uint32_t b) { return count[a] > count[b]; });
    keys.resize(std::min<std::size_t>(keys.size(), 255));
    std::vector<std::array<int, 3>> rgb;
    for (std::uint32_t k : keys) rgb.push_back({expand(k >> 10), expand((k >> 5) & 31), expand(k & 31)});
    for (std::size_t i = 0; i < rgb.size(); ++i) {
      argb[i] = 0xFF000000u | (std::uint32_t(rgb[i][0]) << 16) | (std::uint32_t(rgb[i][1]) << 8) | std::uint32_t(rgb[i][2]);
    }
    index.resize(count.size());
    for (std::uint32_t k = 0; k < count.size(); ++k) {
      const int r = expand(k >> 10), g = expand((k >> 5) & 31), b = expand(k & 31);
      int best = 0, best_d = 1 << 30;
      for (std::size_t i = 0; i < rgb.size(); ++i) {
        const int d = (r - rgb[i][0]) * (r - rgb[i][0]) + (g - rgb[i][1]) * (g - rgb[i][1]) + (b - rgb[i][2]) * (b - rgb[i][2]);
        if (d < best_d) best_d = d, best = static_cast<int>(i);
      }
      index[k] = static_cast<std::uint8_t>(best);
    }
  }
  static std::uint32_t key(int r, int g, int b) { return (std::uint32_t(r >> 3) << 10) | (std::uint32_t(g >> 3) << 5) | std::uint32_t(b >> 3); }
  static int expand(std::uint32_t v) { return static_cast<int>((v << 3) | (v >> 2)); }
};

}  // namespace

AnimationFormat animation_format(const std::string& path) {
  const std::size_t dot = path.find_last_of('.'), slash = path.find_last_of('/');
  std::string ext = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == "mp4") return AnimationFormat::mp4;
  if (ext == "gif") return AnimationFormat::gif;
  throw InvalidInput(path + ": an animation's format follows its name, which must end in .mp4 or .gif");
}

struct AnimationWriter::State {
  std::string path;
  AnimationFormat format = AnimationFormat::mp4;
  int width = 0, height = 0, fps = 25, frames = 0;
  bool flushed = false;
  Memory memory;
  AVFormatContext* muxer = nullptr;
  AVIOContext* io = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  std::unique_ptr<Palette> palette;

  ~State() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (muxer) avformat_free_context(muxer);
    if (io) av_freep(&io->buffer);
    avio_context_free(&io);
  }

  void open();
  void drain(bool flushing);
  void convert(const Image& image);
};

void AnimationWriter::State::open() {
  // libx264 reports its settings and statistics at the INFO level on every file; FFmpeg's log
  // level is process-wide, so it is only lowered from FFmpeg's default (a caller's choice stays).
  static std::once_flag quiet;
  std::call_once(quiet, [] {
    if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_ERROR);
  });
  const bool gif = format == AnimationFormat::gif;
  check(avformat_alloc_output_context2(&muxer, nullptr, gif ? "gif" : "mp4", nullptr), "no muxer");
  muxer->flags |= AVFMT_FLAG_BITEXACT;
  constexpr int buffer_size = 1 << 16;
  auto* buffer = static_cast<unsigned char*>(av_malloc(buffer_size));
  io = avio_alloc_context(buffer, buffer_size, 1, &memory, nullptr, write_memory, seek_memory);
  if (!io) throw std::bad_alloc();
  muxer->pb = io;
  muxer->flags |= AVFMT_FLAG_CUSTOM_IO;
  const AVCodec* encoder = gif ? avcodec_find_encoder(AV_CODEC_ID_GIF) : avcodec_find_encoder_by_name("libx264");
  if (!encoder) {
    throw std::runtime_error(std::string("hovcov::render: FFmpeg has no ") + (gif ? "GIF" : "libx264 H.264") +
                             " encoder (Debian's libavcodec59 has both)");
  }
  stream = avformat_new_stream(muxer, nullptr);
  codec = avcodec_alloc_context3(encoder);
  frame = av_frame_alloc();
  packet = av_packet_alloc();
  if (!stream || !codec || !frame || !packet) throw std::bad_alloc();
  const int w = gif ? width : (width + 1) & ~1, h = gif ? height : (height + 1) & ~1;
  codec->width = w;
  codec->height = h;
  codec->time_base = AVRational{1, fps};
  codec->framerate = AVRational{fps, 1};
  codec->pix_fmt = gif ? AV_PIX_FMT_PAL8 : AV_PIX_FMT_YUV420P;
  codec->thread_count = 1;  // the same bytes on every machine
  // No B-frames: the MP4 then needs no edit list to hide the reordering delay, which some
  // demuxers (libavformat's among them) answer by dropping the first frame.
  codec->max_b_frames = 0;
  codec->flags |= AV_CODEC_FLAG_BITEXACT;
  if (muxer->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* options = nullptr;
  if (!gif) {
    av_dict_set(&options, "preset", "veryfast", 0);
    av_dict_set(&options, "crf", "18", 0);
    av_dict_set(&options, "tune", "animation", 0);
  }
  const int opened = avcodec_open2(codec, encoder, &options);
  av_dict_free(&options);
  check(opened, "cannot open the encoder");
  check(avcodec_parameters_from_context(stream->codecpar, codec), "codec parameters");
  stream->time_base = codec->time_base;
  check(avformat_write_header(muxer, nullptr), "cannot write the header");
  frame->format = codec->pix_fmt;
  frame->width = w;
  frame->height = h;
  check(av_frame_get_buffer(frame, 0), "frame buffer");
  if (!gif) {
    sws = sws_getContext(w, h, AV_PIX_FMT_RGB24, w, h, AV_PIX_FMT_YUV420P, SWS_POINT | SWS_BITEXACT | SWS_ACCURATE_RND,
                         nullptr, nullptr, nullptr);
    if (!sws) throw std::runtime_error("hovcov::render: libswscale cannot convert RGB to yuv420p");
  }
}

void AnimationWriter::State::drain(bool flushing) {
  for (;;) {
    const int r = avcodec_receive_packet(codec, packet);
    if (r == AVERROR(EAGAIN) || (flushing && r == AVERROR_EOF)) return;
    check(r, "encoding");
    // One frame long: without a duration the MP4's edit list ends at the last frame's start,
    // and demuxers then discard that frame.
    if (packet->duration == 0) packet->duration = 1;
    av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
    packet->stream_index = stream->index;
    check(av_interleaved_write_frame(muxer, packet), "muxing");
  }
}

void AnimationWriter::State::convert(const Image& image) {
  check(av_frame_make_writable(frame), "frame");
  if (format == AnimationFormat::gif) {
    if (!palette) palette = std::make_unique<Palette>(image);
    std::memcpy(frame->data[1], palette->argb.data(), 256 * 4);
    for (int y = 0; y < height; ++y) {
      std::uint8_t* row = frame->data[0] + static_cast<std::ptrdiff_t>(y) * frame->linesize[0];
      for (int x = 0; x < width; ++x) {
        const Rgb c = image.at(x, y);
        row[x] = palette->index[Palette::key(c.r, c.g, c.b)];
      }
    }
    return;
  }
  // RGB rows padded to the even size by repeating the last column and row.
  const int w = frame->width, h = frame->height;
  std::vector<std::uint8_t> rgb(3 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* src = image.pixels().data() + 3 * static_cast<std::size_t>(std::min(y, height - 1)) * width;
    std::uint8_t* dst = rgb.data() + 3 * static_cast<std::size_t>(y) * w;
    std::memcpy(dst, src, 3 * static_cast<std::size_t>(width));
    if (w > width) std::memcpy(dst + 3 * width, src + 3 * (width - 1), 3);
  }
  const std::uint8_t* planes[1] = {rgb.data()};
  const int strides[1] = {3 * w};
  sws_scale(sws, planes, strides, 0, h, frame->data, frame->linesize);
}

AnimationWriter::AnimationWriter(std::string path, int width, int height, int fps) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.format = animation_format(path);
  s.path = std::move(path);
  if (width < 2 || height < 2 || width > config::max_image_side || height > config::max_image_side) {
    throw InvalidInput("animation frame size " + std::to_string(width) + "x" + std::to_string(height) +
                       " is out of range 2.." + std::to_string(config::max_image_side));
  }
  if (fps < 1 || fps > 120) throw InvalidInput("animation fps = " + std::to_string(fps) + " is out of range 1..120");
  s.width = width, s.height = height, s.fps = fps;
  s.open();
}

AnimationWriter::~AnimationWriter() = default;

int AnimationWriter::frames() const { return state_->frames; }

void AnimationWriter::add_frame(const Image& image) {
  State& s = *state_;
  if (s.flushed) throw InvalidInput("animation: a frame after the file was finished");
  if (image.width() != s.width || image.height() != s.height) {
    throw InvalidInput("animation frame " + std::to_string(s.frames) + " is " + std::to_string(image.width()) + "x" +
                       std::to_string(image.height()) + ", the animation " + std::to_string(s.width) + "x" +
                       std::to_string(s.height));
  }
  s.convert(image);
  s.frame->pts = s.frames++;
  check(avcodec_send_frame(s.codec, s.frame), "encoding");
  s.drain(false);
}

std::string AnimationWriter::bytes() {
  State& s = *state_;
  if (s.frames == 0) throw InvalidInput("animation " + s.path + ": no frames");
  if (!s.flushed) {
    check(avcodec_send_frame(s.codec, nullptr), "flushing");
    s.drain(true);
    check(av_write_trailer(s.muxer), "cannot write the trailer");
    avio_flush(s.io);
    s.flushed = true;
  }
  return s.memory.bytes;
}

void AnimationWriter::finish() { io::write_output(state_->path, bytes()); }

}  // namespace hovcov::render
