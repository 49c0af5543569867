#include "app/export/mp4_encoder.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "render/core/atomic_file.h"

namespace eyetooth {

std::string findFfmpeg() {
  const char* path = std::getenv("PATH");
  const std::string p = path ? path : "";
  size_t start = 0;
  while (start <= p.size()) {
    const size_t end = p.find(':', start);
    const std::string dir = p.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const std::string cand = (dir.empty() ? std::string(".") : dir) + "/ffmpeg";
    if (access(cand.c_str(), X_OK) == 0) return cand;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return "";
}

int runProcess(const std::vector<std::string>& argv, int fd3) {
  std::vector<char*> a;
  for (auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
  a.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    // dup2 clears close-on-exec on the copy, but is a no-op when the file already is fd 3 (a
    // process with few open files): then clear the flag itself, or exec would close it.
    if (fd3 == 3) {
      if (fcntl(3, F_SETFD, 0) < 0) _exit(127);
    } else if (fd3 >= 0 && dup2(fd3, 3) < 0) {
      _exit(127);
    }
    execv(a[0], a.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string ffmpegPattern(const FramePattern& p) {
  auto esc = [](const std::string& s) {
    std::string o;
    for (char c : s) o += c == '%' ? std::string("%%") : std::string(1, c);
    return o;
  };
  return esc(p.prefix()) + (p.padding() > 0 ? "%0" + std::to_string(p.padding()) + "d" : std::string("%d")) +
         esc(p.suffix());
}

void encodeMp4(const std::string& ffmpeg, const FramePattern& frames, const FrameRange& range, double fps,
               const std::string& mp4Path) {
  AtomicFile file(mp4Path);  // O_EXCL | O_NOFOLLOW temporary, handed to ffmpeg as fd 3
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  const int code = runProcess({ffmpeg, "-hide_banner", "-loglevel", "error", "-nostdin", "-y", "-framerate", rate,
                               "-start_number", std::to_string(range.first), "-i", ffmpegPattern(frames),
                               "-frames:v", std::to_string(range.count()), "-vf",
                               // Rec.709 matrix and limited range for the RGB -> YUV step (swscale's
                               // default is BT.601), and the stream tagged to match, so players and
                               // editors decode the colours the frames hold.
                               "pad=ceil(iw/2)*2:ceil(ih/2)*2,scale=out_color_matrix=bt709:out_range=tv",
                               "-c:v", "libx264", "-pix_fmt", "yuv420p", "-colorspace", "bt709",
                               "-color_primaries", "bt709", "-color_trc", "bt709", "-color_range", "tv",
                               "-crf", "18", "-f", "mp4", "/dev/fd/3"},
                              file.fd());
  if (code != 0)
    throw std::runtime_error("ffmpeg failed (exit " + std::to_string(code) + ") encoding '" + mp4Path + "'");
  file.commit();
}

}  // namespace eyetooth
