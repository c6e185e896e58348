// Writing a rendered image as a PNG file, whole or not at all.
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "oasis/base/atomic_file.h"
#include "render.h"

namespace oasis::plot::internal {

Status WritePngImage(const cv::Mat& image, const std::string& path) {
  if (path.empty()) return InvalidArgumentError("empty PNG path");
  std::vector<unsigned char> bytes;
  try {
    if (!cv::imencode(".png", image, bytes)) {
      return InternalError("cannot write " + path + ": PNG encoding failed");
    }
  } catch (const cv::Exception& error) {
    return InternalError("cannot write " + path + ": " + error.what());
  }
  const Status written = WriteFileAtomically(path, std::string(bytes.begin(), bytes.end()));
  if (!written.ok()) return InternalError(written.message());  // names the path and the reason
  return Status::Ok();
}

}  // namespace oasis::plot::internal
