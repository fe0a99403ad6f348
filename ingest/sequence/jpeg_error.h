// libjpeg's fatal errors for the JPEG reader (image_decode.cpp) and writer
// (image_encode.cpp): instead of exit(), error_exit formats libjpeg's message
// into JpegError::message and longjmps back to the caller's setjmp on
// JpegError::jump. Internal to ingest/sequence.
#pragma once

#include <csetjmp>
#include <cstdio>  // jpeglib.h needs FILE declared first
#include <jpeglib.h>

namespace fsg::jpeg_detail {

struct JpegError {
  jpeg_error_mgr mgr;  // first member: libjpeg hands us a pointer to it
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

inline void error_exit(j_common_ptr c) {
  auto* e = reinterpret_cast<JpegError*>(c->err);
  (*c->err->format_message)(c, e->message);
  std::longjmp(e->jump, 1);
}

}  // namespace fsg::jpeg_detail
