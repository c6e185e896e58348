// oasis_saliency: the local saliency S_L of an image, and its global saliency S_G against a set.
//
//   oasis_saliency --image=IMG [--against=A,B,...] [--json=OUT]
//
// The images of --against enter the online vocabulary first, then IMG; S_L and S_G are IMG's
// (image_saliency.h). Exit codes: 0 ok, 1 a missing or unreadable image or a bad flag.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cstdio>

#include "oasis/support/flag_lists.h"
#include "oasis/support/json_writer.h"
#include "oasis/imagery/image_saliency.h"
#include "oasis/support/program.h"

DEFINE_string(image, "", "the image");
DEFINE_string(against, "", "comma-separated images added to the vocabulary before it");
DEFINE_string(json, "", "write the result here");

namespace {


}  // namespace

int main(int argc, char** argv) {
  oasis::InitProgram(&argc, &argv, "oasis_saliency --image=IMG [--against=A,B] [--json=OUT]");
  using namespace oasis::imagery;
  if (FLAGS_image.empty()) return FailProgram(oasis::InvalidArgumentError("--image is required"));
  SaliencyVocabulary vocabulary;
  int others = 0;
  for (const std::string& path : oasis::SplitCommaList(FLAGS_against)) {
    const auto image = ReadGrayImage(path);
    if (!image.ok()) return FailProgram(image.status().WithContext("--against"));
    const auto added = vocabulary.Add(*image);
    if (!added.ok()) return FailProgram(added.status().WithContext(path));
    ++others;
  }
  const auto image = ReadGrayImage(FLAGS_image);
  if (!image.ok()) return FailProgram(image.status());
  const auto saliency = vocabulary.Add(*image);
  if (!saliency.ok()) return FailProgram(saliency.status().WithContext(FLAGS_image));
  std::printf("S_L %.4f  S_G %.4f  (%d features, %d words, against %d images)\n", saliency->local,
              saliency->global, saliency->features, saliency->words_in_vocabulary, others);
  if (!FLAGS_json.empty()) {
    oasis::JsonWriter json;
    json.BeginObject().Key("local_saliency").Double(saliency->local)
        .Key("global_saliency").Double(saliency->global).Key("features").Int(saliency->features)
        .Key("words").Int(saliency->words_in_vocabulary).Key("against").Int(others).EndObject();
    const oasis::Status written = json.WriteFile(FLAGS_json);
    if (!written.ok()) return FailProgram(written);
  }
  return 0;
}
