#include "runner/run/video_encoder.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "models/description/text_file.h"
#include "runner/run/interrupt.h"

extern char** environ;

namespace testbed::runner {
namespace {

namespace fs = std::filesystem;

// ffmpeg's log, or why it could not be read (a message's tail either way).
std::string ReadLog(const std::string& path) {
  std::string text, why;
  return models::ReadSmallTextFile(path, &text, &why) ? text : "(ffmpeg's log: " + why + ")";
}

// The last `lines` lines of `text`, for an error message.
std::string Tail(const std::string& text, int lines) {
  size_t at = text.size();
  while (at > 0 && (text[at - 1] == '\n' || text[at - 1] == '\r')) --at;
  const size_t end = at;
  for (int n = 0; n < lines && at > 0; ++n) {
    at = text.rfind('\n', at - 1);
    if (at == std::string::npos) {
      at = 0;
      break;
    }
  }
  return text.substr(at == 0 ? 0 : at + 1, end - (at == 0 ? 0 : at + 1));
}

}  // namespace

std::string FindOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr || program.empty()) return "";
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    // An empty entry is the current directory.
    const fs::path candidate = (dir.empty() ? fs::path(".") : fs::path(dir)) / program;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate.string();
  }
  return "";
}

int RunProcess(const std::vector<std::string>& argv, const std::string& log_path) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(error));
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR)
      throw std::runtime_error("waiting for " + argv[0] + ": " + std::strerror(errno));
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + WTERMSIG(status);
}

void EncodeVideo(const std::string& ffmpeg, const std::string& frames_dir, double fps,
                 const std::string& mp4_path) {
  const fs::path out(mp4_path);
  const std::string log = (out.parent_path() / ".video.log").string();
  const std::string partial = (out.parent_path() / ".video.partial.mp4").string();
  // H.264 if this ffmpeg was built with it (Debian's is), else MPEG-4.
  RunProcess({ffmpeg, "-hide_banner", "-encoders"}, log);
  const bool x264 = ReadLog(log).find(" libx264 ") != std::string::npos;
  char rate[32];
  std::snprintf(rate, sizeof(rate), "%.6g", fps);
  std::vector<std::string> args = {
      ffmpeg,       "-nostdin", "-hide_banner",
      "-loglevel",  "error",    "-y",
      "-framerate", rate,       "-start_number",
      "0",          "-i",       (fs::path(frames_dir) / "frame_%05d.png").string()};
  if (x264) {
    args.insert(args.end(), {"-c:v", "libx264", "-preset", "veryfast", "-crf", "23"});
  } else {
    args.insert(args.end(), {"-c:v", "mpeg4", "-q:v", "4"});
  }
  // yuv420p needs even sizes: pad an odd width or height by one pixel.
  args.insert(args.end(), {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p",
                           "-movflags", "+faststart", "-f", "mp4", partial});
  const int status = RunProcess(args, log);
  const std::string output = ReadLog(log);
  std::error_code ec;
  fs::remove(log, ec);
  if (status != 0) {
    fs::remove(partial, ec);
    ThrowIfInterrupted();  // Ctrl-C reached ffmpeg too: the run was stopped
    throw std::runtime_error("ffmpeg could not encode " + mp4_path + " (exit status " +
                             std::to_string(status) + "): " + Tail(output, 3));
  }
  fs::rename(partial, out);
}

}  // namespace testbed::runner
