#include "io/MovieProbe.h"

#include <memory>
#include <stdexcept>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
}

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

// Receives every frame the decoder has ready; returns how many.
int drain(Demuxer& d) {
  int n = 0;
  while (avcodec_receive_frame(d.decoder, d.frame) == 0) {
    ++n;
    av_frame_unref(d.frame);
  }
  return n;
}

}  // namespace

MovieProbe MovieProbe::read(const std::string& path) {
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
      probe.frames += drain(d);
    av_packet_unref(d.packet);
  }
  avcodec_send_packet(d.decoder, nullptr);  // flush the delayed frames
  probe.frames += drain(d);
  return probe;
}

}  // namespace cardio
