// A reference front-end run (frames/<key>.json + .npz) over the RGB-D
// sequence it was computed from: frames, poses and images come from that
// sequence (any layout SequenceReader reads), detections and 2D edge scores
// from the run. See docs/interchange.md, "HHOpenFunGraph front-end runs".
#include "ingest/sequence/hhofg_frontend.h"
#include "ingest/sequence/layouts.h"
#include "ingest/sequence/safe_path.h"
#include "ingest/sequence/sequence_reader.h"

#include "io/file.h"
#include "io/json_reader.h"

#include <algorithm>
#include <filesystem>
#include <map>

namespace fsg {
namespace {

namespace fs = std::filesystem;

struct RunFrame {
  std::string json_path;
  std::string npz_path;
};

class HhofgRunReader final : public SequenceReader {
 public:
  HhofgRunReader(const std::string& run, std::unique_ptr<SequenceReader> inner, const ReadOptions& options)
      : SequenceReader(inner->folder(), options), run_(run), inner_(std::move(inner)) {
    info_ = inner_->info();
    info_.format = "hhofg-frontend+" + inner_->info().format;
    ground_truth_path_ = inner_->ground_truth_path();
    interactability_ = inner_->interactability();
    const fs::path dir = fs::path(run_) / "frames";
    std::map<std::string, RunFrame> by_key;
    std::map<std::string, std::string> key_file;
    std::vector<fs::path> jsons;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".json") jsons.push_back(e.path());
    std::sort(jsons.begin(), jsons.end());
    for (const fs::path& j : jsons) {
      const std::string rel = "frames/" + j.filename().string();
      std::string json_path, npz_path;
      try {
        json_path = inside_folder(run_, rel);
        npz_path = inside_folder(run_, "frames/" + j.stem().string() + ".npz");
      } catch (const std::runtime_error& e) {
        throw SequenceError(j.string() + ": " + e.what());
      }
      if (!fs::is_regular_file(npz_path))
        throw SequenceError(j.string() + ": missing its arrays " + fs::path(npz_path).filename().string());
      const HhofgFrameHeader h = read_hhofg_frame_header(read_text(json_path), json_path);
      if (auto [it, fresh] = key_file.emplace(h.frame_key, json_path); !fresh)
        throw SequenceError(json_path + ": frame_key: \"" + h.frame_key + "\" is also the key of " + it->second);
      by_key[h.frame_key] = {json_path, npz_path};
    }
    if (by_key.empty()) throw SequenceError(dir.string() + ": no frame results (<frame_key>.json + .npz)");
    // The sequence's frames that the front end processed, in the sequence's order.
    std::map<std::string, bool> matched;
    for (std::size_t i = 0; i < inner_->info().frame_count; ++i) {
      const std::string& id = inner_->frame_id(i);
      auto it = by_key.find(id);
      if (it == by_key.end()) it = by_key.find(id + ".color");  // 7-Scenes: the key is the colour file's stem
      if (it == by_key.end()) continue;
      frames_.push_back({i, it->second});
      matched[it->first] = true;
    }
    for (const auto& [key, f] : by_key)
      if (!matched.count(key))
        throw SequenceError(f.json_path + ": frame_key: \"" + key + "\" is not a frame of the sequence " +
                            inner_->folder());
    info_.frame_count = frames_.size();
  }

  const std::string& frame_id(std::size_t i) const override { return inner_->frame_id(frames_.at(i).first); }

  Frame read_frame(std::size_t i) const override {
    if (i >= frames_.size())
      throw SequenceError(run_ + ": frame index " + std::to_string(i) + " is out of range (" +
                          std::to_string(frames_.size()) + " frames)");
    Frame f = inner_->read_frame(frames_[i].first);
    f.index = static_cast<FrameIndex>(i);
    const RunFrame& rf = frames_[i].second;
    FrameDetections d = read_hhofg_frame(read_text(rf.json_path), rf.json_path, rf.npz_path,
                                         info_.intrinsics.width, info_.intrinsics.height);
    f.detections = std::move(d.detections);
    f.edge_scores = std::move(d.edge_scores);
    return f;
  }

 private:
  static std::string read_text(const std::string& path) {
    try {
      return io::read_file(path, "front-end frame");
    } catch (const io::InputError& e) {
      throw SequenceError(e.what());
    }
  }

  std::string run_;
  std::unique_ptr<SequenceReader> inner_;
  std::vector<std::pair<std::size_t, RunFrame>> frames_;  // (inner frame index, its files)
};

// The RGB-D sequence a run names in run_config.json: data.dataset_root joined
// with data.sequence (the reference's keys), relative to the run folder.
std::string sequence_of_run(const std::string& run) {
  const std::string path = join_path(run, "run_config.json");
  if (!fs::exists(path))
    throw SequenceError(path + ": missing: a front-end run names its RGB-D sequence in run_config.json "
                               "(data.dataset_root, data.sequence), or give the sequence and the run as "
                               "SEQ --detections RUN");
  try {
    const io::Document doc = io::Document::parse(io::read_file(path, "run config"), path);
    const io::Value data = doc.root().at("data");
    const io::Value root_value = data.at("dataset_root");
    fs::path seq = root_value.nonempty_text();
    if (auto s = data.get("sequence")) seq /= s->text();
    if (seq.is_relative()) seq = fs::path(run) / seq;
    if (!fs::is_directory(seq))
      root_value.fail("the sequence folder '" + seq.string() + "' does not exist");
    return seq.lexically_normal().string();
  } catch (const io::InputError& e) {
    throw SequenceError(e.what());
  }
}

}  // namespace

std::unique_ptr<SequenceReader> open_hhofg_run(const std::string& run, const std::string& sequence,
                                               const ReadOptions& options) {
  ReadOptions inner_options = options;
  inner_options.detections_folder.clear();
  const std::string seq = sequence.empty() ? sequence_of_run(run) : sequence;
  if (is_hhofg_run(seq)) throw SequenceError(seq + ": is a front-end run, not an RGB-D sequence");
  auto inner = SequenceReader::open(seq, inner_options);
  return std::make_unique<HhofgRunReader>(run, std::move(inner), options);
}

}  // namespace fsg
