#include "io/export/MovieProbe.h"

#include <memory>
#include <vector>
#include <stdexcept>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libswscale/swscale.h>
}

#include <functional>

namespace cardio {
namespace {

struct Demuxer {
  AVFormatContext* format = nullptr;
  AVCodecContext* decoder = nullptr;
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  ~Demuxer() {
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&decoder);
    avformat_close_input(&format);
  }
};

std::runtime_error failure(const std::string& path, const std::string& what, int code = 0) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  if (code < 0) av_strerror(code, text, sizeof text);
  return std::runtime_error("movie " + path + ": " + what +
                            (code < 0 ? std::string(": ") + text : ""));
}

using FrameVisitor = std::function<void(const AVFrame&)>;

// Receives every frame the decoder has ready, showing each to `visit`; returns how many.
int drain(Demuxer& d, const FrameVisitor& visit) {
  int n = 0;
  while (avcodec_receive_frame(d.decoder, d.frame) == 0) {
    ++n;
    visit(*d.frame);
    av_frame_unref(d.frame);
  }
  return n;
}

// Opens `path`, fills the probe's stream fields and decodes every frame of its video stream.
MovieProbe decode(const std::string& path, const FrameVisitor& visit) {
  Demuxer d;
  int code = avformat_open_input(&d.format, path.c_str(), nullptr, nullptr);
  if (code < 0) throw failure(path, "cannot open", code);
  code = avformat_find_stream_info(d.format, nullptr);
  if (code < 0) throw failure(path, "cannot read the stream information", code);
  const AVCodec* codec = nullptr;
  const int index = av_find_best_stream(d.format, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (index < 0 || !codec) throw failure(path, "no decodable video stream", index);
  const AVStream* stream = d.format->streams[index];
  d.decoder = avcodec_alloc_context3(codec);
  if (!d.decoder || avcodec_parameters_to_context(d.decoder, stream->codecpar) < 0 ||
      (code = avcodec_open2(d.decoder, codec, nullptr)) < 0)
    throw failure(path, "cannot open the decoder", code);

  MovieProbe probe;
  probe.width = stream->codecpar->width;
  probe.height = stream->codecpar->height;
  probe.codec = codec->name;
  probe.fps = av_q2d(stream->avg_frame_rate);
  probe.durationS = stream->duration != AV_NOPTS_VALUE
                        ? stream->duration * av_q2d(stream->time_base)
                        : double(d.format->duration) / AV_TIME_BASE;
  while (av_read_frame(d.format, d.packet) >= 0) {
    if (d.packet->stream_index == index && avcodec_send_packet(d.decoder, d.packet) == 0)
      probe.frames += drain(d, visit);
    av_packet_unref(d.packet);
  }
  avcodec_send_packet(d.decoder, nullptr);  // flush the delayed frames
  probe.frames += drain(d, visit);
  return probe;
}

RgbaImage toRgb(const AVFrame& frame) {
  const int w = frame.width, h = frame.height;
  SwsContext* scale =
      sws_getContext(w, h, static_cast<AVPixelFormat>(frame.format), w, h, AV_PIX_FMT_RGB24,
                     SWS_BICUBIC | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
  if (!scale) throw std::runtime_error("movie: no conversion of its frames to RGB");
  std::vector<uint8_t> rgb(static_cast<std::size_t>(3) * w * h);
  uint8_t* target[1] = {rgb.data()};
  const int stride[1] = {3 * w};
  sws_scale(scale, frame.data, frame.linesize, 0, h, target, stride);
  sws_freeContext(scale);
  RgbaImage image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const uint8_t* p = &rgb[3 * (static_cast<std::size_t>(h - 1 - y) * w + x)];
      float* q = image.pixel(x, y);
      for (int ch = 0; ch < 3; ++ch) q[ch] = p[ch] / 255.0f;
      q[3] = 1.0f;
    }
  return image;
}

}  // namespace

MovieProbe MovieProbe::read(const std::string& path) {
  return decode(path, [](const AVFrame&) {});
}

RgbaImage MovieProbe::frame(const std::string& path, int index) {
  RgbaImage image;
  int seen = 0;
  const MovieProbe probe = decode(path, [&](const AVFrame& f) {
    if (seen++ == index) image = toRgb(f);
  });
  if (image.empty())
    throw std::out_of_range("movie " + path + ": no frame " + std::to_string(index) + " (it has " +
                            std::to_string(probe.frames) + ")");
  return image;
}

}  // namespace cardio
