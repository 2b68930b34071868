#pragma once
// Numbered PNG frames written by background threads, so encoding never stalls
// the render loop.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "sim/render/image.h"
#include "sim/render/png_writer.h"

namespace testbed::sim {

/// Writes pushed frames as <directory>/frame_00000.png, frame_00001.png, ...
/// (zero-padded to 5 digits, so names sort correctly up to 99999; consecutive
/// from Options::first_index in Push order) using WritePng on worker threads.
///
/// Memory is bounded: at most queue_capacity frames wait in the queue plus one
/// per worker being encoded; Push blocks while the queue is full
/// (back-pressure), so a renderer faster than the encoders slows down instead
/// of growing the queue.
///
/// Errors: the first failure of any worker (e.g. disk full, directory
/// removed) stops further writing; that exception is rethrown by the next Push
/// and by Finish (and every later call). Push and Finish are meant to be
/// called from one producer thread.
class FrameSequenceWriter {
 public:
  /// Construction parameters.
  struct Options {
    int first_index = 0;     ///< number in the first file name, >= 0
    int worker_threads = 1;  ///< PNG encoder threads, in [1, 64]
    int queue_capacity = 4;  ///< frames waiting for a worker, >= 1
    /// zlib level in [0, 9] passed to WritePng; lower is faster and larger.
    int png_compression_level = kPngCompressionLevel;

    /// True if every field is in range; otherwise false and, if `why` is not
    /// null, a sentence naming the offending field and value.
    bool IsValid(std::string* why) const;
  };

  /// Same as the two-argument form with default Options.
  explicit FrameSequenceWriter(const std::string& directory);
  /// Creates `directory` (and parents) if missing and starts the workers.
  /// Throws std::invalid_argument for invalid options and std::runtime_error
  /// if the directory cannot be created (the message names it and the reason).
  FrameSequenceWriter(const std::string& directory, const Options& options);
  /// Finishes writing like Finish() but never throws; an error that was never
  /// reported through Push or Finish is printed to stderr.
  ~FrameSequenceWriter();

  FrameSequenceWriter(const FrameSequenceWriter&) = delete;
  FrameSequenceWriter& operator=(const FrameSequenceWriter&) = delete;
  FrameSequenceWriter(FrameSequenceWriter&&) = delete;
  FrameSequenceWriter& operator=(FrameSequenceWriter&&) = delete;

  /// Queues `image` as the next frame; blocks while the queue is full.
  /// Throws the first worker error if one has occurred (the frame is then not
  /// queued), std::invalid_argument for an image with no pixels, and
  /// std::logic_error after Finish().
  void Push(Image&& image);

  /// Waits until every queued frame is written and the workers have stopped,
  /// then rethrows the first worker error, if any. Idempotent.
  void Finish();

  /// Frames completely written so far (each one renamed into place).
  int frames_written() const { return frames_written_.load(); }

  /// The output directory as given to the constructor.
  const std::string& directory() const { return directory_; }

  /// File name (without directory) of frame `index`, e.g. "frame_00042.png".
  static std::string FrameFileName(int index);

 private:
  struct Job {
    int index = 0;
    Image image;
  };

  void WorkerLoop();
  // Rethrows first_error_ (and marks it reported); requires mutex_ held.
  void RethrowErrorLocked();

  const std::string directory_;
  const Options options_;

  mutable std::mutex mutex_;
  std::condition_variable has_work_;   // queue non-empty or closing
  std::condition_variable has_space_;  // queue below capacity or failed
  std::deque<Job> queue_;
  int next_index_;
  bool closing_ = false;
  bool finished_ = false;
  std::exception_ptr first_error_;
  bool error_reported_ = false;
  std::atomic<int> frames_written_{0};
  std::vector<std::thread> workers_;
};

}  // namespace testbed::sim
