// Image saliency from ORB features and an online binary vocabulary (Kim & Eustice 2013, METHOD §3).
//
// Every ORB descriptor of an image is assigned to the nearest word of the vocabulary (Hamming
// distance); a descriptor farther than `word_distance` bits from every word becomes a new word.
//   local saliency   S_L = H(word histogram of the image) / log2(vocabulary size)   ∈ [0, 1]
//   global saliency  S_G = mean over the image's words of idf(w) / log(N),  idf(w) = log(N / n_w),
//                    N the images seen so far and n_w those containing w: how rare its words are.
// An image without features has S_L = S_G = 0 (nothing to register on).
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "oasis/base/status.h"

namespace oasis::imagery {

struct SaliencyOptions {
  int max_features = 500;   // ORB keypoints per image, ≥ 1
  int word_distance = 64;   // Hamming bits (of 256) beyond which a descriptor founds a new word, ≥ 1
  Status Validate() const;  // names the field
};

struct ImageSaliency {
  double local = 0.0;   // S_L
  double global = 0.0;  // S_G (0 for the first image: every word is new to the vocabulary)
  int features = 0;
  int words_in_vocabulary = 0;
};

class SaliencyVocabulary {
 public:
  explicit SaliencyVocabulary(SaliencyOptions options = {}) : options_(options) {}

  // Adds the image (grayscale or colour, 8-bit) to the vocabulary and returns its saliency.
  // InvalidArgument for an empty image or invalid options.
  StatusOr<ImageSaliency> Add(const cv::Mat& image);
  int size() const { return words_.rows; }

 private:
  SaliencyOptions options_;
  cv::Mat words_;                        // one 32-byte ORB descriptor per row
  std::vector<int> images_with_word_;    // n_w
  int images_ = 0;                       // N
};

// Reads an image file as 8-bit grayscale; NotFound naming the path when it cannot be read.
StatusOr<cv::Mat> ReadGrayImage(const std::string& path);

}  // namespace oasis::imagery
