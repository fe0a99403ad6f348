#include "mcp/line_reader.h"

namespace fsg::mcp {

LineReader::Status LineReader::next(std::string& line, std::size_t& length) {
  line.clear();
  length = 0;
  std::streambuf* sb = in_.rdbuf();
  bool any = false;
  for (;;) {
    const int c = sb->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in_.setstate(std::ios::eofbit);
      if (!any) return Status::End;
      break;
    }
    any = true;
    if (c == '\n') break;
    ++length;
    if (length <= max_) line.push_back(static_cast<char>(c));
  }
  if (length > max_) {
    line.clear();
    line.shrink_to_fit();
    return Status::TooLong;
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return Status::Line;
}

}  // namespace fsg::mcp
