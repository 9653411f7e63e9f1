// msgs::codecs: PNG written by libpng must be OpenCV's bytes exactly (the project's files keep
// their bytes), and the rest goes through the lazily opened imgcodecs.
#include <gtest/gtest.h>

#include <random>

#include "msgs/image_codecs_cv.hpp"

namespace ob::msgs::codecs {
namespace {

cv::Mat testImage(int type, bool smooth, std::mt19937& rng) {
  cv::Mat m(61, 83, type);
  for (int y = 0; y < m.rows; ++y) {
    std::uint8_t* row = m.ptr(y);
    for (std::size_t i = 0; i < static_cast<std::size_t>(m.cols) * m.elemSize(); ++i)
      row[i] =
          smooth ? static_cast<std::uint8_t>((i / 7 + y / 5) % 4 * 60) : static_cast<std::uint8_t>(rng());
  }
  return m;
}

TEST(ImageCodecs, PngBytesAreOpenCvsForEveryTypeAndLevel) {
  std::mt19937 rng(3);
  for (const int type : {CV_8UC1, CV_16UC1, CV_8UC3, CV_8UC4, CV_16UC3}) {
    for (const bool smooth : {false, true}) {
      for (const int level : {-1, 0, 3, 6, 9}) {
        const cv::Mat image = testImage(type, smooth, rng);
        std::vector<int> params;
        if (level >= 0) params = {cv::IMWRITE_PNG_COMPRESSION, level};
        std::vector<std::uint8_t> want, got;
        ASSERT_TRUE(cv::imencode(".png", image, want, params));
        ASSERT_TRUE(codecs::imencode(".png", image, got, params));
        EXPECT_EQ(got, want) << "type " << type << (smooth ? " smooth" : " noise") << ", level " << level
                             << ": " << got.size() << " bytes against OpenCV's " << want.size();
      }
    }
  }
  // A view into a larger image (rows not contiguous) encodes its own pixels.
  const cv::Mat big = testImage(CV_8UC3, false, rng);
  const cv::Mat roi = big(cv::Rect(5, 7, 40, 30));
  std::vector<std::uint8_t> want, got;
  ASSERT_TRUE(cv::imencode(".png", roi, want));
  ASSERT_TRUE(codecs::imencode(".png", roi, got));
  EXPECT_EQ(got, want) << "a region of interest";
}

TEST(ImageCodecs, OtherFormatsAndDecodingGoThroughImgcodecs) {
  std::mt19937 rng(5);
  const cv::Mat gray = testImage(CV_8UC1, true, rng);
  std::vector<std::uint8_t> pgm, want;
  ASSERT_TRUE(codecs::imencode(".pgm", gray, pgm));  // not PNG: imgcodecs
  ASSERT_TRUE(cv::imencode(".pgm", gray, want));
  EXPECT_EQ(pgm, want);
  EXPECT_TRUE(codecs::imgcodecsLoaded());
  std::vector<std::uint8_t> png;
  ASSERT_TRUE(codecs::imencode(".png", gray, png));
  const cv::Mat back =
      codecs::imdecode(cv::Mat(1, static_cast<int>(png.size()), CV_8UC1, png.data()), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.type(), CV_8UC1);
  EXPECT_EQ(cv::norm(back, gray, cv::NORM_INF), 0.0) << "the PNG decodes to the same pixels";
  EXPECT_TRUE(codecs::imread("/nonexistent/image.png", cv::IMREAD_UNCHANGED).empty());
}

}  // namespace
}  // namespace ob::msgs::codecs
