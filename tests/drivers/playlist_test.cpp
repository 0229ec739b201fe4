// What the folder sources share: the playlist (once or in a loop) and the extension filter.
#include "superion/drivers/playlist.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

namespace superion::drivers {
namespace {

TEST(Playlist, PlaysOnceThenFinishes) {
  Playlist p(3, false);
  EXPECT_EQ(p.next(), 0U);
  EXPECT_EQ(p.next(), 1U);
  EXPECT_EQ(p.next(), 2U);
  EXPECT_FALSE(p.finished());
  EXPECT_FALSE(p.next());
  EXPECT_TRUE(p.finished());
  EXPECT_FALSE(p.next());
}

TEST(Playlist, LoopsAndAnEmptyListIsFinishedAtOnce) {
  Playlist loop(2, true);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(loop.next(), static_cast<std::size_t>(i % 2));
  EXPECT_FALSE(loop.finished());
  Playlist empty(0, true);
  EXPECT_FALSE(empty.next());
  EXPECT_TRUE(empty.finished());
}

TEST(Playlist, FilesAreFilteredByExtensionWhateverTheCaseAndSorted) {
  const auto dir = std::filesystem::temp_directory_path() / ("superion-playlist-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const char* name : {"b.PNG", "a.jpg", "c.txt", "d.pcd"}) std::ofstream(dir / name) << "x";
  const auto images = files_with_extension(dir, kImageExtensions);
  ASSERT_EQ(images.size(), 2U);
  EXPECT_EQ(images[0].filename(), "a.jpg");
  EXPECT_EQ(images[1].filename(), "b.PNG");
  EXPECT_TRUE(files_with_extension(dir / "missing", kImageExtensions).empty());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace superion::drivers
