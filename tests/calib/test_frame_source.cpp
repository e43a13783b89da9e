// The IMAGES argument: files, directories sorted by name, videos; unreadable input named.
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "app/calib/frame_source.hpp"
#include "app/frames/frame_pool.hpp"
#include "synthetic_views.hpp"

namespace ts::calib {
namespace {

std::vector<std::string> collect(const std::vector<std::string>& inputs, int every, Status* status) {
  std::vector<std::string> names;
  *status = forEachInputFrame(inputs, every, [&](const std::string& name, const cv::Mat& img) {
    EXPECT_FALSE(img.empty());
    names.push_back(std::filesystem::path(name).filename().string());
    return Status{};
  });
  return names;
}

TEST(FrameSource, DirectoryIsSortedByNameAndSkipsNonImages) {
  const auto dir = testing::scratchDir("frames_dir");
  const cv::Mat img(48, 64, CV_8UC3, cv::Scalar(10, 20, 30));
  for (const char* n : {"b.png", "a.png", "c.jpg"}) ASSERT_TRUE(cv::imwrite((dir / n).string(), img));
  std::ofstream(dir / "notes.txt") << "not an image";
  Status s;
  const auto names = collect({dir.string()}, 1, &s);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(names, (std::vector<std::string>{"a.png", "b.png", "c.jpg"}));
}

TEST(FrameSource, UnreadableFileIsAnErrorNamingIt) {
  const auto dir = testing::scratchDir("frames_bad");
  std::ofstream(dir / "broken.png") << "this is not a PNG";
  Status s;
  collect({(dir / "broken.png").string()}, 1, &s);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), (dir / "broken.png").string() + ": cannot read as an image");
  collect({(dir / "missing.png").string()}, 1, &s);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), (dir / "missing.png").string() + ": no such file or directory");
  const auto empty = testing::scratchDir("frames_empty");
  collect({empty.string()}, 1, &s);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), empty.string() + ": the directory holds no image files");
}

TEST(FrameSource, VideoFramesAreNamedByIndex) {
  const auto dir = testing::scratchDir("frames_video");
  const auto path = (dir / "clip.avi").string();
  {
    cv::VideoWriter writer(path, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0,
                           cv::Size(64, 48));
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 5; ++i) writer.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(i * 40, 0, 0)));
  }
  Status s;
  const auto names = collect({path}, 2, &s);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(names, (std::vector<std::string>{"clip.avi#0", "clip.avi#2", "clip.avi#4"}));
}

TEST(FrameSource, SinkErrorStopsTheWalk) {
  const auto dir = testing::scratchDir("frames_stop");
  const cv::Mat img(48, 64, CV_8UC1, cv::Scalar(10));
  for (const char* n : {"a.png", "b.png"}) ASSERT_TRUE(cv::imwrite((dir / n).string(), img));
  int calls = 0;
  const Status s = forEachInputFrame({dir.string()}, 1, [&](const std::string&, const cv::Mat&) {
    ++calls;
    return Status{makeError("stop")};
  });
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(calls, 1);
}

}  // namespace
}  // namespace ts::calib

// The viewer's capture loop: a buffer comes back only when the tracker and the
// display have let go of it, so reading in place never overwrites a frame in use.
TEST(FramePool, HandsOutOnlyBuffersNobodyElseHolds) {
  ts::frames::FramePool pool;
  EXPECT_TRUE(pool.take().empty());  // nothing kept yet: the source allocates
  cv::Mat a(4, 4, CV_8UC3, cv::Scalar(1, 2, 3));
  pool.keep(a);
  EXPECT_TRUE(pool.take().empty());  // `a` is still held here
  const uchar* data = a.data;
  a.release();
  cv::Mat again = pool.take();
  EXPECT_EQ(again.data, data);  // reused, not allocated
  pool.keep(again);             // the same buffer is not kept twice
  cv::Mat held = again;         // e.g. the tracker's copy
  again.release();
  EXPECT_TRUE(pool.take().empty());
  held.release();
  EXPECT_EQ(pool.take().data, data);
}

// A buffer that came free while the source allocated a new frame stays in the pool beside it:
// both are handed out again (the pool grows to what the threads hold, then allocates nothing).
TEST(FramePool, KeepsANewBufferBesideOneThatCameFree) {
  ts::frames::FramePool pool;
  cv::Mat a(4, 4, CV_8UC3, cv::Scalar(1, 2, 3));
  pool.keep(a);
  const uchar* first = a.data;
  cv::Mat b(4, 4, CV_8UC3, cv::Scalar(4, 5, 6));  // read while `a` was still held
  const uchar* second = b.data;
  a.release();  // `a` comes free before `b` is kept
  pool.keep(b);
  b.release();
  cv::Mat one = pool.take();
  cv::Mat two = pool.take();
  ASSERT_FALSE(one.empty());
  ASSERT_FALSE(two.empty());
  EXPECT_NE(one.data, two.data);
  EXPECT_TRUE((one.data == first && two.data == second) || (one.data == second && two.data == first));
}
