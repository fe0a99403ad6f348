#include "ingest/sequence/sequence_reader.h"

#include "ingest/sequence/hhofg_frontend.h"
#include "ingest/sequence/layouts.h"
#include "io/file.h"
#include "io/json_reader.h"

#include <filesystem>
#include <iostream>

namespace fsg {

SequenceReader::SequenceReader(std::string folder, ReadOptions options)
    : folder_(std::move(folder)), options_(std::move(options)) {
  if (!options_.warn) options_.warn = [](const std::string& m) { std::cerr << "warning: " << m << "\n"; };
}

std::unique_ptr<SequenceReader> SequenceReader::open(const std::string& folder, const ReadOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(folder, ec)) throw SequenceError("'" + folder + "' does not exist");
  if (!fs::is_directory(folder, ec)) throw SequenceError("'" + folder + "' is not a folder");
  // The seed paper's front end: a run folder (its sequence named in its
  // run_config.json), or a sequence with --detections RUN.
  if (!options.detections_folder.empty() && is_hhofg_run(options.detections_folder))
    return open_hhofg_run(options.detections_folder, folder, options);
  if (!fs::exists(fs::path(folder) / kManifestFile) && !fs::exists(fs::path(folder) / "camera-intrinsics.txt") &&
      is_hhofg_run(folder))
    return open_hhofg_run(folder, "", options);
  if (fs::exists(fs::path(folder) / kManifestFile)) return open_fsg_sequence(folder, options);
  if (fs::exists(fs::path(folder) / "camera-intrinsics.txt")) return open_seven_scenes(folder, options);
  throw SequenceError("'" + folder + "' is not a sequence: it has neither " + kManifestFile +
                      " (fsg-sequence) nor camera-intrinsics.txt (7-Scenes layout) nor frames/*.npz (a front-end run)");
}

std::optional<Frame> SequenceReader::read_frame_or_skip(std::size_t i) const {
  if (!options_.skip_bad_frames) return read_frame(i);
  try {
    return read_frame(i);
  } catch (const SequenceError& e) {
    options_.warn(std::string("skipping frame ") + frame_id(i) + ": " + e.what());
    return std::nullopt;
  }
}

std::vector<std::string> SequenceReader::validate() const {
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < info_.frame_count; ++i) {
    try {
      (void)read_frame(i);
    } catch (const SequenceError& e) {
      problems.push_back(e.what());
    }
  }
  return problems;
}

std::string sequence_folder_name(const std::string& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  if (ec) p = fs::absolute(folder).lexically_normal();
  std::string name = p.filename().string();
  if (name.empty()) name = p.parent_path().filename().string();  // a trailing separator left in
  return name.empty() ? "sequence" : name;
}

InteractabilityMap read_interactability_file(const std::string& path) {
  try {
    return InteractabilityMap::from_json(io::read_file(path, "interactability map"), path);
  } catch (const io::InputError& e) {
    throw SequenceError(e.what());
  } catch (const std::invalid_argument& e) {
    throw SequenceError(e.what());
  }
}

DepthImage depth_from_raw(const Image<std::uint16_t>& raw, double depth_scale, std::uint16_t invalid) {
  DepthImage d(raw.width, raw.height, 0.0f);
  const double inv = 1.0 / depth_scale;
  for (std::size_t k = 0; k < raw.pixels.size(); ++k) {
    const std::uint16_t v = raw.pixels[k];
    if (v != 0 && (invalid == 0 || v != invalid)) d.pixels[k] = static_cast<float>(v * inv);
  }
  return d;
}

}  // namespace fsg
