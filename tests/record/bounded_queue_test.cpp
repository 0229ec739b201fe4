// The queue between the recorder's DDS-taking thread and its writer thread: bounded, never
// blocking the producer, refusing (for the caller to count) what does not fit.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "superion/record/bounded_queue.h"

namespace superion::record {
namespace {

using namespace std::chrono_literals;

TEST(BoundedQueue, RefusesWhatDoesNotFitAndLeavesTheItemToTheCaller) {
  BoundedQueue<std::string> q(10, 100);
  std::string a(60, 'a'), b(60, 'b');
  EXPECT_TRUE(q.push(a, a.size()));
  EXPECT_TRUE(a.empty() || a != std::string(60, 'a'));  // moved from
  EXPECT_FALSE(q.push(b, b.size()));                   // 120 > 100 bytes
  EXPECT_EQ(b, std::string(60, 'b'));                   // untouched: the caller counts it
  EXPECT_EQ(q.bytes(), 60U);
  std::vector<std::string> out;
  EXPECT_TRUE(q.pop_all(out, 0ms));
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0], std::string(60, 'a'));
  EXPECT_EQ(q.bytes(), 0U);
  EXPECT_EQ(q.peak_bytes(), 60U);
  EXPECT_TRUE(q.push(b, b.size()));
}

TEST(BoundedQueue, BoundsTheNumberOfItems) {
  BoundedQueue<int> q(3, 1000);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(q.push(i, 1));
  int four = 4;
  EXPECT_FALSE(q.push(four, 1));
}

TEST(BoundedQueue, AnOversizedItemPassesAnEmptyQueue) {
  BoundedQueue<int> q(3, 10);
  int big = 1;
  EXPECT_TRUE(q.push(big, 50));
  int next = 2;
  EXPECT_FALSE(q.push(next, 1));
}

TEST(BoundedQueue, CloseHandsOutTheRestThenEnds) {
  BoundedQueue<int> q(10, 100);
  int one = 1;
  q.push(one, 1);
  q.close();
  int two = 2;
  EXPECT_FALSE(q.push(two, 1));
  std::vector<int> out;
  EXPECT_TRUE(q.pop_all(out, 0ms));
  EXPECT_EQ(out, std::vector<int>{1});
  EXPECT_FALSE(q.pop_all(out, 10ms));
}

TEST(BoundedQueue, ConsumerOnAnotherThreadGetsEverythingInOrder) {
  BoundedQueue<int> q(1 << 20, 1 << 30);
  std::vector<int> got;
  std::thread consumer([&] {
    while (q.pop_all(got, 50ms)) {
    }
  });
  for (int i = 0; i < 100000; ++i) {
    int v = i;
    ASSERT_TRUE(q.push(v, 4));
  }
  q.close();
  consumer.join();
  ASSERT_EQ(got.size(), 100000U);
  for (int i = 0; i < 100000; ++i) ASSERT_EQ(got[static_cast<std::size_t>(i)], i);
}

}  // namespace
}  // namespace superion::record
