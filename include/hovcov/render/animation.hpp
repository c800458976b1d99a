// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Animations: frames (Images) encoded in memory with FFmpeg's libraries (libavcodec,
/// libavformat, libswscale) into an H.264 MP4 (libx264, yuv420p, CRF 18) or a GIF (one palette
/// of at most 256 colours for the whole animation, taken from the first frame), then written
/// whole or not at all. No frame touches the disk and no external program runs.
///
/// Deterministic: the same frames give the same bytes (bit-exact flags, no creation time,
/// the encoder on one thread whatever the machine's core count).
///
/// Frames of odd width or height are padded by one column or row (a copy of the last) for
/// yuv420p; the GIF keeps the frames' size.
///
/// Thread-safety: one AnimationWriter per thread; distinct writers are independent.
#include <memory>
#include <string>

#include "hovcov/render/image.hpp"

namespace hovcov::render {

/// The formats of animations.
enum class AnimationFormat { mp4, gif };
/// @param path  ends in .mp4 or .gif (any letter case).
/// @throws InvalidInput  naming the file, for any other ending.
AnimationFormat animation_format(const std::string& path);

/// Collects frames and writes the animation at finish().
class AnimationWriter {
 public:
  /// @param path    the file to write at finish(), .mp4 or .gif.
  /// @param width   frame width in pixels, 2..16384.
  /// @param height  frame height, 2..16384.
  /// @param fps     frames per second, 1..120.
  /// @throws InvalidInput  for a bad name, size or rate.
  /// @throws std::runtime_error  if FFmpeg lacks the encoder (libx264, gif) or fails to start.
  AnimationWriter(std::string path, int width, int height, int fps);
  ~AnimationWriter();
  AnimationWriter(const AnimationWriter&) = delete;
  AnimationWriter& operator=(const AnimationWriter&) = delete;

  /// Encodes one frame (kept in memory, compressed).
  /// @param frame  width x height as given to the constructor.
  /// @throws InvalidInput  for another size.  @throws std::runtime_error  the encoder fails.
  void add_frame(const Image& frame);
  /// @return the frames added so far.
  int frames() const;
  /// Flushes the encoder and writes the file (at least one frame must have been added).
  /// @throws InvalidInput  no frames.  @throws io::IoError  the file cannot be written.
  void finish();
  /// The encoded bytes of the frames so far as a whole file (flushing the encoder: no frame can
  /// be added after it); what finish() writes.
  std::string bytes();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace hovcov::render
