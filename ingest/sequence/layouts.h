// The concrete readers behind SequenceReader::open (one per layout).
#pragma once

#include "ingest/sequence/sequence_reader.h"

#include <memory>
#include <string>

namespace fsg {

constexpr const char* kSequenceFormatName = "fsg-sequence";
constexpr int kSequenceFormatVersion = 1;
constexpr const char* kManifestFile = "manifest.json";

std::unique_ptr<SequenceReader> open_fsg_sequence(const std::string& folder, const ReadOptions& options);
// The same with the manifest's text given (the fuzz target): the files it
// names are still looked up in `folder`.
std::unique_ptr<SequenceReader> open_fsg_sequence_text(const std::string& folder, const std::string& manifest,
                                                        const ReadOptions& options);
std::unique_ptr<SequenceReader> open_seven_scenes(const std::string& folder, const ReadOptions& options);
// A reference front-end run (ingest/sequence/hhofg_frontend.h) over its RGB-D
// sequence: `sequence`, or when empty the one its run_config.json names.
std::unique_ptr<SequenceReader> open_hhofg_run(const std::string& run, const std::string& sequence,
                                               const ReadOptions& options);

// The default scene name of a sequence: the folder's own name after `.`,
// `..`, trailing separators and symbolic links are resolved ("seq" for
// "/data/seq/", "seq" for "." inside it; never "." or ""). "sequence" for the
// root folder, which has no name.
std::string sequence_folder_name(const std::string& folder);

// Fills `depth` (metres, 0 = invalid) from raw units; `invalid` is a second
// raw value that means "no reading" (65535 in 7-Scenes), or 0 for none.
DepthImage depth_from_raw(const Image<std::uint16_t>& raw, double depth_scale, std::uint16_t invalid);

}  // namespace fsg
