#include "sim/render/frame_sequence_writer.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace testbed::sim {
namespace {

const FrameSequenceWriter::Options& Validated(const FrameSequenceWriter::Options& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("FrameSequenceWriter: " + why);
  return options;
}

}  // namespace

bool FrameSequenceWriter::Options::IsValid(std::string* why) const {
  auto fail = [why](const std::string& message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (first_index < 0) return fail("first_index must be >= 0, got " + std::to_string(first_index));
  if (worker_threads < 1 || worker_threads > 64) {
    return fail("worker_threads must be in [1, 64], got " + std::to_string(worker_threads));
  }
  if (queue_capacity < 1) {
    return fail("queue_capacity must be >= 1, got " + std::to_string(queue_capacity));
  }
  if (png_compression_level < 0 || png_compression_level > 9) {
    return fail("png_compression_level must be in [0, 9], got " +
                std::to_string(png_compression_level));
  }
  return true;
}

std::string FrameSequenceWriter::FrameFileName(int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%05d.png", index);
  return name;
}

FrameSequenceWriter::FrameSequenceWriter(const std::string& directory)
    : FrameSequenceWriter(directory, Options()) {}

FrameSequenceWriter::FrameSequenceWriter(const std::string& directory, const Options& options)
    : directory_(directory), options_(Validated(options)), next_index_(options.first_index) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec || !std::filesystem::is_directory(directory_)) {
    throw std::runtime_error("FrameSequenceWriter: cannot create directory " + directory_ + ": " +
                             (ec ? ec.message() : "a non-directory is in the way"));
  }
  try {
    for (int i = 0; i < options_.worker_threads; ++i) {
      workers_.emplace_back([this] { WorkerLoop(); });
    }
  } catch (...) {
    // Stop the workers already started before the members they use go away.
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closing_ = true;
    }
    has_work_.notify_all();
    for (std::thread& t : workers_) t.join();
    throw;
  }
}

FrameSequenceWriter::~FrameSequenceWriter() {
  bool owner_saw_error = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    owner_saw_error = error_reported_;
  }
  try {
    Finish();
  } catch (const std::exception& e) {
    // Destructors must not throw; still do not lose an error nobody has seen.
    if (!owner_saw_error) {
      std::cerr << "FrameSequenceWriter(" << directory_ << "): " << e.what() << "\n";
    }
  } catch (...) {
    if (!owner_saw_error) std::cerr << "FrameSequenceWriter(" << directory_ << "): unknown error\n";
  }
}

void FrameSequenceWriter::RethrowErrorLocked() {
  error_reported_ = true;
  std::rethrow_exception(first_error_);
}

void FrameSequenceWriter::Push(Image&& image) {
  if (image.width <= 0 || image.height <= 0 || image.rgb.empty()) {
    throw std::invalid_argument("FrameSequenceWriter::Push: image has no pixels");
  }
  std::unique_lock<std::mutex> lock(mutex_);
  if (closing_) throw std::logic_error("FrameSequenceWriter::Push after Finish");
  has_space_.wait(lock, [this] {
    return first_error_ || queue_.size() < static_cast<std::size_t>(options_.queue_capacity);
  });
  if (first_error_) RethrowErrorLocked();
  queue_.push_back(Job{next_index_++, std::move(image)});
  lock.unlock();
  has_work_.notify_one();
}

void FrameSequenceWriter::Finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  has_work_.notify_all();
  if (!finished_) {
    for (std::thread& t : workers_) t.join();
    finished_ = true;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (first_error_) RethrowErrorLocked();
}

void FrameSequenceWriter::WorkerLoop() {
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      has_work_.wait(lock, [this] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;  // closing and drained
      job = std::move(queue_.front());
      queue_.pop_front();
      if (first_error_) {
        // After the first failure the remaining frames are discarded.
        continue;
      }
    }
    has_space_.notify_one();
    try {
      const std::filesystem::path path =
          std::filesystem::path(directory_) / FrameFileName(job.index);
      WritePng(path.string(), job.image, options_.png_compression_level);
      frames_written_.fetch_add(1);
    } catch (...) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!first_error_) first_error_ = std::current_exception();
      }
      has_space_.notify_all();  // wake a blocked Push so it can report the error
    }
  }
}

}  // namespace testbed::sim
