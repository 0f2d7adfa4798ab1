#include "io/export/MovieWriter.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace cardio {

struct MovieWriter::Codec {
  const AVCodec* encoder = nullptr;
  AVFormatContext* format = nullptr;
  AVCodecContext* context = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scale = nullptr;
  std::vector<uint8_t> rgb;  // one frame, top row first, as swscale reads it
  bool fileOpen = false;

  ~Codec() {
    sws_freeContext(scale);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&context);
    if (format && fileOpen) avio_closep(&format->pb);
    avformat_free_context(format);
  }
};

namespace {

std::string errorText(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

const AVCodec* h264Encoder() {
  if (const AVCodec* x264 = avcodec_find_encoder_by_name("libx264")) return x264;
  return avcodec_find_encoder(AV_CODEC_ID_H264);
}

uint8_t byte(float v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); }

}  // namespace

void MovieWriter::fail(const std::string& what, int code) const {
  throw std::runtime_error("movie " + path_ + ": " + what +
                           (code < 0 ? ": " + errorText(code) : ""));
}

MovieWriter::MovieWriter(const std::string& path, const MovieFormat& format)
    : path_(path), format_(format), codec_(std::make_unique<Codec>()) {
  const int w = format.width, h = format.height;
  if (w <= 0 || h <= 0 || w % 2 || h % 2)
    throw std::invalid_argument("movie " + path +
                                ": H.264 (YUV 4:2:0) needs an even width and "
                                "height, got " +
                                std::to_string(w) + "x" + std::to_string(h));
  if (!(format.fps > 0 && format.fps <= 240))
    throw std::invalid_argument("movie " + path + ": frame rate must be in (0, 240] fps");
  try {
    open();
  } catch (...) {
    const bool created = codec_->fileOpen;
    codec_.reset();
    std::error_code ignored;
    if (created) std::filesystem::remove(path_, ignored);
    throw;
  }
}

