// Reading posed RGB-D sequences with their front-end detections.
//
// Two layouts are detected from the folder itself:
//  - "fsg-sequence" (the project's own, docs/sequence-format.md): manifest.json
//    plus images and per-frame detection files;
//  - "7scenes" (7-Scenes / 3DMatch): frame-XXXXXX.color.jpg|png, .depth.png
//    (mm), .pose.txt (4x4 camera-to-world), camera-intrinsics.txt (3x3),
//    optional gravity-direction.txt; no detections unless a folder is given.
//
// Every frame is validated as it is read (contract "Bad input"); problems are
// thrown as SequenceError whose message names the file, the frame and the field.
#pragma once

#include "engine/frame.h"
#include "engine/interactability.h"

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsg {

// A sequence or frame that does not satisfy the contract.
class SequenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReadOptions {
  bool read_rgb{true};           // false: Frame::rgb stays empty (faster)
  bool skip_bad_frames{false};   // read_frame_or_skip() warns and skips instead of throwing
  // 7-Scenes only: folder with one "<frame id>.json" detections file per frame
  // (fsg-detections format); frames without a file have no detections.
  std::string detections_folder;
  // 7-Scenes only: resample colour into the depth camera's image (see
  // docs/sequence-format.md, "7-Scenes colour"); false keeps the raw JPG.
  bool register_colour{true};
  // Where warnings about skipped frames go; default: standard error.
  std::function<void(const std::string&)> warn;
};

class SequenceReader {
 public:
  virtual ~SequenceReader() = default;

  // Detects the layout of `folder` and reads its frame list. Throws
  // SequenceError when the folder is not a sequence or its manifest is broken.
  static std::unique_ptr<SequenceReader> open(const std::string& folder, const ReadOptions& options = {});

  const SequenceInfo& info() const { return info_; }
  const std::string& folder() const { return folder_; }
  const ReadOptions& options() const { return options_; }
  // The manifest's frame id of frame i (no file is read).
  virtual const std::string& frame_id(std::size_t i) const = 0;

  // Reads and validates frame i (0-based). Throws SequenceError.
  virtual Frame read_frame(std::size_t i) const = 0;
  // Like read_frame, but with skip_bad_frames set a bad frame is reported via
  // options().warn and std::nullopt is returned.
  std::optional<Frame> read_frame_or_skip(std::size_t i) const;

  // Reads every frame and returns all problems found, one message per bad
  // frame (empty: the sequence is valid).
  std::vector<std::string> validate() const;

  // Optional companions named by the manifest ("" when absent), as full paths.
  const std::string& ground_truth_path() const { return ground_truth_path_; }
  // The sequence's interactability map, read and checked when the reader opened (none: not named).
  const std::optional<InteractabilityMap>& interactability() const { return interactability_; }

 protected:
  SequenceReader(std::string folder, ReadOptions options);
  std::string folder_;
  ReadOptions options_;
  SequenceInfo info_;
  std::string ground_truth_path_;
  std::optional<InteractabilityMap> interactability_;
};

// An interactability map file (docs/sequence-format.md); throws SequenceError
// naming the file and the key (unknown sections, a remote without targets, ...).
InteractabilityMap read_interactability_file(const std::string& path);

}  // namespace fsg
