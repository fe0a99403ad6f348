// Reads newline-delimited messages with a bounded line length: a line longer
// than the bound is skipped to its end without being stored, so a hostile or
// broken client costs at most `max_bytes` of memory, never more.
#pragma once

#include <cstddef>
#include <istream>
#include <string>

namespace fsg::mcp {

class LineReader {
 public:
  LineReader(std::istream& in, std::size_t max_bytes) : in_(in), max_(max_bytes) {}

  enum class Status { Line, TooLong, End };
  // Line: `line` holds the next line (without "\n" or a trailing "\r").
  // TooLong: the next line had more than max_bytes bytes (`length` says how
  // many; it was consumed and dropped). End: the input ended (a last line
  // without "\n" is still returned first).
  Status next(std::string& line, std::size_t& length);

 private:
  std::istream& in_;
  std::size_t max_;
};

}  // namespace fsg::mcp