void MovieWriter::open() {
  const int w = format_.width, h = format_.height;
  const MovieFormat& format = format_;
  const std::string& path = path_;
  Codec& c = *codec_;
  av_log_set_level(AV_LOG_ERROR);  // libx264's statistics are noise on the command's stderr
  c.encoder = h264Encoder();
  if (!c.encoder) fail("this libavcodec has no H.264 encoder (install libavcodec with libx264)", 0);
  int code = avformat_alloc_output_context2(&c.format, nullptr, "mp4", path.c_str());
  if (code < 0 || !c.format) fail("no MP4 muxer", code);
  c.stream = avformat_new_stream(c.format, nullptr);
  c.context = avcodec_alloc_context3(c.encoder);
  if (!c.stream || !c.context) fail("out of memory", 0);
  const AVRational rate = av_d2q(format.fps, 100000);
  c.context->width = w;
  c.context->height = h;
  c.context->pix_fmt = AV_PIX_FMT_YUV420P;
  // What libswscale converts to by default, tagged so that players convert back the same way.
  c.context->color_range = AVCOL_RANGE_MPEG;
  c.context->colorspace = AVCOL_SPC_SMPTE170M;
  c.context->time_base = av_inv_q(rate);
  c.context->framerate = rate;
  c.context->gop_size = std::max(1, static_cast<int>(std::lround(2 * format.fps)));
  if (c.format->oformat->flags & AVFMT_GLOBALHEADER)
    c.context->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  // The constant rate factor is libx264's; other encoders have no such option.
  av_opt_set_double(c.context->priv_data, "crf", format.crf, 0);
  av_opt_set(c.context->priv_data, "preset", "medium", 0);
  code = avcodec_open2(c.context, c.encoder, nullptr);
  if (code < 0) fail(std::string("cannot open encoder ") + c.encoder->name, code);
  code = avcodec_parameters_from_context(c.stream->codecpar, c.context);
  if (code < 0) fail("cannot set stream parameters", code);
  c.stream->time_base = c.context->time_base;
  c.stream->avg_frame_rate = rate;
  code = avio_open(&c.format->pb, path.c_str(), AVIO_FLAG_WRITE);
  if (code < 0) fail("cannot create the file", code);
  c.fileOpen = true;
  code = avformat_write_header(c.format, nullptr);
  if (code < 0) fail("cannot write the MP4 header", code);

  c.frame = av_frame_alloc();
  c.packet = av_packet_alloc();
  if (!c.frame || !c.packet) fail("out of memory", 0);
  c.frame->format = AV_PIX_FMT_YUV420P;
  c.frame->width = w;
  c.frame->height = h;
  code = av_frame_get_buffer(c.frame, 0);
  if (code < 0) fail("cannot allocate a frame", code);
  c.scale = sws_getContext(w, h, AV_PIX_FMT_RGB24, w, h, AV_PIX_FMT_YUV420P,
                           SWS_BICUBIC | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
  if (!c.scale) fail("no RGB to YUV 4:2:0 conversion", 0);
  c.rgb.resize(static_cast<std::size_t>(3) * w * h);
}

MovieWriter::~MovieWriter() {
  if (!closed_) abandon();
}

std::string MovieWriter::encoderName() const { return codec_ ? codec_->encoder->name : ""; }

void MovieWriter::addFrame(const RgbaImage& image) {
  const int w = format_.width, h = format_.height;
  if (closed_) fail("frame added after the movie was closed", 0);
  if (image.width() != w || image.height() != h)
    throw std::invalid_argument("movie " + path_ + ": frame of " + std::to_string(image.width()) +
                                "x" + std::to_string(image.height()) + ", expected " +
                                std::to_string(w) + "x" + std::to_string(h));
  Codec& c = *codec_;
  // RgbaImage row 0 is the bottom row; the movie's first row is the top one.
  for (int y = 0; y < h; ++y) {
    uint8_t* row = &c.rgb[static_cast<std::size_t>(3) * w * (h - 1 - y)];
    for (int x = 0; x < w; ++x)
      for (int ch = 0; ch < 3; ++ch) row[3 * x + ch] = byte(image.pixel(x, y)[ch]);
  }
  int code = av_frame_make_writable(c.frame);
  if (code < 0) fail("cannot write a frame", code);
  const uint8_t* source[1] = {c.rgb.data()};
  const int stride[1] = {3 * w};
  sws_scale(c.scale, source, stride, 0, h, c.frame->data, c.frame->linesize);
  c.frame->pts = frames_;
  code = avcodec_send_frame(c.context, c.frame);
  if (code < 0) fail("cannot encode frame " + std::to_string(frames_), code);
  ++frames_;
  encode(false);
}

// Moves every packet the encoder has ready into the file.
void MovieWriter::encode(bool flush) {
  Codec& c = *codec_;
  for (;;) {
    const int code = avcodec_receive_packet(c.context, c.packet);
    if (code == AVERROR(EAGAIN) || code == AVERROR_EOF) return;
    if (code < 0) fail("encoding failed", code);
    av_packet_rescale_ts(c.packet, c.context->time_base, c.stream->time_base);
    if (c.packet->duration == 0)
      c.packet->duration = av_rescale_q(1, c.context->time_base, c.stream->time_base);
    c.packet->stream_index = c.stream->index;
    const int written = av_interleaved_write_frame(c.format, c.packet);
    if (written < 0) fail(flush ? "cannot write the last frames" : "cannot write a frame", written);
  }
}

void MovieWriter::finish() {
  if (closed_) return;
  Codec& c = *codec_;
  int code = avcodec_send_frame(c.context, nullptr);  // enter draining
  if (code < 0) fail("cannot flush the encoder", code);
  encode(true);
  code = av_write_trailer(c.format);
  if (code < 0) fail("cannot write the MP4 trailer", code);
  code = avio_closep(&c.format->pb);
  c.fileOpen = false;
  closed_ = true;
  if (code < 0) fail("cannot close the file", code);
}

void MovieWriter::abandon() {
  closed_ = true;
  codec_.reset();  // closes the file
  std::error_code ignored;
  std::filesystem::remove(path_, ignored);
}

}  // namespace cardio
