// Image saliency: a blurred image scores lower than its sharp original, a featureless one 0, and
// global saliency is lower for an image the vocabulary has seen than for a new kind of image.
#include "oasis/imagery/image_saliency.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "testing/shared_data.h"

namespace oasis::imagery {
namespace {

TEST(ImageSaliencyTest, BlurringLowersLocalSaliency) {
  OASIS_REQUIRE_SHARED_FILE(aero1, "images/aero1.jpg");
  OASIS_REQUIRE_SHARED_FILE(aero3, "images/aero3.jpg");
  OASIS_REQUIRE_SHARED_FILE(graf1, "images/graf1.png");
  SaliencyVocabulary seen;  // a vocabulary that has seen other imagery
  for (const std::string& path : {aero3, graf1}) ASSERT_TRUE(seen.Add(*ReadGrayImage(path)).ok());
  const cv::Mat sharp = *ReadGrayImage(aero1);
  cv::Mat blurred;
  cv::GaussianBlur(sharp, blurred, cv::Size(0, 0), 6.0);
  SaliencyVocabulary for_sharp = seen, for_blurred = seen;
  auto s_sharp = for_sharp.Add(sharp);
  auto s_blurred = for_blurred.Add(blurred);
  ASSERT_TRUE(s_sharp.ok() && s_blurred.ok());
  EXPECT_GT(s_sharp->local, 0.0);
  EXPECT_LE(s_sharp->local, 1.0);
  EXPECT_LT(s_blurred->local, s_sharp->local)
      << "sharp " << s_sharp->local << " (" << s_sharp->features << " features), blurred "
      << s_blurred->local << " (" << s_blurred->features << ")";
}

TEST(ImageSaliencyTest, FeaturelessImageScoresZeroAndBadInputIsRefused) {
  SaliencyVocabulary vocabulary;
  auto flat = vocabulary.Add(cv::Mat(120, 160, CV_8U, cv::Scalar(90)));
  ASSERT_TRUE(flat.ok());
  EXPECT_EQ(flat->features, 0);
  EXPECT_EQ(flat->local, 0.0);
  EXPECT_EQ(flat->global, 0.0);
  EXPECT_EQ(vocabulary.Add(cv::Mat()).status().code(), StatusCode::kInvalidArgument);
  SaliencyVocabulary invalid(SaliencyOptions{0, 64});
  const Status refused = invalid.Add(cv::Mat(10, 10, CV_8U, cv::Scalar(0))).status();
  EXPECT_NE(refused.message().find("max_features"), std::string::npos) << refused.ToString();
}

TEST(ImageSaliencyTest, AnImageSeenBeforeIsLessRare) {
  OASIS_REQUIRE_SHARED_FILE(graf1, "images/graf1.png");
  OASIS_REQUIRE_SHARED_FILE(aero1, "images/aero1.jpg");
  const cv::Mat graffiti = *ReadGrayImage(graf1);
  SaliencyVocabulary vocabulary;
  ASSERT_TRUE(vocabulary.Add(graffiti).ok());
  SaliencyVocabulary other = vocabulary;
  auto again = vocabulary.Add(graffiti);
  auto fresh = other.Add(*ReadGrayImage(aero1));
  ASSERT_TRUE(again.ok() && fresh.ok());
  EXPECT_LT(again->global, fresh->global);
}

}  // namespace
}  // namespace oasis::imagery
