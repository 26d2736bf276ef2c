// Video and still-image output through ffmpeg (a separate process fed RGB
// frames through a pipe). MP4 files are written under a temporary name and
// renamed when ffmpeg has finished successfully, so a failed run never
// leaves a file that looks complete.
#ifndef KUBIR_RENDER_VIDEO_ENCODER_H_
#define KUBIR_RENDER_VIDEO_ENCODER_H_

#include <sys/types.h>

#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace kubir::render {

enum class VideoFormat {
  kMp4,        // H.264 (libx264, yuv420p) in the container of the extension
  kPngFrames,  // path is a folder; writes path/frame_%06d.png from 000000
};

// Streams frames to ffmpeg from a writer thread through a small bounded
// queue, so the caller renders the next frame while the last is piped.
class VideoEncoder {
 public:
  static constexpr int kDefaultQueueFrames = 4;

  // Checks, then starts ffmpeg. Throws kubir::Error if ffmpeg is not on
  // PATH, the output folder does not exist or is not writable, the
  // extension is not .mp4/.mkv/.mov, or (MP4) width or height is odd.
  VideoEncoder(const std::string& path, int width, int height, double fps,
               VideoFormat format = VideoFormat::kMp4,
               int queue_frames = kDefaultQueueFrames);
  // Without Close(): stops ffmpeg and removes the temporary file.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Queues one frame (width*height*3 bytes, RGB, top row first; copied).
  // Blocks while the queue is full. Throws kubir::Error if ffmpeg failed.
  void AddFrame(const unsigned char* rgb);

  // Writes the queued frames, waits for ffmpeg, checks its exit status and
  // renames the file into place. Throws kubir::Error (with ffmpeg's
  // message) on failure; the temporary file is removed then.
  void Close();

  int frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  void WriterLoop();
  void Abort();
  std::string FfmpegLog() const;

  std::string path_;
  std::string temp_path_;  // where ffmpeg writes (MP4); "" for PNG frames
  std::string log_path_;   // ffmpeg's stderr
  size_t frame_bytes_;
  int frames_ = 0;
  pid_t pid_ = -1;
  int fd_ = -1;  // write end of ffmpeg's stdin
  bool closed_ = false;

  // ring of frame buffers shared with the writer thread
  std::vector<std::vector<unsigned char>> slots_;
  int head_ = 0;   // next slot to write to the pipe
  int count_ = 0;  // filled slots
  bool closing_ = false;
  bool abort_ = false;
  bool failed_ = false;
  std::string error_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::thread writer_;
};

// Writes one RGB frame (top row first) as a PNG through ffmpeg, via a
// temporary name. Throws kubir::Error like VideoEncoder.
void WritePng(const std::string& path, const unsigned char* rgb, int width,
              int height);

}  // namespace kubir::render

#endif  // KUBIR_RENDER_VIDEO_ENCODER_H_
