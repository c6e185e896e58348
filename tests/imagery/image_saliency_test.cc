// Image saliency: a blurred image scores lower than its sharp original, a featureless one 0, and
// global saliency is lower for an image the vocabulary has seen than for a new kind of image.
#include "oasis/imagery/image_saliency.h"

#include <gtest/gtest.h>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <map>
#include <vector>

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

// The reference: every descriptor compared with every word, one at a time, as the definition reads
// (the vocabulary batches the comparisons with the words it had before the image).
class NaiveVocabulary {
 public:
  ImageSaliency Add(const cv::Mat& gray, const SaliencyOptions& options) {
    std::vector<cv::KeyPoint> keypoints;
    cv::Mat descriptors;
    cv::ORB::create(options.max_features)->detectAndCompute(gray, cv::noArray(), keypoints, descriptors);
    ++images_;
    std::map<int, int> histogram;
    for (int r = 0; r < descriptors.rows; ++r) {
      int best = -1, best_distance = options.word_distance + 1;
      for (int w = 0; w < words_.rows; ++w) {
        const int d = static_cast<int>(cv::norm(descriptors.row(r), words_.row(w), cv::NORM_HAMMING));
        if (d < best_distance) best_distance = d, best = w;
      }
      if (best < 0) {
        best = words_.rows;
        words_.push_back(descriptors.row(r));
        images_with_word_.push_back(0);
      }
      ++histogram[best];
    }
    ImageSaliency saliency;
    saliency.features = descriptors.rows;
    saliency.words_in_vocabulary = words_.rows;
    double entropy = 0.0, idf = 0.0;
    for (const auto& [word, count] : histogram) {
      ++images_with_word_[word];
      const double p = static_cast<double>(count) / descriptors.rows;
      entropy -= p * std::log2(p);
    }
    for (const auto& [word, count] : histogram) idf += std::log(static_cast<double>(images_) / images_with_word_[word]);
    if (descriptors.rows == 0 || words_.rows < 2) return saliency;
    saliency.local = entropy / std::log2(static_cast<double>(words_.rows));
    if (images_ > 1) saliency.global = idf / histogram.size() / std::log(static_cast<double>(images_));
    return saliency;
  }

 private:
  cv::Mat words_;
  std::vector<int> images_with_word_;
  int images_ = 0;
};

// Random grey shapes: ORB features without shared data.
cv::Mat Shapes(unsigned seed) {
  cv::RNG rng(seed);
  cv::Mat image(240, 320, CV_8U, cv::Scalar(rng.uniform(60, 200)));
  for (int k = 0; k < 150; ++k) {
    const cv::Point centre(rng.uniform(0, 320), rng.uniform(0, 240));
    cv::circle(image, centre, rng.uniform(2, 15), cv::Scalar(rng.uniform(0, 256)), cv::FILLED);
    cv::rectangle(image, cv::Rect(rng.uniform(0, 300), rng.uniform(0, 220), rng.uniform(3, 20), rng.uniform(3, 20)),
                  cv::Scalar(rng.uniform(0, 256)), cv::FILLED);
  }
  return image;
}

TEST(ImageSaliencyTest, BatchedWordSearchMatchesNaiveReference) {
  const SaliencyOptions options;
  SaliencyVocabulary vocabulary(options);
  NaiveVocabulary naive;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("image " + std::to_string(seed));
    const cv::Mat image = seed == 4 ? Shapes(1) : Shapes(seed);  // one image again
    const auto fast = vocabulary.Add(image);
    ASSERT_TRUE(fast.ok());
    const ImageSaliency reference = naive.Add(image, options);
    EXPECT_EQ(fast->features, reference.features);
    EXPECT_EQ(fast->words_in_vocabulary, reference.words_in_vocabulary);
    EXPECT_NEAR(fast->local, reference.local, 1e-12);
    EXPECT_NEAR(fast->global, reference.global, 1e-12);
  }
}

}  // namespace
}  // namespace oasis::imagery
