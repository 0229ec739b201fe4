// The AUV pipeline's pool of decoded frames (engine/runtime/src/frame_pool.h): a buffer comes back
// only when nobody else holds it, and the steady state allocates nothing on the frame's path.
#include <gtest/gtest.h>

#include <deque>

#include "frame_pool.h"

namespace superion::runtime {
namespace {

TEST(FramePool, AReleasedBufferIsReusedAndAHeldOneIsNot) {
  FramePool pool(8, 0);
  cv::Mat& first = pool.acquire(48, 64, CV_8UC3);
  const uchar* first_data = first.data;
  cv::Mat held = first;  // e.g. the frame buffer keeps it
  cv::Mat& second = pool.acquire(48, 64, CV_8UC3);
  EXPECT_NE(second.data, first_data);
  EXPECT_EQ(pool.size(), 2U);
  held.release();  // the last holder let go
  cv::Mat& third = pool.acquire(48, 64, CV_8UC3);
  EXPECT_EQ(third.data, first_data);
  EXPECT_EQ(third.rows, 48);
  EXPECT_EQ(third.cols, 64);
  EXPECT_EQ(third.type(), CV_8UC3);
  EXPECT_EQ(pool.allocations(), 2U);
}

TEST(FramePool, ReplenishKeepsSpareBuffersReadySoThatTheFramesPathAllocatesNothing) {
  FramePool pool(64, 3);
  std::deque<cv::Mat> frame_buffer;  // holds the last 10 frames, as the pipeline's does
  for (int k = 0; k < 100; ++k) {
    cv::Mat& m = pool.acquire(48, 64, CV_8UC3);
    m.setTo(cv::Scalar::all(k));
    frame_buffer.push_back(m);
    if (frame_buffer.size() > 10) frame_buffer.pop_front();
    pool.replenish();
  }
  // Only the very first frame found no buffer ready; the pool grew to what is held plus spares.
  EXPECT_EQ(pool.allocations(), 1U);
  EXPECT_LE(pool.size(), 10U + 3U + 1U);
  // What the frame buffer holds was never overwritten by a later frame.
  for (std::size_t i = 0; i < frame_buffer.size(); ++i) {
    EXPECT_EQ(frame_buffer[i].at<cv::Vec3b>(0, 0)[0], static_cast<uchar>(90 + i));
  }
}

TEST(FramePool, ASizeChangeReusesAFreeBufferAndTheBoundHolds) {
  FramePool pool(2, 0);
  cv::Mat a = pool.acquire(10, 10, CV_8UC3);  // held by `a`
  cv::Mat b = pool.acquire(10, 10, CV_8UC3);  // held by `b`
  // Both kept buffers are held: a fresh unpooled one, the pool does not grow past its bound.
  cv::Mat& c = pool.acquire(10, 10, CV_8UC3);
  EXPECT_NE(c.data, a.data);
  EXPECT_NE(c.data, b.data);
  EXPECT_EQ(pool.size(), 2U);
  b.release();
  cv::Mat& d = pool.acquire(20, 30, CV_8UC3);  // another size: the free buffer is re-created
  EXPECT_EQ(d.rows, 20);
  EXPECT_EQ(d.cols, 30);
  EXPECT_EQ(pool.size(), 2U);
}

}  // namespace
}  // namespace superion::runtime
