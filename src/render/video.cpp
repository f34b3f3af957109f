// The walk as an MP4: each video frame drawn with cairo and piped to ffmpeg as raw BGRA.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "fuzzygait/render/canvas.hpp"
#include "fuzzygait/render/filmstrip.hpp"
#include "text.hpp"
#include "video_encode.hpp"
#include "walk_scene.hpp"

namespace fuzzygait::render {
namespace {

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string ffmpeg_command(const VideoSettings& settings, const std::filesystem::path& output) {
  char size[64];
  std::snprintf(size, sizeof size, "%dx%d", settings.width_px, settings.height_px);
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", settings.fps);
  // yuv420p and even dimensions: what every player accepts.
  return shell_quote(settings.ffmpeg) + " -nostdin -hide_banner -loglevel error -y -f rawvideo -pix_fmt bgra -s " +
         size + " -r " + rate + " -i - -c:v libx264 -preset veryfast -crf 20 -pix_fmt yuv420p -f mp4 " +
         shell_quote(output.string());
}

void draw_video_frame(Canvas& canvas, const motion::Clip& clip, std::size_t frame, std::span<const Vec2> terrain) {
  const SceneView view = follow_view(clip, frame, 0, 0, canvas.width(), canvas.height(), 0.45);
  draw_walk_scene(canvas.context(), view, clip, frame, terrain);
  char label[64];
  std::snprintf(label, sizeof label, "t = %.2f s   frame %zu", clip.frames[frame].time_s, frame);
  cairo_set_source_rgb(canvas.context(), 0.15, 0.15, 0.15);
  draw_text(canvas.context(), label, {16, 22}, 16, Anchor::kLeft, true);
}

// While ffmpeg's pipe is open, a write after ffmpeg died must fail with EPIPE rather than kill the process:
// SIGPIPE is blocked in this thread only, and one raised meanwhile is consumed before unblocking.
class SigpipeBlock {
 public:
  SigpipeBlock() {
    sigemptyset(&pipe_signal_);
    sigaddset(&pipe_signal_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_signal_, &previous_);
  }
  ~SigpipeBlock() {
    const timespec no_wait{0, 0};
    while (sigtimedwait(&pipe_signal_, nullptr, &no_wait) > 0) {
    }
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }
  SigpipeBlock(const SigpipeBlock&) = delete;
  SigpipeBlock& operator=(const SigpipeBlock&) = delete;

 private:
  sigset_t pipe_signal_;
  sigset_t previous_;
};

}  // namespace

std::size_t video_frame_count(const motion::Clip& clip, double fps) {
  if (clip.frames.empty() || !(fps > 0)) return 0;
  const double duration = clip.frames.back().time_s - clip.frames.front().time_s;
  return static_cast<std::size_t>(std::floor(duration * fps + 1e-9)) + 1;
}

std::size_t clip_frame_at(const motion::Clip& clip, double time_s) {
  if (clip.frames.empty()) return 0;
  const double fps = clip.fps > 0 ? clip.fps : 60.0;
  const double index = std::round((time_s - clip.frames.front().time_s) * fps);
  if (index <= 0) return 0;
  return std::min(clip.frames.size() - 1, static_cast<std::size_t>(index));
}

std::string encode_video(const VideoSettings& settings, const std::filesystem::path& path, std::size_t total,
                         const std::function<void(Canvas&, std::size_t)>& draw, const Progress& progress) {
  if (total == 0) return "the walk has no frames to draw";
  if (settings.width_px % 2 || settings.height_px % 2 || settings.width_px <= 0 || settings.height_px <= 0)
    return "the video size must be positive and even, got " + std::to_string(settings.width_px) + "x" +
           std::to_string(settings.height_px);
  auto temporary = path;
  temporary += ".part" + std::to_string(::getpid()) + ".mp4";
  const SigpipeBlock sigpipe_block;
  FILE* pipe = ::popen(ffmpeg_command(settings, temporary).c_str(), "w");
  if (!pipe) return "cannot start " + settings.ffmpeg;
  Canvas canvas(settings.width_px, settings.height_px, ImageFormat::kPng);
  bool written = true;
  for (std::size_t i = 0; i < total && written; ++i) {
    draw(canvas, i);
    const unsigned char* pixels = canvas.pixels();
    for (int row = 0; row < settings.height_px && written; ++row) {
      const std::size_t bytes = std::size_t(settings.width_px) * 4;
      written = std::fwrite(pixels + std::size_t(row) * canvas.stride(), 1, bytes, pipe) == bytes;
    }
    if (progress) progress(i + 1, total);
  }
  const int status = ::pclose(pipe);
  std::error_code ec;
  if (!written || status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(temporary, ec);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127) return settings.ffmpeg + ": not found (install ffmpeg)";
    return path.string() + ": ffmpeg failed to encode the video (exit status " +
           std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    return path.string() + ": cannot replace: " + ec.message();
  }
  return {};
}

std::string render_video(const motion::Clip& clip, std::span<const Vec2> terrain, const VideoSettings& settings,
                         const std::filesystem::path& path, const Progress& progress) {
  if (clip.frames.empty()) return "the walk has no frames to draw";
  const auto draw = [&](Canvas& canvas, std::size_t i) {
    const double t = clip.frames.front().time_s + static_cast<double>(i) / settings.fps;
    draw_video_frame(canvas, clip, clip_frame_at(clip, t), terrain);
  };
  return encode_video(settings, path, video_frame_count(clip, settings.fps), draw, progress);
}

}  // namespace fuzzygait::render
