// Files a command writes (`fsg export -o`, the REPL's .output/.once, a synth
// overlay): never one of the command's inputs, and replaced whole or not at all.
#pragma once

#include <string>
#include <vector>

namespace fsg::cli {

// The files of the database at `db` that a writer must not replace: the
// database itself and its -wal, -shm and -journal companions.
std::vector<std::string> database_files(const std::string& db);

// Throws CommandError when `output` is the same file as one of `inputs`
// (device and inode, so a symlink or a hard link to an input counts; names
// that do not exist yet never match).
void refuse_output_over_input(const std::string& output, const std::vector<std::string>& inputs);

// "OS cause" of the last failed call: strerror(errno), e.g. "No space left on device".
std::string os_cause();

// A regular file replaced atomically: the command writes write_path(), a
// temporary file beside the target (same folder, so rename stays on one file
// system), and commit() fsyncs it and renames it over the target. Until then,
// or when anything fails, the old file is untouched and the temporary file is
// removed. A target that exists and is not a regular file (/dev/null, a FIFO,
// /dev/stdout) is written in place. A symlink is followed: the file it points
// to is replaced, the link stays.
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::string& write_path() const { return write_path_; }
  bool in_place() const { return in_place_; }
  // Throws CommandError "cannot write 'PATH': CAUSE".
  void commit();

 private:
  std::string path_, target_, write_path_;
  bool in_place_{false}, committed_{false};
};

// `text` into `path` through an OutputFile; throws CommandError naming the OS cause.
void write_output_file(const std::string& path, const std::string& text);

}  // namespace fsg::cli
