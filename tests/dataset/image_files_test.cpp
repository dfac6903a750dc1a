#include "mocks/dataset/image_files.hpp"

#include <gtest/gtest.h>

#include "temp_folder.hpp"

namespace ravon::mocks::dataset {
namespace {

TEST(ImageFileReader, AHeldImageKeepsItsPixelsWhileTheReaderGoesOn) {
  testing::TempFolder temp;
  testing::write_png(temp.path() / "a.png", testing::test_image(20, 10, 1));
  testing::write_png(temp.path() / "b.png", testing::test_image(20, 10, 2));
  ImageFileReader reader;
  auto a = reader.read(temp.path() / "a.png");
  ASSERT_TRUE(a) << a.error().message;
  auto b = reader.read(temp.path() / "b.png");
  ASSERT_TRUE(b) << b.error().message;
  EXPECT_NE(a->data(), b->data());
  EXPECT_EQ(a->row(3)[4], testing::test_image(20, 10, 1).at<std::uint8_t>(3, 4));
  EXPECT_EQ(b->row(3)[4], testing::test_image(20, 10, 2).at<std::uint8_t>(3, 4));
}

TEST(ImageFileReader, AFailedDecodeNeverServesAnEarlierImage) {
  testing::TempFolder temp;
  testing::write_png(temp.path() / "a.png", testing::test_image(20, 10, 1));
  testing::write_file(temp.path() / "broken.png", "\x89PNG but not really");
  ImageFileReader reader;
  ASSERT_TRUE(reader.read(temp.path() / "a.png"));
  auto broken = reader.read(temp.path() / "broken.png");
  ASSERT_FALSE(broken);
  EXPECT_EQ(broken.error().code, hal::ErrorCode::kInvalidData);
  EXPECT_NE(broken.error().message.find("broken.png: not a decodable image"), std::string::npos);
}

TEST(ImageFileReader, ImagesOutliveTheirReader) {
  testing::TempFolder temp;
  testing::write_png(temp.path() / "a.png", testing::test_image(20, 10, 5));
  hal::Image kept;
  {
    ImageFileReader reader;
    kept = reader.read(temp.path() / "a.png").value();
  }
  EXPECT_EQ(kept.row(9)[19], testing::test_image(20, 10, 5).at<std::uint8_t>(9, 19));
}

TEST(ImageFileReader, ColourImagesAreRefused) {
  testing::TempFolder temp;
  cv::imwrite((temp.path() / "colour.png").string(), cv::Mat(4, 4, CV_8UC3, cv::Scalar(1, 2, 3)));
  ImageFileReader reader;
  auto colour = reader.read(temp.path() / "colour.png");
  ASSERT_FALSE(colour);
  EXPECT_NE(
      colour.error().message.find("expected a single-channel 8- or 16-bit grey image, got 3 channel(s)"),
      std::string::npos)
      << colour.error().message;
}

TEST(ListFiles, SortsByNameAndReportsAMissingFolder) {
  testing::TempFolder temp;
  testing::write_file(temp.path() / "b.png", "");
  testing::write_file(temp.path() / "a.png", "");
  testing::write_file(temp.path() / "c.txt", "");
  auto files = list_files(temp.path(), ".png");
  ASSERT_TRUE(files);
  ASSERT_EQ(files->size(), 2u);
  EXPECT_EQ((*files)[0].filename(), "a.png");
  auto missing = list_files(temp.path() / "absent", ".png");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, hal::ErrorCode::kIo);
}

}  // namespace
}  // namespace ravon::mocks::dataset
