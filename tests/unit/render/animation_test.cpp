// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of hovcov/render/animation.hpp: the MP4 and the GIF decode, with FFmpeg's libraries, to
// the frames given (count, size, first and last pictures within a stated tolerance); the same
// frames give the same bytes; bad input is refused.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "hovcov/error.hpp"
#include "hovcov/render/animation.hpp"
#include "hovcov/render/figures.hpp"
#include "hovcov/render/run_animation.hpp"

namespace hovcov::render {
namespace {

namespace fs = std::filesystem;

// Six partition frames of agents drifting, 320 wide (the height from the square region).
std::vector<Image> frames(int width) {
  const ConvexPolygon region({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  std::vector<Image> out;
  FigureStyle style;
  style.width = width;
  for (int f = 0; f < 6; ++f) {
    const double t = f / 5.0;
    Points p{{0.2 + 0.5 * t, 0.3}, {0.8, 0.2 + 0.3 * t}, {0.5, 0.8}, {0.3, 0.6 - 0.2 * t}};
    PartitionPicture picture;
    picture.title = title_line(t, 1.0 - t / 2);
    out.push_back(render_partition(OrderKDiagram(p, region, 1), style, picture));
  }
  return out;
}

struct Decoded {
  int width = 0, height = 0;
  std::vector<Image> frames;
};

// Every frame of the file as RGB, through libavformat, libavcodec and libswscale.
Decoded decode(const fs::path& file) {
  Decoded d;
  AVFormatContext* in = nullptr;
  if (avformat_open_input(&in, file.c_str(), nullptr, nullptr) < 0) return d;
  avformat_find_stream_info(in, nullptr);
  const int s = av_find_best_stream(in, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  const AVCodec* codec = avcodec_find_decoder(in->streams[s]->codecpar->codec_id);
  AVCodecContext* ctx = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(ctx, in->streams[s]->codecpar);
  avcodec_open2(ctx, codec, nullptr);
  d.width = ctx->width, d.height = ctx->height;
  AVPacket* pkt = av_packet_alloc();
  AVFrame* fr = av_frame_alloc();
  auto receive = [&] {
    while (avcodec_receive_frame(ctx, fr) == 0) {
      SwsContext* sws = sws_getContext(fr->width, fr->height, static_cast<AVPixelFormat>(fr->format), fr->width,
                                       fr->height, AV_PIX_FMT_RGB24, SWS_POINT, nullptr, nullptr, nullptr);
      Image im(fr->width, fr->height);
      std::uint8_t* planes[1] = {im.pixels().data()};
      const int strides[1] = {3 * fr->width};
      sws_scale(sws, fr->data, fr->linesize, 0, fr->height, planes, strides);
      sws_freeContext(sws);
      d.frames.push_back(std::move(im));
    }
  };
  while (av_read_frame(in, pkt) >= 0) {
    if (pkt->stream_index == s) {
      EXPECT_FALSE(pkt->flags & AV_PKT_FLAG_DISCARD) << "packet " << pkt->pts;
      avcodec_send_packet(ctx, pkt);
      receive();
    }
    av_packet_unref(pkt);
  }
  avcodec_send_packet(ctx, nullptr);
  receive();
  av_frame_free(&fr);
  av_packet_free(&pkt);
  avcodec_free_context(&ctx);
  avformat_close_input(&in);
  return d;
}

// Mean absolute difference per channel over a's size.
double mean_difference(const Image& a, const Image& b) {
  double sum = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      const Rgb p = a.at(x, y), q = b.at(x, y);
      sum += std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b);
    }
  }
  return sum / (3.0 * a.width() * a.height());
}

class Animation : public ::testing::TestWithParam<const char*> {};

// Tolerance: a mean difference under 3 levels (of 255) per channel against the frame given (MP4:
// CRF 18 with 4:2:0 chroma, GIF: a 255-colour palette), and each decoded frame nearer its own
// frame than the other end's.
TEST_P(Animation, DecodesToTheFramesGiven) {
  const std::string ext = GetParam();
  const std::vector<Image> in = frames(ext == "mp4" ? 319 : 320);  // odd: the MP4 pads
  const fs::path file = fs::temp_directory_path() / ("hovcov_anim_" + std::to_string(::getpid()) + "." + ext);
  AnimationWriter writer(file.string(), in[0].width(), in[0].height(), 10);
  for (const Image& f : in) writer.add_frame(f);
  EXPECT_EQ(writer.frames(), 6);
  writer.finish();
  const Decoded d = decode(file);
  fs::remove(file);
  ASSERT_EQ(d.frames.size(), in.size());
  EXPECT_EQ(d.width, ext == "mp4" ? (in[0].width() + 1) / 2 * 2 : in[0].width());
  EXPECT_EQ(d.height, ext == "mp4" ? (in[0].height() + 1) / 2 * 2 : in[0].height());
  const double first = mean_difference(in.front(), d.frames.front());
  const double last = mean_difference(in.back(), d.frames.back());
  EXPECT_LT(first, 3.0);
  EXPECT_LT(last, 3.0);
  EXPECT_LT(first, mean_difference(in.back(), d.frames.front()));
  EXPECT_LT(last, mean_difference(in.front(), d.frames.back()));
}

TEST_P(Animation, TheSameFramesGiveTheSameBytes) {
  const std::string ext = GetParam();
  const std::vector<Image> in = frames(160);
  std::string bytes[2];
  for (std::string& b : bytes) {
    AnimationWriter writer(std::string("x.") + ext, in[0].width(), in[0].height(), 25);
    for (const Image& f : in) writer.add_frame(f);
    b = writer.bytes();
  }
  EXPECT_GT(bytes[0].size(), 100u);
  EXPECT_EQ(bytes[0], bytes[1]);
}

INSTANTIATE_TEST_SUITE_P(Formats, Animation, ::testing::Values("mp4", "gif"));

// A run's animation: every `every`-th step and the last, each decoded frame the frame
// run_animation_frame draws (a region with holes, a moving density).
TEST(RunAnimation, EncodesTheRunsFrames) {
  const Region Q({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, {{{0.4, 0.4}, {0.7, 0.4}, {0.7, 0.7}, {0.4, 0.7}}});
  MovingGaussianComponent g;
  g.start = {1.0, Vec2(0.3, 1.5), Eigen::Matrix2d::Identity() * 0.02};
  g.velocity = Vec2(0.6, -0.6);
  const MovingGaussianMixture phi({g});
  Trajectories run;
  run.times = {0.0, 0.5, 1.0};
  for (double t : run.times) run.positions.push_back({{0.2 + t / 4, 0.2}, {1.5, 0.3}, {0.3, 1.6 - t / 4}, {0.9, 0.5}});
  const CostSeries cost{run.times, {0.5, 0.45, 0.4}};
  FigureStyle style;
  style.width = 120;
  AnimationContent content;
  content.density_over_time = &phi;
  const fs::path file = fs::temp_directory_path() / ("hovcov_run_anim_" + std::to_string(::getpid()) + ".gif");
  EXPECT_EQ(write_run_animation(file.string(), Q, 2, run, cost, style, content, 5, 2), 2);  // steps 0 and 2
  const Decoded d = decode(file);
  fs::remove(file);
  ASSERT_EQ(d.frames.size(), 2u);
  const Image first = run_animation_frame(Q, 2, run, cost, style, content, 0, 2);
  const Image last = run_animation_frame(Q, 2, run, cost, style, content, 2, 2);
  EXPECT_LT(mean_difference(first, d.frames[0]), 3.0);
  EXPECT_LT(mean_difference(last, d.frames[1]), 3.0);
  EXPECT_LT(mean_difference(last, d.frames[1]), mean_difference(first, d.frames[1]));
}

TEST(AnimationInput, IsChecked) {
  EXPECT_THROW(AnimationWriter("a.avi", 10, 10, 10), InvalidInput);
  EXPECT_THROW(AnimationWriter("a.mp4", 1, 10, 10), InvalidInput);
  EXPECT_THROW(AnimationWriter("a.gif", 10, 10, 0), InvalidInput);
  AnimationWriter w("a.gif", 10, 10, 10);
  EXPECT_THROW(w.add_frame(Image(11, 10)), InvalidInput);
  EXPECT_THROW(w.bytes(), InvalidInput) << "no frames";
  w.add_frame(Image(10, 10));
  EXPECT_FALSE(w.bytes().empty());
  EXPECT_THROW(w.add_frame(Image(10, 10)), InvalidInput) << "finished";
  EXPECT_EQ(animation_format("x/y.GIF"), AnimationFormat::gif);
}

}  // namespace
}  // namespace hovcov::render
