// `fsg ingest`'s progress line and its time estimate.
#include "cli/progress.h"

#include <gtest/gtest.h>

using fsg::cli::progress_status;
using fsg::cli::short_duration;

TEST(Progress, EtaIsTheFramesLeftOverTheRate) {
  fsg::IngestProgress p;
  p.frames_done = 10, p.frames_total = 40, p.nodes = 12, p.edges = 8, p.fps = 5.0;
  EXPECT_EQ(progress_status(p), "frames 10/40  nodes 12  edges 8  5.0 fps  eta 6s");
  p.fps = 0.1;  // 300 s left
  EXPECT_EQ(progress_status(p), "frames 10/40  nodes 12  edges 8  0.1 fps  eta 5m00s");
  p.fps = 0;
  EXPECT_EQ(progress_status(p), "frames 10/40  nodes 12  edges 8  0.0 fps  eta --");
  p.frames_done = 40;
  EXPECT_EQ(progress_status(p), "frames 40/40  nodes 12  edges 8  0.0 fps  eta 0s");
}

TEST(Progress, ProjectionStatusCountsDetections) {
  EXPECT_EQ(fsg::cli::projection_status(10, 40, 85, 5.0), "frames 10/40  detections 85  5.0 fps  eta 6s");
  EXPECT_EQ(fsg::cli::projection_status(0, 40, 0, 0.0), "frames 0/40  detections 0  0.0 fps  eta --");
  EXPECT_EQ(fsg::cli::projection_status(40, 40, 300, 2.5), "frames 40/40  detections 300  2.5 fps  eta 0s");
}

TEST(Progress, ShortDurationsRoundUp) {
  EXPECT_EQ(short_duration(0), "0s");
  EXPECT_EQ(short_duration(0.2), "1s");
  EXPECT_EQ(short_duration(59.5), "1m00s");
  EXPECT_EQ(short_duration(125), "2m05s");
  EXPECT_EQ(short_duration(3599.5), "1h00m");
  EXPECT_EQ(short_duration(3600 + 61), "1h02m");
  EXPECT_EQ(short_duration(7200 - 30), "2h00m");
}
