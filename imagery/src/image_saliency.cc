#include "oasis/imagery/image_saliency.h"

#include "oasis/imagery/two_view_registration.h"

#include <cmath>
#include <map>

#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace oasis::imagery {

Status SaliencyOptions::Validate() const {
  if (max_features < 1) {
    return InvalidArgumentError("SaliencyOptions.max_features must be >= 1, got " + std::to_string(max_features));
  }
  if (word_distance < 1) {
    return InvalidArgumentError("SaliencyOptions.word_distance must be >= 1, got " + std::to_string(word_distance));
  }
  return Status::Ok();
}

StatusOr<cv::Mat> ReadGrayImage(const std::string& path) {
  cv::Mat image = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (image.empty()) return NotFoundError(path + ": cannot be read as an image");
  return image;
}

StatusOr<ImageSaliency> SaliencyVocabulary::Add(const cv::Mat& image) {
  OASIS_RETURN_IF_ERROR(options_.Validate());
  OASIS_ASSIGN_OR_RETURN(const ImageFeatures features, DetectFeatures(image, options_.max_features));
  const cv::Mat& descriptors = features.descriptors;
  ++images_;
  ImageSaliency saliency;
  saliency.features = descriptors.rows;
  // The nearest existing word of every descriptor in one batched Hamming search; a descriptor
  // too far from all of them is then compared, in order, with the words this image has founded.
  std::vector<cv::DMatch> nearest;
  if (words_.rows > 0 && descriptors.rows > 0) cv::BFMatcher(cv::NORM_HAMMING).match(descriptors, words_, nearest);
  const int existing_words = words_.rows;
  std::map<int, int> histogram;  // word → count in this image
  for (int r = 0; r < descriptors.rows; ++r) {
    int best = -1;
    int best_distance = options_.word_distance + 1;
    if (!nearest.empty() && nearest[r].distance <= options_.word_distance) {
      best = nearest[r].trainIdx;
      best_distance = static_cast<int>(nearest[r].distance);
    }
    for (int w = existing_words; w < words_.rows; ++w) {
      const int distance = static_cast<int>(cv::norm(descriptors.row(r), words_.row(w), cv::NORM_HAMMING));
      if (distance < best_distance) {
        best_distance = distance;
        best = w;
      }
    }
    if (best < 0) {
      best = words_.rows;
      words_.push_back(descriptors.row(r));
      images_with_word_.push_back(0);
    }
    ++histogram[best];
  }
  for (const auto& [word, count] : histogram) ++images_with_word_[word];
  saliency.words_in_vocabulary = words_.rows;
  if (descriptors.rows == 0 || words_.rows < 2) return saliency;
  double entropy = 0.0;
  double idf = 0.0;
  for (const auto& [word, count] : histogram) {
    const double p = static_cast<double>(count) / descriptors.rows;
    entropy -= p * std::log2(p);
    idf += std::log(static_cast<double>(images_) / images_with_word_[word]);
  }
  saliency.local = entropy / std::log2(static_cast<double>(words_.rows));
  if (images_ > 1) saliency.global = idf / histogram.size() / std::log(static_cast<double>(images_));
  return saliency;
}

}  // namespace oasis::imagery
