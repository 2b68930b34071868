#pragma once
// DIR/video.mp4 from the frames of a run: ffmpeg as a child process with a
// fixed argument list (no shell), H.264 (libx264) when ffmpeg has it, MPEG-4
// Part 2 otherwise, yuv420p so that any player shows it.

#include <string>
#include <vector>

namespace testbed::runner {

/// The full path of `program` in a directory of $PATH, or empty if none
/// holds an executable file of that name.
std::string FindOnPath(const std::string& program);

/// Runs `argv` (argv[0] a full path) with stdout and stderr into `log_path`
/// and waits; its exit status, or 128 + the signal that ended it. Throws
/// std::runtime_error if it cannot be started.
int RunProcess(const std::vector<std::string>& argv, const std::string& log_path);

/// Encodes `frames_dir`/frame_00000.png … at `fps` into `mp4_path`
/// (through a temporary file renamed at the end: nothing half-written
/// stays). `ffmpeg` is the executable's full path. Throws
/// std::runtime_error with ffmpeg's last lines if it fails.
void EncodeVideo(const std::string& ffmpeg, const std::string& frames_dir, double fps,
                 const std::string& mp4_path);

}  // namespace testbed::runner
